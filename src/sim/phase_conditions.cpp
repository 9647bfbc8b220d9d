// The flight-condition and fault parts of the step (docs/MODEL.md, Flight
// conditions): what each UAV believes of its own state, faults whose time
// has come, and where the world places the bodies of the UAVs.

#include "step.hpp"

namespace starling::phase {

void believe(const Model& m, State& s, std::size_t i, std::uint64_t k) {
  // The navigation solution: ground velocity (GNSS measures it, so it
  // contains the wind, which controllers are never told separately).
  const UavState& u = s.uavs[i];
  s.believed_q[i] = u.position;
  s.believed_p[i] = velocity_vector(u);
  if (m.wind.active()) s.believed_p[i] += m.wind.wind(s.gust[i]);
  if (m.gnss.active()) {
    s.believed_q[i] += s.gnss_error[i].total();
    s.believed_p[i] += m.gnss.velocity_error(i, k);
  }
}

void apply_faults(const Model& m, State& s) {
  // A fault at time T acts from the first step at or after T, for good.
  while (s.next_fault < m.faults.size() && m.faults[s.next_fault].at <= m.time(s.step) + 1e-9) {
    const FaultSpec& f = m.faults[s.next_fault++];
    const auto i = static_cast<std::size_t>(f.uav);
    FaultTotals& applied = s.faults_applied;
    ++applied.applied;
    switch (f.kind) {
      case FaultKind::radio:
        applied.radio += s.radio_ok[i];
        s.radio_ok[i] = 0;
        s.any_radio_fault = true;
        break;
      case FaultKind::sensor:
        applied.sensor += s.sensor_ok[i];
        s.sensor_ok[i] = 0;
        break;
      case FaultKind::stop:
        applied.stop += s.flying[i];
        s.flying[i] = 0;
        s.estimates[i].clear();
        s.any_stopped = true;
        break;
    }
  }
}

void update_positions(const Model& m, const State& s, Workspace& w) {
  // A stopped UAV's body is parked far below the flight, apart from the other
  // parked ones, so it touches nothing; the radio and metrics skip it by id.
  for (std::size_t i = 0; i < s.uavs.size(); ++i)
    w.positions[i] = s.flying[i] ? s.uavs[i].position : Vec3(m.parking_spacing * static_cast<double>(i), 0.0, -1.0e6);
}

}  // namespace starling::phase
