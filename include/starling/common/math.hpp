#pragma once
// Vector types and angle helpers shared by every module.
// Frame (docs/SPEC.md §1): x, y horizontal, h altitude (up); heading psi is
// counter-clockwise from +x, so xdot = V cos(psi), ydot = V sin(psi). SI units.

#include <Eigen/Core>
#include <cmath>
#include <numbers>

namespace starling {

using Vec2 = Eigen::Vector2d;
using Vec3 = Eigen::Vector3d;

inline constexpr double kPi = std::numbers::pi;

/// Maps an angle (rad) to (-pi, pi].
inline double wrap_angle(double a) {
  a = std::remainder(a, 2.0 * kPi);  // [-pi, pi]
  return a <= -kPi ? a + 2.0 * kPi : a;
}

/// Unit vector in the horizontal plane at heading theta: ê(θ) = [cos θ, sin θ, 0].
inline Vec3 heading_unit(double theta) { return {std::cos(theta), std::sin(theta), 0.0}; }

inline Vec2 horizontal(const Vec3& v) { return {v.x(), v.y()}; }

/// The heights between which something lies, m (infinite where open).
struct VerticalExtent {
  double bottom = 0.0, top = 0.0;
};

inline bool all_finite(const Vec3& v) {
  return std::isfinite(v.x()) && std::isfinite(v.y()) && std::isfinite(v.z());
}

}  // namespace starling
