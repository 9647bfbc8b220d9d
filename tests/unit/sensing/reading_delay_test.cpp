#include "starling/sensing/reading_delay.hpp"

#include <gtest/gtest.h>

namespace starling {
namespace {

SensorReading reading_at(double t) {
  SensorReading r;
  r.time = t;
  r.ranges = {t};
  return r;
}

TEST(ReadingDelay, AReadingArrivesLatencyAfterItWasTaken) {
  ReadingDelay delay(0.1, 40.0);
  const double dt = 0.025;
  std::vector<double> arrivals;  // (taken, delivered) pairs, flattened
  for (int k = 0; k <= 40; ++k) {
    const double t = k * dt;
    delay.push(reading_at(t));
    for (const SensorReading* r = delay.arrived(t); r; r = delay.arrived(t)) {
      arrivals.push_back(r->time);
      arrivals.push_back(t);
      delay.pop();
    }
  }
  ASSERT_EQ(arrivals.size(), 2u * 37);  // readings taken at 0 ... 0.9 s have arrived by 1.0 s
  for (std::size_t k = 0; k < arrivals.size(); k += 2) EXPECT_NEAR(arrivals[k + 1] - arrivals[k], 0.1, 1e-9);
}

TEST(ReadingDelay, MoreReadingsInFlightThanPlannedAreKeptInOrder) {
  ReadingDelay delay(0.1, 1.0);  // planned for 1 Hz, fed at 100 Hz
  for (int k = 0; k < 20; ++k) delay.push(reading_at(0.01 * k));
  double last = -1;
  int delivered = 0;
  for (const SensorReading* r = delay.arrived(1.0); r; r = delay.arrived(1.0)) {
    EXPECT_GT(r->time, last);
    last = r->time;
    ++delivered;
    delay.pop();
  }
  EXPECT_EQ(delivered, 20);
}

}  // namespace
}  // namespace starling
