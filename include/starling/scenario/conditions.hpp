#pragma once
// Flight conditions beyond the range sensor (docs/MODEL.md, Flight conditions;
// docs/SCENARIOS.md, `gnss`, `radio`, `wind`, `faults`, `conditions`). Every
// imperfection is off by default; `conditions: realistic` presets them.

#include <array>
#include <string_view>
#include <vector>

#include "starling/config/param_visitor.hpp"
#include "starling/vehicle/gnss_config.hpp"
#include "starling/vehicle/wind_config.hpp"

namespace starling {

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
