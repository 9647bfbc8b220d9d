// Phase "sense": every UAV whose reading is due scans the world from its true
// pose (or asks the oracle), optionally through the sensor latency, and
// updates its perception; the estimates are then propagated to now.

#include "starling/sensing/oracle_sensor.hpp"
#include "step.hpp"

namespace starling::phase {

void sense(const Model& m, State& s, Workspace& w) {
  if (s.sensed_step == s.step) return;  // done ahead by sense_ahead()
  s.sensed_step = s.step;
  const double t = m.time(s.step);
  const bool due = m.sensor_due(s.step);
  const SensorConfig& config = m.scenario.sensor;
  w.parallel.for_each(s.uavs.size(), [&](std::size_t i, Scratch& x) {
    if (!s.flying[i]) return;
    const UavState& u = s.uavs[i];
    const Vec3& believed = s.believed_q[i];
    Perception& perception = s.perception[i];
    if (due && m.oracle) {
      oracle_estimates(m.scenario.obstacles, t, u.position, config.range, x.truth);
      if (!s.sensor_ok[i]) x.truth.clear();
      perception.update_from_truth(t, x.truth);
      ++s.sensed[i].readings;
    } else if (due) {
      ScanCounts c;
      if (s.sensor_ok[i]) {
        const ScanKey key{m.scenario.seed, i, static_cast<std::uint64_t>(s.step)};
        c = m.sensor.scan(w.world, u.position, u.psi, t, key, x.candidates, x.reading);
      } else {  // a failed sensor still delivers scans, with no returns
        x.reading.time = t;
        x.reading.heading = u.psi;
        x.reading.ranges.assign(m.sensor.fan().size(), kNoReturn);
      }
      // Rays leave from the true position; perception reads the hits from
      // where the UAV believes it is.
      x.reading.origin = believed;
      s.sensed[i].returns += c.returns;
      s.sensed[i].dropped_returns += c.dropped;
      if (static_cast<int>(i) == w.watched_uav) w.watched_reading = x.reading;
      if (!w.readings.empty()) w.readings[i] = x.reading;
      if (m.delayed) {
        s.delays[i].push(x.reading);
      } else {
        perception.update(m.sensor.fan(), x.reading, x.perception);
        ++s.sensed[i].readings;
      }
    }
    if (m.delayed) {
      ReadingDelay& delay = s.delays[i];
      for (const SensorReading* r = delay.arrived(t); r; r = delay.arrived(t)) {
        perception.update(m.sensor.fan(), *r, x.perception);
        ++s.sensed[i].readings;
        delay.pop();
      }
    }
    perception.estimates_at(t, believed, s.estimates[i]);
  });
}

}  // namespace starling::phase
