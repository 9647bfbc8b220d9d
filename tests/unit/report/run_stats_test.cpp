// The avoidance window (the one definition behind claim 3, docs/REPORTS.md)
// and the JSON form of a run's statistics that `starling stats` prints and the
// paper tests cache.

#include "starling/report/run_stats.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace starling::report {
namespace {

Metrics sample(double t, double clearance, double order) {
  Metrics m;
  m.t = t;
  m.min_obstacle_clearance = clearance;
  m.order = order;
  return m;
}

TEST(AvoidanceWindow, RunsFromTheFirstToTheLastSampleWithinSensorRange) {
  // In range at t = 1 and t = 3; the sample between them, out of range, is inside the window.
  const std::vector<Metrics> m = {sample(0, 40, 0.2), sample(1, 10, 0.9), sample(2, 30, 0.6), sample(3, 15, 0.9),
                                  sample(4, 50, 0.1)};
  const AvoidanceWindow w = avoidance_window(m, 15.0);
  ASSERT_TRUE(w.found);
  EXPECT_EQ(w.t0, 1.0);
  EXPECT_EQ(w.t1, 3.0);
  EXPECT_EQ(w.order_min, 0.6);
  EXPECT_DOUBLE_EQ(w.order_mean, 0.8);
}

TEST(AvoidanceWindow, IsEmptyWhenNoUavComesWithinRange) {
  const double inf = std::numeric_limits<double>::infinity();
  EXPECT_FALSE(avoidance_window({sample(0, inf, 1.0), sample(1, 20, 1.0)}, 15.0).found);
}

TEST(RunStatsJson, RoundTripsEveryValueAndTheWindow) {
  RunStats s;
  s.controller = "starling";
  s.seed = 7;
  s.complete = true;
  s.status = "complete";
  s.window = {true, 1.5, 9.25, 0.5, 0.75};
  for (std::size_t k = 0; k < metric_defs().size(); ++k) s.values.push_back(0.1 * static_cast<double>(k) + 1.0 / 3);
  s.values[1] = std::numeric_limits<double>::quiet_NaN();  // undefined: written as null
  s.values[5] = 0.5, s.values[6] = 0.75;                  // the window's order, as run_stats() sets them
  const nlohmann::ordered_json j = to_json(s);
  EXPECT_TRUE(j["metrics"][std::string(metric_defs()[1].key)].is_null());
  const RunStats back = run_stats_from_json(nlohmann::ordered_json::parse(j.dump()));
  EXPECT_EQ(back.controller, "starling");
  EXPECT_EQ(back.seed, 7u);
  EXPECT_TRUE(back.complete);
  EXPECT_EQ(back.window.t0, 1.5);
  EXPECT_EQ(back.window.t1, 9.25);
  EXPECT_EQ(back.window.order_min, 0.5);
  ASSERT_EQ(back.values.size(), s.values.size());
  for (std::size_t k = 0; k < s.values.size(); ++k) {
    if (k == 1) continue;
    EXPECT_EQ(back.values[k], s.values[k]) << metric_defs()[k].key;
  }
  EXPECT_TRUE(std::isnan(back.values[1]));
}

}  // namespace
}  // namespace starling::report
