// `conditions: realistic`: typical values for a small fixed-wing UAV. Each
// value and where it comes from is in docs/SCENARIOS.md (conditions); keys
// written in the file are read over these.

#include "starling/scenario/scenario.hpp"

namespace starling {

void apply_conditions_preset(ConditionsPreset preset, Scenario& s) {
  if (preset == ConditionsPreset::ideal) return;
  // A small scanning lidar: ~3 cm range sd, a few % of rays without return, ~50 ms to perception.
  s.sensor.range_noise = 0.03;
  s.sensor.dropout = 0.03;
  s.sensor.latency = 0.05;
  // A single-frequency GNSS receiver: ~1.5 m per axis, correlated over a minute, most of it
  // shared by receivers a few hundred metres apart; 0.1 m/s velocity.
  s.gnss.common_noise = 1.5;
  s.gnss.position_noise = 0.5;
  s.gnss.position_correlation_time = 60.0;
  s.gnss.velocity_noise = 0.1;
  // A 2.4 GHz mesh radio: 5 % loss, 50 ms latency, 10 Hz state broadcasts, 1 s timeout.
  s.radio.loss = 0.05;
  s.radio.delay = 0.05;
  s.radio.rate_hz = 10.0;
  s.radio.timeout = 1.0;
  // A light breeze (Beaufort 2) with light low-altitude turbulence.
  s.wind.mean = Vec3(1.5, 1.5, 0.0);
  s.wind.turbulence = 0.5;
  s.wind.gust_time = 5.0;
}

}  // namespace starling
