// Phase "communicate": every UAV broadcasts its believed state; the radio
// (range, loss, delay, rate, timeout) decides who hears what, for the next step.

#include <algorithm>
#include <cmath>
#include <limits>

#include "step.hpp"

namespace starling::phase {

void communicate(const Model& m, State& s, Workspace& w) {
  // Broadcasts of the state just reached (as each UAV believes it); they are
  // what every UAV decides from at the next step. The same neighbour query
  // (true positions) gives the metrics' nearest-neighbour distances, so
  // neighbours are searched once per step.
  const bool rebuild = w.neighbours.begin_step(w.positions);
  const std::int64_t k = s.step;
  RadioRound& round = s.round_at(k);
  round.step = k;
  round.sent = m.radio.sends_at(k);
  const bool ideal = m.radio.ideal();
  w.parallel.for_each(s.uavs.size(), [&](std::size_t i, Scratch&) {
    round.broadcasts[i] = {static_cast<int>(i), s.believed_q[i], s.believed_p[i], s.modes[i]};
    std::vector<int>& heard = round.heard[i];
    if (!s.flying[i]) {
      heard.clear();
      w.nearest[i] = std::numeric_limits<double>::infinity();
      return;
    }
    if (rebuild) w.neighbours.refill(i);
    double nearest2 = w.neighbours.query(i, heard);
    if (s.any_stopped) {
      std::erase_if(heard, [&](int j) { return !s.flying[static_cast<std::size_t>(j)]; });
      nearest2 = std::numeric_limits<double>::infinity();
      for (int j : heard)
        nearest2 = std::min(nearest2, (w.positions[static_cast<std::size_t>(j)] - w.positions[i]).squaredNorm());
    }
    w.nearest[i] = std::sqrt(nearest2);
    // Who could hear whom: a silent radio neither sends nor receives.
    if (!round.sent || !s.radio_ok[i]) heard.clear();
    else if (s.any_radio_fault) std::erase_if(heard, [&](int j) { return !s.radio_ok[static_cast<std::size_t>(j)]; });
    RadioTotals& counts = s.radio_counts[i];
    if (round.sent && s.radio_ok[i]) ++counts.broadcasts;
    if (ideal) {
      counts.in_range += static_cast<std::int64_t>(heard.size());
      counts.received += static_cast<std::int64_t>(heard.size());
    }
  }, kRadioLoopSerialBelow);
  if (ideal) return;
  // Delivery reads every sender's slot of the round, so it runs after the round is written.
  const std::int64_t from = k - m.radio.delay_steps();
  w.parallel.for_each(s.uavs.size(), [&](std::size_t i, Scratch&) {
    RadioMemory& held = s.held[i];
    if (from >= 0 && s.flying[i] && s.radio_ok[i]) {
      const RadioRound& r = s.round_at(from);
      if (r.step == from && r.sent)
        m.radio.receive(held, static_cast<int>(i), from, r.heard[i], r.broadcasts, s.radio_counts[i]);
    }
    m.radio.forget(held, k);
  }, kRadioLoopSerialBelow);
}

}  // namespace starling::phase
