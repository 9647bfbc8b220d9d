#pragma once
// Sensor latency (docs/MODEL.md, Sensing): readings wait in a per-UAV queue
// until `latency` has passed since they were taken. Slots are reused, so a
// step does not allocate once the queue has filled.

#include <cstddef>
#include <vector>

#include "starling/sensing/range_sensor.hpp"

namespace starling {

class ReadingDelay {
 public:
  ReadingDelay() = default;
  /// Room for the readings in flight at `rate_hz` over `latency` s.
  ReadingDelay(double latency, double rate_hz);

  void push(const SensorReading& reading);
  /// The oldest reading if it has arrived by time t, else nullptr.
  const SensorReading* arrived(double t) const;
  void pop();
  /// Calls v(name, reading) for the readings in flight, oldest first (the
  /// simulation's State hash): where the ring starts is left out.
  template <class V>
  void visit_state(V&& v) const {
    v("in_flight", size_);
    for (std::size_t k = 0; k < size_; ++k) v("reading", slots_[(head_ + k) % slots_.size()]);
  }

 private:
  double latency_ = 0.0;
  std::vector<SensorReading> slots_;
  std::size_t head_ = 0, size_ = 0;
};

}  // namespace starling
