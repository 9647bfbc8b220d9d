// The flight-condition and fault parts of Simulation's step (docs/MODEL.md,
// Flight conditions): what each UAV believes of its own state, faults whose
// time has come, and where the world places the bodies of the UAVs.

#include "starling/sim/simulation.hpp"

namespace starling {

void Simulation::believe(std::size_t i, std::uint64_t k) {
  // The navigation solution: ground velocity (GNSS measures it, so it
  // contains the wind, which controllers are never told separately).
  const UavState& u = uavs_[i];
  believed_q_[i] = u.position;
  believed_p_[i] = velocity_vector(u);
  if (wind_model_.active()) believed_p_[i] += wind_model_.wind(gust_[i]);
  if (gnss_model_.active()) {
    believed_q_[i] += gnss_error_[i].total();
    believed_p_[i] += gnss_model_.velocity_error(i, k);
  }
}

void Simulation::apply_faults() {
  // A fault at time T acts from the first step at or after T, for good.
  while (next_fault_ < faults_.size() && faults_[next_fault_].at <= time() + 1e-9) {
    const FaultSpec& f = faults_[next_fault_++];
    const auto i = static_cast<std::size_t>(f.uav);
    ++faults_applied_.applied;
    switch (f.kind) {
      case FaultKind::radio:
        faults_applied_.radio += radio_ok_[i];
        radio_ok_[i] = 0;
        any_radio_fault_ = true;
        break;
      case FaultKind::sensor:
        faults_applied_.sensor += sensor_ok_[i];
        sensor_ok_[i] = 0;
        break;
      case FaultKind::stop:
        faults_applied_.stop += flying_[i];
        flying_[i] = 0;
        estimates_[i].clear();
        any_stopped_ = true;
        break;
    }
  }
}

void Simulation::update_positions() {
  // A stopped UAV's body is parked far below the flight, apart from the other
  // parked ones, so it touches nothing; the radio and metrics skip it by id.
  const double spacing = 4.0 * scenario_.vehicle.body_radius + 1.0;
  for (std::size_t i = 0; i < uavs_.size(); ++i)
    positions_[i] = flying_[i] ? uavs_[i].position : Vec3(spacing * static_cast<double>(i), 0.0, -1.0e6);
}

}  // namespace starling
