#pragma once
// Fixed-wing model constants (paper Table 2, docs/SPEC.md §2). Units in comments.

#include "starling/config/param_visitor.hpp"

namespace starling {

struct VehicleParams {
  double tau_v = 5.0;       ///< s, airspeed autopilot time constant
  double tau_psi = 0.75;    ///< s, heading autopilot time constant
  double tau_hdot = 0.3;    ///< s, climb-rate damping time constant
  double tau_h = 1.0;       ///< s^2, altitude autopilot constant ((h_c - h)/tau_h is an acceleration)
  double v_min = 5.0;       ///< m/s, minimum horizontal airspeed
  double v_max = 15.0;      ///< m/s, maximum horizontal airspeed
  double n_max = 5.0;       ///< g, maximum lateral load factor: |psi_dot| <= n_max g / V
  double climb_max = 5.0;   ///< m/s, lambda_climb > 0
  double glide_min = -5.0;  ///< m/s, lambda_glide < 0
  double g = 10.0;          ///< m/s^2
  double body_radius = 0.5; ///< m, radius of the UAV's collision sphere
  /// Extension, off by default (the paper's solver): a command pointing behind
  /// the UAV turns it toward the command with the command's full horizontal
  /// magnitude, instead of by its lateral component only.
  bool rear_command_turn = false;

  void visit(ParamVisitor& v) {
    v.number("tau_v", tau_v, Bound::positive(), "s, airspeed time constant");
    v.number("tau_psi", tau_psi, Bound::positive(), "s, heading time constant");
    v.number("tau_hdot", tau_hdot, Bound::positive(), "s, climb-rate damping time constant");
    v.number("tau_h", tau_h, Bound::positive(), "s^2, altitude constant");
    v.number("v_min", v_min, Bound::positive(), "m/s, minimum airspeed");
    v.number("v_max", v_max, Bound::positive(), "m/s, maximum airspeed");
    v.number("n_max", n_max, Bound::positive(), "g, maximum lateral load factor");
    v.number("climb_max", climb_max, Bound::positive(), "m/s, maximum climb rate");
    v.number("glide_min", glide_min, {-std::numeric_limits<double>::infinity(), 0.0, false, true},
             "m/s, minimum (most negative) climb rate");
    v.number("g", g, Bound::positive(), "m/s^2, gravity");
    v.number("body_radius", body_radius, Bound::positive(), "m, collision sphere radius");
    v.flag("rear_command_turn", rear_command_turn,
           "extension: a command behind the UAV turns it toward the command at its full magnitude");
  }
};

}  // namespace starling
