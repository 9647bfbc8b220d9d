#include "starling/render/camera.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>

#include <Eigen/Geometry>

#include "starling/common/errors.hpp"

namespace starling::render {

namespace {

constexpr double kDeg = kPi / 180.0;
constexpr double kChaseFovDeg = 45.0;
constexpr double kChaseElevationDeg = 35.0;
constexpr double kOrbitElevationDeg = 35.0;
constexpr double kOrbitRateDegPerS = 6.0;
constexpr double kOrbitStartDeg = -135.0;  // starts south-west of the swarm, like the chase view
constexpr double kFixedFovDeg = 50.0;
constexpr double kFitMargin = 1.25;        // view radius / swarm radius

/// Where the camera looks and how much must stay in view.
struct Focus {
  Vec3 centre = Vec3::Zero();
  double radius = 5.0;  // m, every UAV and the leader lie within it of centre
};

Focus swarm_focus(const SceneSnapshot& s) {
  Focus f;
  std::vector<Vec3> points;
  for (const UavView& u : s.uavs) points.push_back(u.position);
  if (s.leader) points.push_back(*s.leader);
  if (!points.empty()) {
    // The centroid of the UAVs (the leader only when there are none).
    Vec3 sum = Vec3::Zero();
    const std::size_t n = s.uavs.empty() ? points.size() : s.uavs.size();
    for (std::size_t i = 0; i < n; ++i) sum += points[i];
    f.centre = sum / static_cast<double>(n);
  } else if (!s.obstacles.empty()) {
    Vec3 lo, hi, a, b;
    obstacle_bounds(s.obstacles.front(), lo, hi);
    for (const ObstacleView& o : s.obstacles) {
      obstacle_bounds(o, a, b);
      lo = lo.cwiseMin(a);
      hi = hi.cwiseMax(b);
    }
    f.centre = 0.5 * (lo + hi);
    f.centre.z() = std::max(0.0, 0.5 * (std::max(lo.z(), 0.0) + std::min(hi.z(), 50.0)));
    f.radius = 0.5 * (hi - lo).head<2>().norm();
  }
  for (const Vec3& p : points) f.radius = std::max(f.radius, (p - f.centre).norm());
  return f;
}

/// Distance at which a sphere of radius r fits a perspective view (fov_y, aspect).
double fit_distance(double r, double fov_y_deg, double aspect) {
  const double half_y = 0.5 * fov_y_deg * kDeg;
  const double half = std::min(half_y, std::atan(std::tan(half_y) * aspect));
  return kFitMargin * r / std::sin(half);
}

/// Near and far planes for a perspective camera at distance d from what it looks at.
void set_depth_range(CameraView& v, double d) {
  v.near_plane = std::clamp(0.01 * d, 0.1, 5.0);
  v.far_plane = 8.0 * d + 8000.0;
}

CameraView perspective(int w, int h, const Vec3& eye, const Vec3& target, double fov) {
  CameraView v;
  v.width = w;
  v.height = h;
  v.eye = eye;
  v.target = target;
  v.fov_y_deg = fov;
  set_depth_range(v, (target - eye).norm());
  return v;
}

double parse_number(const std::string& text, const std::string& whole) {
  double value = 0.0;
  const char* end = text.data() + text.size();
  auto [ptr, ec] = std::from_chars(text.data(), end, value);
  if (text.empty() || ec != std::errc() || ptr != end || !std::isfinite(value))
    throw InputError("--camera " + whole + ": '" + text + "' is not a number; expected fixed:x,y,z in metres");
  return value;
}

}  // namespace

CameraSpec CameraSpec::parse(const std::string& text) {
  CameraSpec spec;
  if (text == "chase") return spec;
  if (text == "orbit") {
    spec.kind = CameraKind::orbit;
    return spec;
  }
  if (text == "top") {
    spec.kind = CameraKind::top;
    return spec;
  }
  if (text.starts_with("fixed:")) {
    std::vector<std::string> parts(1);
    for (char c : text.substr(6)) {
      if (c == ',')
        parts.emplace_back();
      else
        parts.back() += c;
    }
    if (parts.size() != 3)
      throw InputError("--camera " + text + ": expected fixed:x,y,z (three numbers in metres)");
    spec.kind = CameraKind::fixed;
    for (int k = 0; k < 3; ++k) spec.position[k] = parse_number(parts[static_cast<std::size_t>(k)], text);
    return spec;
  }
  throw InputError("--camera " + text + ": unknown camera; expected chase, orbit, top or fixed:x,y,z");
}

std::string CameraSpec::name() const {
  switch (kind) {
    case CameraKind::chase: return "chase";
    case CameraKind::orbit: return "orbit";
    case CameraKind::top: return "top";
    case CameraKind::fixed: return "fixed";
  }
  return "?";
}

Eigen::Matrix4d CameraView::view_matrix() const {
  const Vec3 f = (target - eye).normalized();
  Vec3 u = up;
  if (std::abs(f.dot(u.normalized())) > 0.999) u = std::abs(f.y()) < 0.9 ? Vec3::UnitY() : Vec3::UnitX();
  const Vec3 s = f.cross(u).normalized();
  const Vec3 t = s.cross(f);
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  m.block<1, 3>(0, 0) = s.transpose();
  m.block<1, 3>(1, 0) = t.transpose();
  m.block<1, 3>(2, 0) = -f.transpose();
  m(0, 3) = -s.dot(eye);
  m(1, 3) = -t.dot(eye);
  m(2, 3) = f.dot(eye);
  return m;
}

Eigen::Matrix4d CameraView::projection_matrix() const {
  const double aspect = static_cast<double>(width) / height;
  const double n = near_plane, fa = far_plane;
  Eigen::Matrix4d p = Eigen::Matrix4d::Zero();
  if (orthographic) {
    const double hh = half_height, hw = half_height * aspect;
    p(0, 0) = 1.0 / hw;
    p(1, 1) = 1.0 / hh;
    p(2, 2) = -2.0 / (fa - n);
    p(2, 3) = -(fa + n) / (fa - n);
    p(3, 3) = 1.0;
  } else {
    const double f = 1.0 / std::tan(0.5 * fov_y_deg * kDeg);
    p(0, 0) = f / aspect;
    p(1, 1) = f;
    p(2, 2) = (fa + n) / (n - fa);
    p(2, 3) = 2.0 * fa * n / (n - fa);
    p(3, 2) = -1.0;
  }
  return p;
}

Vec3 CameraView::project(const Vec3& p) const {
  const Eigen::Vector4d clip = projection_matrix() * view_matrix() * Eigen::Vector4d(p.x(), p.y(), p.z(), 1.0);
  const Vec3 ndc = clip.head<3>() / clip.w();
  return {0.5 * (ndc.x() + 1.0) * width, 0.5 * (1.0 - ndc.y()) * height, 0.5 * (ndc.z() + 1.0)};
}

double CameraView::metres_per_pixel(const Vec3& p) const {
  if (orthographic) return 2.0 * half_height / height;
  const double depth = std::max((p - eye).dot((target - eye).normalized()), near_plane);
  return 2.0 * depth * std::tan(0.5 * fov_y_deg * kDeg) / height;
}

CameraView frame_camera(const CameraSpec& spec, const SceneSnapshot& scene, int width, int height) {
  const double aspect = static_cast<double>(width) / height;
  const Focus focus = swarm_focus(scene);
  switch (spec.kind) {
    case CameraKind::chase: {
      // Behind the mean horizontal velocity; the mean heading, then +x, when that is ~0.
      Vec2 v = Vec2::Zero(), heading = Vec2::Zero();
      for (const UavView& u : scene.uavs) {
        v += u.V * Vec2(std::cos(u.psi), std::sin(u.psi));
        heading += Vec2(std::cos(u.psi), std::sin(u.psi));
      }
      const double n = std::max<double>(1.0, static_cast<double>(scene.uavs.size()));
      Vec2 dir = v.norm() > 0.5 * n ? v.normalized() : heading.norm() > 1e-3 * n ? heading.normalized() : Vec2(1, 0);
      const double d = std::max(20.0, fit_distance(focus.radius, kChaseFovDeg, aspect));
      const double e = kChaseElevationDeg * kDeg;
      Vec3 eye = focus.centre + d * Vec3(-dir.x() * std::cos(e), -dir.y() * std::cos(e), std::sin(e));
      eye.z() = std::max(eye.z(), 2.0);  // never under the ground
      return perspective(width, height, eye, focus.centre, kChaseFovDeg);
    }
    case CameraKind::orbit: {
      const double az = (kOrbitStartDeg + kOrbitRateDegPerS * scene.t) * kDeg;
      const double e = kOrbitElevationDeg * kDeg;
      const double d = std::max(30.0, fit_distance(focus.radius, kChaseFovDeg, aspect));
      Vec3 eye = focus.centre + d * Vec3(std::cos(az) * std::cos(e), std::sin(az) * std::cos(e), std::sin(e));
      eye.z() = std::max(eye.z(), 2.0);
      return perspective(width, height, eye, focus.centre, kChaseFovDeg);
    }
    case CameraKind::top: {
      Vec3 lo = focus.centre - Vec3::Constant(5.0), hi = focus.centre + Vec3::Constant(5.0);
      for (const UavView& u : scene.uavs) {
        lo = lo.cwiseMin(u.position);
        hi = hi.cwiseMax(u.position);
      }
      if (scene.leader) {
        lo = lo.cwiseMin(*scene.leader);
        hi = hi.cwiseMax(*scene.leader);
      }
      Vec3 a, b;
      for (const ObstacleView& o : scene.obstacles) {
        obstacle_bounds(o, a, b);
        lo = lo.cwiseMin(a);
        hi = hi.cwiseMax(b);
      }
      CameraView v;
      v.width = width;
      v.height = height;
      v.orthographic = true;
      v.up = Vec3::UnitY();
      const double cx = 0.5 * (lo.x() + hi.x()), cy = 0.5 * (lo.y() + hi.y());
      v.half_height = 1.08 * std::max(0.5 * (hi.y() - lo.y()), 0.5 * (hi.x() - lo.x()) / aspect) + 2.0;
      const double top = std::max(hi.z(), 0.0) + 50.0;
      v.eye = {cx, cy, top};
      v.target = {cx, cy, 0.0};
      v.near_plane = 1.0;
      v.far_plane = top - std::min(lo.z(), 0.0) + 100.0;
      return v;
    }
    case CameraKind::fixed: {
      Vec3 target = focus.centre;
      if ((target - spec.position).norm() < 1e-6) target = spec.position + Vec3::UnitX();
      return perspective(width, height, spec.position, target, kFixedFovDeg);
    }
  }
  return {};
}

}  // namespace starling::render
