#pragma once
// The parameters of the air mass (docs/SCENARIOS.md, `wind`); the model is wind.hpp.

#include "starling/common/math.hpp"
#include "starling/config/param_visitor.hpp"

namespace starling {

/// Air mass: a mean wind plus a gust process per UAV.
struct WindConfig {
  Vec3 mean = Vec3::Zero();  ///< m/s, [vx, vy, vh]
  double turbulence = 0.0;   ///< m/s, stationary sd per axis of the gust (first-order Gauss-Markov)
  double gust_time = 2.0;    ///< s, correlation time of the gust

  bool active() const { return turbulence > 0.0 || mean != Vec3::Zero(); }
  /// The scalar keys (`mean` is a list, read beside them).
  void visit(ParamVisitor& v) {
    v.number("turbulence", turbulence, Bound::non_negative(), "m/s, gust sd per axis");
    v.number("gust_time", gust_time, Bound::positive(), "s, gust correlation time");
  }
};

}  // namespace starling
