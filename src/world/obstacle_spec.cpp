#include "starling/world/obstacle_spec.hpp"

#include <algorithm>
#include <cmath>

namespace starling {

namespace {

/// Position along a closed polyline of `points` at arc length s (wraps), and the unit direction.
std::pair<Vec3, Vec3> along_loop(const std::vector<Vec3>& points, double s) {
  double total = 0.0;
  for (std::size_t i = 0; i < points.size(); ++i) total += (points[(i + 1) % points.size()] - points[i]).norm();
  if (total <= 0.0) return {points.front(), Vec3::Zero()};
  s = std::fmod(s, total);
  for (std::size_t i = 0;; i = (i + 1) % points.size()) {
    const Vec3 a = points[i], b = points[(i + 1) % points.size()];
    const double len = (b - a).norm();
    if (s <= len && len > 0.0) {
      const Vec3 dir = (b - a) / len;
      return {a + s * dir, dir};
    }
    s -= len;
  }
}

}  // namespace

Vec3 ObstacleSpec::center_at(double t) const {
  switch (motion.type) {
    case MotionType::fixed:
      return center;
    case MotionType::constant_velocity:
      return center + motion.velocity * t;
    case MotionType::back_and_forth: {
      // Triangle wave: out to `to` and back, starting at the centre moving outward.
      const double len = (motion.to - center).norm();
      const double period = 2.0 * len / motion.speed;
      const double phase = std::fmod(t, period) * motion.speed;  // distance travelled this period
      const double s = phase <= len ? phase : 2.0 * len - phase;
      return center + (motion.to - center) * (s / len);
    }
    case MotionType::waypoint_loop: {
      std::vector<Vec3> pts{center};
      pts.insert(pts.end(), motion.waypoints.begin(), motion.waypoints.end());
      return along_loop(pts, motion.speed * t).first;
    }
  }
  return center;
}

Vec3 ObstacleSpec::velocity_at(double t) const {
  switch (motion.type) {
    case MotionType::fixed:
      return Vec3::Zero();
    case MotionType::constant_velocity:
      return motion.velocity;
    case MotionType::back_and_forth: {
      const double len = (motion.to - center).norm();
      const double period = 2.0 * len / motion.speed;
      const Vec3 dir = (motion.to - center) / len;
      return std::fmod(t, period) * motion.speed < len ? Vec3(motion.speed * dir) : Vec3(-motion.speed * dir);
    }
    case MotionType::waypoint_loop: {
      std::vector<Vec3> pts{center};
      pts.insert(pts.end(), motion.waypoints.begin(), motion.waypoints.end());
      return motion.speed * along_loop(pts, motion.speed * t).second;
    }
  }
  return Vec3::Zero();
}

Vec3 ObstacleSpec::half_extents() const {
  switch (shape) {
    case ShapeType::cylinder:
      return {radius, radius, 0.5 * (z_max - z_min)};
    case ShapeType::sphere:
      return Vec3::Constant(radius);
    case ShapeType::box:
      return 0.5 * size;
    case ShapeType::mesh:
      return mesh->lo.cwiseAbs().cwiseMax(mesh->hi.cwiseAbs());
  }
  return Vec3::Zero();
}

double ObstacleSpec::signed_distance_from(const Vec3& p, const Vec3& c) const {
  switch (shape) {
    case ShapeType::cylinder: {
      // Exact SDF of a finite capped cylinder about the vertical axis.
      const double radial = (p - c).head<2>().norm() - radius;
      const double axial = std::fabs(p.z() - c.z()) - 0.5 * (z_max - z_min);
      const double outside = std::hypot(std::max(radial, 0.0), std::max(axial, 0.0));
      return outside + std::min(std::max(radial, axial), 0.0);
    }
    case ShapeType::sphere:
      return (p - c).norm() - radius;
    case ShapeType::box: {
      const Vec3 q = (p - c).cwiseAbs() - 0.5 * size;
      return q.cwiseMax(0.0).norm() + std::min(q.maxCoeff(), 0.0);
    }
    case ShapeType::mesh:
      return starling::signed_distance(*mesh, p - c);
  }
  return 0.0;
}

double ObstacleSpec::cross_section_radius(double h, double t) const {
  const Vec3 c = center_at(t);
  switch (shape) {
    case ShapeType::cylinder:
      return (h >= z_min && h <= z_max) ? radius : 0.0;
    case ShapeType::sphere: {
      const double dz = h - c.z();
      return std::fabs(dz) < radius ? std::sqrt(radius * radius - dz * dz) : 0.0;
    }
    case ShapeType::box:
      return std::fabs(h - c.z()) <= 0.5 * size.z() ? 0.5 * std::hypot(size.x(), size.y()) : 0.0;
    case ShapeType::mesh: {
      const Vec3 e = half_extents();
      return h >= c.z() + mesh->lo.z() && h <= c.z() + mesh->hi.z() ? std::hypot(e.x(), e.y()) : 0.0;
    }
  }
  return 0.0;
}

double ObstacleSpec::footprint_radius() const {
  switch (shape) {
    case ShapeType::cylinder:
    case ShapeType::sphere:
      return radius;
    case ShapeType::box:
      return 0.5 * std::hypot(size.x(), size.y());
    case ShapeType::mesh: {
      const Vec3 e = half_extents();
      return std::hypot(e.x(), e.y());
    }
  }
  return 0.0;
}

VerticalExtent ObstacleSpec::vertical_extent_about(const Vec3& center) const {
  const double z = center.z();
  switch (shape) {
    case ShapeType::cylinder:
      return {z - 0.5 * (z_max - z_min), z + 0.5 * (z_max - z_min)};  // centre: the middle of [z_min, z_max]
    case ShapeType::sphere:
      return {z - radius, z + radius};
    case ShapeType::box:
      return {z - 0.5 * size.z(), z + 0.5 * size.z()};
    case ShapeType::mesh:
      return {z + mesh->lo.z(), z + mesh->hi.z()};
  }
  return {z, z};
}

}  // namespace starling
