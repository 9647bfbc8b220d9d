#pragma once
// Virtual-leader navigation term of the starling controller, eq. (23):
//   f_neg = -(1 - gamma) [c6 (q_i - q_L) + c7 (p_i - p_L)],
// a linear PD toward the virtual leader, switched off while evading (gamma = 1).

#include "starling/control/controller.hpp"

namespace starling {

/// f_neg of eq. (23), m/s^2. c6 in 1/s^2, c7 in 1/s.
inline Vec3 navigation_force(const Vec3& q, const Vec3& p, const LeaderReference& leader, double c6, double c7,
                             bool evading) {
  if (evading) return Vec3::Zero();
  return -(c6 * (q - leader.q) + c7 * (p - leader.p));
}

}  // namespace starling
