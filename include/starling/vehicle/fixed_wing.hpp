#pragma once
// Fixed-wing UAV kinematics with first-order autopilots (paper eq. 14), their
// constraints (eq. 15), the control-instruction solver (eq. 24) and the state
// converter (eq. 25). docs/SPEC.md §2.

#include "starling/common/math.hpp"
#include "starling/vehicle/vehicle_params.hpp"

namespace starling {

/// Kinematic state of one UAV.
struct UavState {
  Vec3 position = Vec3::Zero();  ///< m, [x, y, h]
  double psi = 0.0;              ///< rad, heading CCW from +x, unwrapped
  double V = 0.0;                ///< m/s, horizontal airspeed
  double hdot = 0.0;             ///< m/s, climb rate
};

/// Autopilot commands (V^c, psi^c, h^c).
struct AutopilotCommand {
  double V_c = 0.0;    ///< m/s
  double psi_c = 0.0;  ///< rad
  double h_c = 0.0;    ///< m
};

/// Which limits acted during one integration step (diagnostics).
struct LimitHits {
  bool turn_rate = false;
  bool speed = false;
  bool climb = false;
};

/// State converter, eq. (25): p = [V cos psi, V sin psi, hdot].
inline Vec3 velocity_vector(const UavState& s) { return {s.V * std::cos(s.psi), s.V * std::sin(s.psi), s.hdot}; }

/// Control-instruction solver, eq. (24): maps an acceleration command u for
/// the double integrator to autopilot commands. With params.rear_command_turn
/// (an extension, off by default) a command behind the UAV turns it toward the
/// command at its full horizontal magnitude. @pre s.V > 0.
AutopilotCommand solve_instruction(const UavState& s, const Vec3& u, const VehicleParams& params);

/// One explicit-Euler step of eq. (14) with the limits of eq. (15) applied to
/// the states (docs/SPEC.md §2.6): turn rate clipped to n_max g / V, then V
/// and hdot clamped after the update.
UavState integrate(const UavState& s, const AutopilotCommand& c, const VehicleParams& params, double dt,
                   LimitHits* hits = nullptr);

}  // namespace starling
