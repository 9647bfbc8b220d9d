#include "starling/world/mesh_geometry.hpp"

#include <Eigen/Geometry>  // cross products
#include <algorithm>
#include <cmath>
#include <limits>

namespace starling {

std::shared_ptr<const MeshGeometry> make_mesh_geometry(const ObjTriangles& obj, std::string file, double yaw,
                                                       double scale) {
  auto mesh = std::make_shared<MeshGeometry>();
  mesh->file = std::move(file);
  mesh->yaw = yaw;
  mesh->scale = scale;
  mesh->triangles = obj.triangles;
  const double c = std::cos(yaw), s = std::sin(yaw);
  mesh->vertices.reserve(obj.vertices.size());
  for (const Vec3& v : obj.vertices) {
    const Vec3 w = scale * v;
    mesh->vertices.emplace_back(c * w.x() - s * w.y(), s * w.x() + c * w.y(), w.z());
  }
  mesh->lo = mesh->hi = mesh->vertices.front();
  for (const Vec3& v : mesh->vertices) {
    mesh->lo = mesh->lo.cwiseMin(v);
    mesh->hi = mesh->hi.cwiseMax(v);
  }
  return mesh;
}

namespace {

/// Closest point of triangle abc to p (Ericson, Real-Time Collision Detection, 5.1.5).
Vec3 closest_on_triangle(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c) {
  const Vec3 ab = b - a, ac = c - a, ap = p - a;
  const double d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0 && d2 <= 0) return a;
  const Vec3 bp = p - b;
  const double d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0 && d4 <= d3) return b;
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) return a + d1 / (d1 - d3) * ab;
  const Vec3 cp = p - c;
  const double d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0 && d5 <= d6) return c;
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) return a + d2 / (d2 - d6) * ac;
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0) return b + (d4 - d3) / ((d4 - d3) + (d5 - d6)) * (c - b);
  const double denom = 1.0 / (va + vb + vc);
  return a + ab * (vb * denom) + ac * (vc * denom);
}

/// Whether the ray p + t d (t > 0) crosses triangle abc (Moller-Trumbore).
bool ray_crosses(const Vec3& p, const Vec3& d, const Vec3& a, const Vec3& b, const Vec3& c) {
  const Vec3 e1 = b - a, e2 = c - a, h = d.cross(e2);
  const double det = e1.dot(h);
  if (std::fabs(det) < 1e-300) return false;
  const Vec3 s = p - a;
  const double u = s.dot(h) / det;
  if (u < 0 || u > 1) return false;
  const Vec3 q = s.cross(e1);
  const double v = d.dot(q) / det;
  if (v < 0 || u + v > 1) return false;
  return e2.dot(q) / det > 0;
}

}  // namespace

Vec3 nearest_point(const MeshGeometry& mesh, const Vec3& p) {
  double best = std::numeric_limits<double>::infinity();
  Vec3 nearest = mesh.vertices.front();
  for (int t = 0; t < mesh.triangle_count(); ++t) {
    const Vec3 q = closest_on_triangle(p, mesh.vertex(t, 0), mesh.vertex(t, 1), mesh.vertex(t, 2));
    const double d2 = (q - p).squaredNorm();
    if (d2 < best) best = d2, nearest = q;
  }
  return nearest;
}

double signed_distance(const MeshGeometry& mesh, const Vec3& p) {
  const double d = (nearest_point(mesh, p) - p).norm();
  if (((p - mesh.lo).array() < 0).any() || ((p - mesh.hi).array() > 0).any()) return d;  // outside the box
  // An oblique direction: a ray along it does not run along the edges of axis-aligned walls.
  const Vec3 dir = Vec3(0.2718281828, 0.1414213562, 0.9523).normalized();
  int crossings = 0;
  for (int t = 0; t < mesh.triangle_count(); ++t)
    crossings += ray_crosses(p, dir, mesh.vertex(t, 0), mesh.vertex(t, 1), mesh.vertex(t, 2));
  return crossings % 2 == 1 ? -d : d;
}

bool nearest_on_cross_section(const MeshGeometry& mesh, const Vec3& p, Vec2& nearest) {
  const double z = p.z();
  if (z < mesh.lo.z() || z > mesh.hi.z()) return false;
  const Vec2 here = horizontal(p);
  double best = std::numeric_limits<double>::infinity();
  for (int t = 0; t < mesh.triangle_count(); ++t) {
    // The triangle's edges that straddle the plane give the ends of its cut.
    Vec2 ends[3];
    int count = 0;
    for (int k = 0; k < 3; ++k) {
      const Vec3 a = mesh.vertex(t, k), b = mesh.vertex(t, (k + 1) % 3);
      if ((a.z() - z) * (b.z() - z) > 0 || a.z() == b.z()) continue;
      const double s = (z - a.z()) / (b.z() - a.z());
      ends[count++] = horizontal(a + s * (b - a));
    }
    if (count == 0) continue;
    const Vec2 a = ends[0], b = ends[count - 1], ab = b - a;
    const double len2 = ab.squaredNorm();
    const double s = len2 > 0 ? std::clamp((here - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
    const Vec2 q = a + s * ab;
    if ((q - here).squaredNorm() < best) best = (q - here).squaredNorm(), nearest = q;
  }
  return std::isfinite(best);
}

}  // namespace starling
