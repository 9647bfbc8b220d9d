// Run totals of Simulation for the summary: the range sensors' and trackers'
// counts and the radio's, summed over UAVs in id order.

#include "starling/sim/simulation.hpp"

namespace starling {

PerceptionTotals Simulation::perception_totals() const {
  PerceptionTotals total;
  for (std::size_t i = 0; i < uavs_.size(); ++i) {
    total.readings += sensed_[i].readings;
    total.returns += sensed_[i].returns;
    total.dropped_returns += sensed_[i].dropped_returns;
    total.tracks_confirmed += perception_[i].counts().confirmed;
    total.tracks_dropped += perception_[i].counts().dropped;
  }
  return total;
}

RadioTotals Simulation::radio_totals() const {
  RadioTotals total;
  for (const RadioTotals& c : radio_counts_) {
    total.broadcasts += c.broadcasts;
    total.in_range += c.in_range;
    total.received += c.received;
    total.lost += c.lost;
  }
  return total;
}

}  // namespace starling
