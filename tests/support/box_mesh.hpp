#pragma once
// A closed axis-aligned box as an OBJ triangle list, wound outward: the mesh
// the world, sensing and render tests build their walls and buildings from.

#include "starling/world/obj_file.hpp"

namespace starling::test {

/// The box [lo, hi] (m), 8 vertices and 12 triangles.
inline ObjTriangles box_mesh(const Vec3& lo, const Vec3& hi) {
  ObjTriangles o;
  for (int i = 0; i < 8; ++i)
    o.vertices.emplace_back(i & 1 ? hi.x() : lo.x(), i & 2 ? hi.y() : lo.y(), i & 4 ? hi.z() : lo.z());
  const int faces[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  for (const auto& f : faces) {
    o.triangles.push_back({f[0], f[1], f[2]});
    o.triangles.push_back({f[0], f[2], f[3]});
  }
  return o;
}

}  // namespace starling::test
