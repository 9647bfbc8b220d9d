#include "starling/sensing/reading_delay.hpp"

#include <cmath>

namespace starling {

ReadingDelay::ReadingDelay(double latency, double rate_hz)
    : latency_(latency), slots_(static_cast<std::size_t>(std::ceil(latency * rate_hz)) + 2) {}

void ReadingDelay::push(const SensorReading& reading) {
  if (size_ == slots_.size()) {  // more in flight than the rate allows (a rate above 1/dt): grow once
    std::vector<SensorReading> grown(slots_.size() * 2);
    for (std::size_t k = 0; k < size_; ++k) grown[k] = std::move(slots_[(head_ + k) % slots_.size()]);
    slots_ = std::move(grown);
    head_ = 0;
  }
  SensorReading& slot = slots_[(head_ + size_) % slots_.size()];
  slot.time = reading.time;
  slot.origin = reading.origin;
  slot.heading = reading.heading;
  slot.ranges.assign(reading.ranges.begin(), reading.ranges.end());
  ++size_;
}

const SensorReading* ReadingDelay::arrived(double t) const {
  if (size_ == 0) return nullptr;
  const SensorReading& oldest = slots_[head_];
  // Slack of a nanosecond: t is step * dt, and latency a multiple of dt must arrive on its step.
  return oldest.time + latency_ <= t + 1e-9 ? &oldest : nullptr;
}

void ReadingDelay::pop() {
  head_ = (head_ + 1) % slots_.size();
  --size_;
}

}  // namespace starling
