#include "starling/vehicle/fixed_wing.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>

namespace starling {

AutopilotCommand solve_instruction(const UavState& s, const Vec3& u, const VehicleParams& p) {
  assert(s.V > 0.0);
  const double c = std::cos(s.psi), sn = std::sin(s.psi);
  AutopilotCommand cmd;
  const double along = c * u.x() + sn * u.y();    // u_parallel
  double across = -sn * u.x() + c * u.y();        // u_perp: the only part that turns the UAV in (24)
  if (p.rear_command_turn && along < 0.0) {
    // Behind the UAV: turn toward the command (left when it is straight behind).
    across = (across >= 0.0 ? 1.0 : -1.0) * std::hypot(u.x(), u.y());
  }
  cmd.V_c = p.tau_v * along + s.V;
  cmd.psi_c = p.tau_psi / s.V * across + s.psi;
  cmd.h_c = p.tau_h * u.z() + s.position.z() + p.tau_h / p.tau_hdot * s.hdot;
  return cmd;
}

UavState integrate(const UavState& s, const AutopilotCommand& c, const VehicleParams& p, double dt, LimitHits* hits) {
  const double V_dot = (c.V_c - s.V) / p.tau_v;
  const double turn_limit = p.n_max * p.g / s.V;
  const double psi_dot_raw = (c.psi_c - s.psi) / p.tau_psi;
  const double psi_dot = std::clamp(psi_dot_raw, -turn_limit, turn_limit);
  const double h_ddot = -s.hdot / p.tau_hdot + (c.h_c - s.position.z()) / p.tau_h;

  UavState n;
  n.position = s.position + dt * Vec3(s.V * std::cos(s.psi), s.V * std::sin(s.psi), s.hdot);
  n.psi = s.psi + dt * psi_dot;
  const double V_raw = s.V + dt * V_dot;
  const double hdot_raw = s.hdot + dt * h_ddot;
  n.V = std::clamp(V_raw, p.v_min, p.v_max);
  n.hdot = std::clamp(hdot_raw, p.glide_min, p.climb_max);
  if (hits) {
    hits->turn_rate = psi_dot != psi_dot_raw;
    hits->speed = n.V != V_raw;
    hits->climb = n.hdot != hdot_raw;
  }
  return n;
}

}  // namespace starling
