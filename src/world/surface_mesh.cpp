#include "world/surface_mesh.hpp"

#include <algorithm>
#include <cmath>

#include "starling/common/math.hpp"

namespace starling {

int circle_segments(double radius, double tolerance) {
  // Chord error of n segments: r (1 - cos(pi / n)).
  const double ratio = std::clamp(1.0 - tolerance / radius, -1.0, 1.0);
  const double n = std::ceil(kPi / std::acos(ratio));
  return static_cast<int>(std::clamp(n, 16.0, 4096.0));
}

namespace {

btVector3 on_circle(double r, double a, double z) { return {r * std::cos(a), r * std::sin(a), z}; }

void add_cylinder(btTriangleMesh& m, double r, double half_height, int n) {
  const btVector3 top(0, 0, half_height), bottom(0, 0, -half_height);
  for (int i = 0; i < n; ++i) {
    const double a0 = 2 * kPi * i / n, a1 = 2 * kPi * (i + 1) / n;
    const btVector3 b0 = on_circle(r, a0, -half_height), b1 = on_circle(r, a1, -half_height);
    const btVector3 t0 = on_circle(r, a0, half_height), t1 = on_circle(r, a1, half_height);
    m.addTriangle(b0, b1, t1);
    m.addTriangle(b0, t1, t0);
    m.addTriangle(top, t0, t1);
    m.addTriangle(bottom, b1, b0);
  }
}

void add_sphere(btTriangleMesh& m, double r, int n) {
  const int rings = std::max(8, n / 2);
  auto vertex = [&](int ring, int seg) {
    const double polar = kPi * ring / rings, az = 2 * kPi * seg / n;
    return btVector3(r * std::sin(polar) * std::cos(az), r * std::sin(polar) * std::sin(az), r * std::cos(polar));
  };
  for (int ring = 0; ring < rings; ++ring)
    for (int seg = 0; seg < n; ++seg) {
      const btVector3 a = vertex(ring, seg), b = vertex(ring, seg + 1), c = vertex(ring + 1, seg + 1),
                      d = vertex(ring + 1, seg);
      // Wound outward: rings run from the north pole down, so (a, c, b) is counter-clockwise seen from outside.
      if (ring > 0) m.addTriangle(a, c, b);
      if (ring + 1 < rings) m.addTriangle(a, d, c);
    }
}

void add_box(btTriangleMesh& m, const Vec3& h) {
  // Eight corners; each face as two triangles. Flat faces: the mesh is exact.
  auto corner = [&](int i) {
    return btVector3(i & 1 ? h.x() : -h.x(), i & 2 ? h.y() : -h.y(), i & 4 ? h.z() : -h.z());
  };
  // Corners listed counter-clockwise seen from outside, so every normal points outward.
  const int faces[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  for (const auto& f : faces) {
    m.addTriangle(corner(f[0]), corner(f[1]), corner(f[2]));
    m.addTriangle(corner(f[0]), corner(f[2]), corner(f[3]));
  }
}

}  // namespace

SurfaceMesh make_unit_surface_mesh(ShapeType shape, int segments) {
  SurfaceMesh mesh;
  mesh.triangles = std::make_unique<btTriangleMesh>();
  switch (shape) {
    case ShapeType::cylinder:
      add_cylinder(*mesh.triangles, 1.0, 1.0, segments);
      break;
    case ShapeType::sphere:
      add_sphere(*mesh.triangles, 1.0, std::min(segments, kMaxSphereSegments));
      break;
    case ShapeType::box:
    case ShapeType::mesh:  // never asked for: a mesh obstacle has its own triangles
      add_box(*mesh.triangles, Vec3::Ones());
      break;
  }
  mesh.shape = std::make_unique<btBvhTriangleMeshShape>(mesh.triangles.get(), true);
  return mesh;
}

btVector3 surface_scale(const ObstacleSpec& o) {
  switch (o.shape) {
    case ShapeType::cylinder:
      return {o.radius, o.radius, 0.5 * (o.z_max - o.z_min)};
    case ShapeType::sphere:
      return {o.radius, o.radius, o.radius};
    case ShapeType::box:
      return {0.5 * o.size.x(), 0.5 * o.size.y(), 0.5 * o.size.z()};
    case ShapeType::mesh:
      break;
  }
  return {1, 1, 1};
}

}  // namespace starling
