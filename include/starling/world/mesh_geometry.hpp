#pragma once
// A mesh obstacle's triangles in its own frame (docs/MODEL.md, Obstacles):
// the OBJ's vertices scaled, then turned by yaw about the vertical, relative
// to the obstacle's reference point (`position`, the OBJ origin). Ground-truth
// geometry for the metrics and the oracle sensor; Bullet gets the same triangles.

#include <array>
#include <memory>
#include <string>
#include <vector>

#include "starling/common/math.hpp"
#include "starling/world/obj_file.hpp"

namespace starling {

struct MeshGeometry {
  std::string file;   ///< the OBJ file, as resolved when the scenario was read
  double yaw = 0.0;   ///< rad, CCW about +z
  double scale = 1.0;
  std::vector<Vec3> vertices;                 ///< m, obstacle frame (scaled and yawed)
  std::vector<std::array<int, 3>> triangles;  ///< winding of the file
  Vec3 lo = Vec3::Zero(), hi = Vec3::Zero();  ///< m, bounding box of the vertices, obstacle frame

  Vec3 vertex(int triangle, int corner) const {
    return vertices[static_cast<std::size_t>(triangles[static_cast<std::size_t>(triangle)][static_cast<std::size_t>(corner)])];
  }
  int triangle_count() const { return static_cast<int>(triangles.size()); }
};

/// The obstacle-frame geometry of `obj` scaled by `scale`, then turned by `yaw`.
std::shared_ptr<const MeshGeometry> make_mesh_geometry(const ObjTriangles& obj, std::string file, double yaw,
                                                       double scale);

/// Nearest point of the triangles to p (both in the obstacle frame).
Vec3 nearest_point(const MeshGeometry& mesh, const Vec3& p);

/// Distance from p to the triangles, negative inside: inside means an odd
/// number of triangles crossed by a ray from p (meaningful for closed meshes;
/// an open mesh, e.g. a single wall, is thin, so p is outside it).
double signed_distance(const MeshGeometry& mesh, const Vec3& p);

/// The nearest point to p of the mesh's horizontal cross-section at p's
/// height (where the plane z = p.z cuts triangles), horizontal; false if the
/// plane cuts none.
bool nearest_on_cross_section(const MeshGeometry& mesh, const Vec3& p, Vec2& nearest);

}  // namespace starling
