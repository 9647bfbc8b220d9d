#pragma once
// Flight conditions beyond the range sensor (docs/MODEL.md, Flight conditions;
// docs/SCENARIOS.md, `gnss`, `radio`, `wind`, `faults`, `conditions`). Every
// imperfection is off by default; `conditions: realistic` presets them.

#include <array>
#include <string_view>
#include <vector>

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

/// The broadcast radio between UAVs.
struct RadioConfig {
  double range = 15.0;   ///< m, 3-D distance within which a broadcast can be received
  double loss = 0.0;     ///< probability that one broadcast is lost for one receiver
  double delay = 0.0;    ///< s, a broadcast arrives this much after it was sent (rounded to steps)
  double rate_hz = 0.0;  ///< broadcasts per second; 0: every step
  double timeout = 0.0;  ///< s, received states older than this are forgotten; 0: one broadcast period plus the delay

  void visit(ParamVisitor& v) {
    v.number("range", range, Bound::positive(), "m, radio range (3-D)");
    v.number("loss", loss, Bound::between(0.0, 1.0), "probability a broadcast is lost for one receiver");
    v.number("delay", delay, Bound::between(0.0, 10.0), "s, delivery delay");
    v.number("rate_hz", rate_hz, Bound::non_negative(), "broadcasts per second; 0: every step");
    v.number("timeout", timeout, Bound::non_negative(), "s, received states are forgotten after it; 0: auto");
  }
};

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

enum class FaultKind { radio, sensor, stop };
inline constexpr std::array<std::string_view, 3> kFaultKindNames = {"radio", "sensor", "stop"};

/// One UAV failure: from time `at` on, for the rest of the run.
struct FaultSpec {
  int uav = 0;
  double at = 0.0;  ///< s
  FaultKind kind = FaultKind::stop;
};

enum class ConditionsPreset { ideal, realistic };
inline constexpr std::array<std::string_view, 2> kConditionsNames = {"ideal", "realistic"};

}  // namespace starling
