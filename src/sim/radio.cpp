#include "starling/sim/radio.hpp"

#include <algorithm>
#include <cmath>

#include "starling/common/rng.hpp"

namespace starling {

Radio::Radio(const RadioConfig& config, double dt, std::uint64_t seed)
    : dt_(dt), loss_(config.loss), rate_(config.rate_hz), timeout_(config.timeout), seed_(seed) {
  delay_steps_ = static_cast<int>(std::llround(config.delay / dt));
  const bool every_step = rate_ == 0.0 || rate_ * dt >= 1.0;
  // Longest gap between two broadcasts, in steps.
  const std::int64_t period = every_step ? 1 : static_cast<std::int64_t>(std::ceil(1.0 / (rate_ * dt) - 1e-9));
  auto_keep_ = delay_steps_ + period;
  ideal_ = loss_ == 0.0 && delay_steps_ == 0 && every_step && timeout_ < dt;
}

bool Radio::sends_at(std::int64_t k) const {
  if (k == 0 || rate_ == 0.0) return true;
  const double r = rate_ * dt_;
  return std::floor(static_cast<double>(k) * r + 1e-9) > std::floor(static_cast<double>(k - 1) * r + 1e-9);
}

void Radio::receive(RadioMemory& held, int uav, std::int64_t sent_step, std::span<const int> heard,
                    std::span<const NeighbourBroadcast> sent, RadioTotals& totals) const {
  // One key per (receiver, send step); the sender id indexes the draw.
  const CounterRng rng(seed_, rng_stream::kRadioLoss, static_cast<std::uint64_t>(uav), static_cast<std::uint64_t>(sent_step));
  auto it = held.begin();
  for (int j : heard) {
    ++totals.in_range;
    if (loss_ > 0.0 && rng.uniform01(static_cast<std::uint64_t>(j)) < loss_) {
      ++totals.lost;
      continue;
    }
    ++totals.received;
    it = std::lower_bound(it, held.end(), j, [](const RadioHeld& h, int id) { return h.state.id < id; });
    const RadioHeld fresh{sent[static_cast<std::size_t>(j)], sent_step};
    if (it != held.end() && it->state.id == j) *it = fresh;
    else it = held.insert(it, fresh);
    ++it;
  }
}

void Radio::forget(RadioMemory& held, std::int64_t step) const {
  std::erase_if(held, [&](const RadioHeld& h) {
    const std::int64_t age = step - h.sent;
    if (timeout_ == 0.0) return age >= auto_keep_;
    return static_cast<double>(age) * dt_ > timeout_ + 1e-9;
  });
}

void Radio::inbox(const RadioMemory& held, std::int64_t step, std::vector<NeighbourBroadcast>& out) const {
  out.clear();
  for (const RadioHeld& h : held) {
    NeighbourBroadcast b = h.state;
    b.q += h.state.p * (static_cast<double>(step - h.sent) * dt_);  // dead reckoning to now
    out.push_back(b);
  }
}

}  // namespace starling
