#pragma once
// beta-agents of Olfati-Saber (2006) (SPEC.md §5.2): the projection of a UAV onto
// an obstacle's surface, position and velocity. Obstacles are perceived as
// vertical cylinders of their estimated cross-section (A13), possibly moving
// with their estimated horizontal velocity.

#include <optional>

#include "starling/common/math.hpp"

namespace starling::os {

struct BetaAgent {
  Vec3 q = Vec3::Zero();  ///< m, the point of the surface nearest to the UAV (at the UAV's altitude)
  Vec3 p = Vec3::Zero();  ///< m/s, its velocity
};

/// Projection on a vertical cylinder with horizontal centre c (m), radius r (m)
/// and velocity v (m/s): rho = |q_h - c|, mu = r / rho, a = (q_h - c) / rho,
/// P = I - a a^T; q_hat = [c + mu (q_h - c); h], p_hat = [v + mu P (p_h - v); hdot].
/// Empty when the UAV is on the axis (no direction).
inline std::optional<BetaAgent> project_on_cylinder(const Vec3& q, const Vec3& p, const Vec2& c, double r,
                                                    const Vec2& v) {
  const Vec2 off = horizontal(q) - c;
  const double rho = off.norm();
  if (rho < 1e-9) return std::nullopt;
  const double mu = r / rho;
  const Vec2 a = off / rho;
  const Vec2 rel = horizontal(p) - v;
  const Vec2 tangential = rel - a * a.dot(rel);  // P (p_h - v)
  BetaAgent b;
  b.q = Vec3(c.x() + mu * off.x(), c.y() + mu * off.y(), q.z());
  const Vec2 ph = v + mu * tangential;
  b.p = Vec3(ph.x(), ph.y(), p.z());
  return b;
}

}  // namespace starling::os
