#pragma once
// The parameters of the own-state estimate (docs/SCENARIOS.md, `gnss`); the model is gnss.hpp.

#include "starling/common/math.hpp"
#include "starling/config/param_visitor.hpp"

namespace starling {

/// Own-state estimate: the navigation solution a UAV flies on and broadcasts.
struct GnssConfig {
  double position_noise = 0.0;              ///< m, stationary sd per axis of each UAV's own first-order Gauss-Markov error
  double common_noise = 0.0;                ///< m, the same for an error shared by every UAV (atmosphere, orbits, clocks)
  double position_correlation_time = 60.0;  ///< s, correlation time of both (GNSS errors drift over about a minute)
  double velocity_noise = 0.0;              ///< m/s, sd per axis, white (a fresh draw every step)

  bool active() const { return position_noise > 0.0 || common_noise > 0.0 || velocity_noise > 0.0; }
  void visit(ParamVisitor& v) {
    v.number("position_noise", position_noise, Bound::non_negative(), "m, sd per axis of each UAV's own error (Gauss-Markov)");
    v.number("common_noise", common_noise, Bound::non_negative(), "m, sd per axis of the error shared by all UAVs");
    v.number("position_correlation_time", position_correlation_time, Bound::positive(), "s, correlation time");
    v.number("velocity_noise", velocity_noise, Bound::non_negative(), "m/s, sd per axis (white)");
  }
};

}  // namespace starling
