// Run totals of Simulation for the summary: the range sensors' and trackers'
// counts and the radio's, summed over UAVs in id order.

#include "starling/sim/simulation.hpp"

namespace starling {

PerceptionTotals Simulation::perception_totals() const {
  PerceptionTotals total;
  for (std::size_t i = 0; i < state_.uavs.size(); ++i) {
    total.readings += state_.sensed[i].readings;
    total.returns += state_.sensed[i].returns;
    total.dropped_returns += state_.sensed[i].dropped_returns;
    total.tracks_confirmed += state_.perception[i].counts().confirmed;
    total.tracks_dropped += state_.perception[i].counts().dropped;
    total.track_manoeuvres += state_.perception[i].counts().manoeuvres;
  }
  return total;
}

RadioTotals Simulation::radio_totals() const {
  RadioTotals total;
  for (const RadioTotals& c : state_.radio_counts) {
    total.broadcasts += c.broadcasts;
    total.in_range += c.in_range;
    total.received += c.received;
    total.lost += c.lost;
  }
  return total;
}

}  // namespace starling
