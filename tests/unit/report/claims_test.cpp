// Claim verdicts from hand-made run statistics: each rule of docs/REPORTS.md
// ("How the claims are judged") on both sides of its threshold.

#include "starling/report/claims.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <map>

namespace starling::report {
namespace {

/// A complete run whose metrics are those of a clean pass, changed by `set`.
RunStats run(const std::string& controller, std::uint64_t seed, const std::map<std::string, double>& set = {}) {
  std::map<std::string, double> v = {{"safety.min", 1.0},
                                     {"min_obstacle_clearance.min", 3.0},
                                     {"min_uav_distance.min", 1.5},
                                     {"order.mean", 0.98},
                                     {"order.min", 0.4},
                                     {"avoidance.order_min", 0.9},
                                     {"avoidance.order_mean", 0.97},
                                     {"tracking_error.mean", 4.0},
                                     {"final.tracking_error", 3.0},
                                     {"final.altitude_error", 0.1},
                                     {"contacts.obstacle_pair_contacts_total", 0},
                                     {"contacts.uavs_ever_in_obstacle_zone", 0},
                                     {"contacts.uav_pair_contacts_total", 0},
                                     {"virtual_zone_uavs.max", 5},
                                     {"evading.max", 10},
                                     {"following.max", 8}};
  for (const auto& [k, x] : set) v[k] = x;
  RunStats r;
  r.controller = controller;
  r.seed = seed;
  r.complete = true;
  r.status = "complete";
  r.window.found = std::isfinite(v["avoidance.order_min"]);
  for (const MetricDef& m : metric_defs()) r.values.push_back(v.at(std::string(m.key)));
  return r;
}

std::vector<RunStats> runs(const std::string& c, const std::map<std::string, double>& set = {}) {
  return {run(c, 1, set), run(c, 2, set)};
}

TEST(Claims, AllHoldWhenTheBaselineIsWorseEverywhere) {
  const auto p = runs("starling");
  const auto b = runs("olfati_saber", {{"safety.min", 0.96},
                                       {"min_obstacle_clearance.min", 1.0},
                                       {"avoidance.order_min", 0.7},
                                       {"avoidance.order_mean", 0.9}});
  const auto c = judge_claims(p, b, 50, 12);
  ASSERT_EQ(c.size(), 4u);
  for (const Claim& claim : c) EXPECT_EQ(claim.verdict, Verdict::held) << claim.sentence;
  EXPECT_NE(c[1].sentence.find("on both safety and clearance"), std::string::npos) << c[1].sentence;
  EXPECT_NE(c[1].sentence.find("2.00 m closer"), std::string::npos) << c[1].sentence;
}

TEST(Claims, SafetyFailsOnAnyContact) {
  const auto p =
      std::vector<RunStats>{run("starling", 1), run("starling", 2, {{"contacts.uav_pair_contacts_total", 3}})};
  const auto c = judge_claims(p, runs("olfati_saber"), 50, 12);
  EXPECT_EQ(c[0].verdict, Verdict::not_held);
  EXPECT_NE(c[0].sentence.find("1 of 2 runs (seed 2)"), std::string::npos) << c[0].sentence;
}

TEST(Claims, BaselineMustBeMeasurablyWorse) {
  // 3 cm closer is below the 5 cm resolution; equal safety is not worse.
  const auto b = runs("olfati_saber", {{"min_obstacle_clearance.min", 2.97}});
  EXPECT_EQ(judge_claims(runs("starling"), b, 50, 12)[1].verdict, Verdict::not_held);
  // One UAV of 50 in one of two seeds is enough.
  const auto b2 = std::vector<RunStats>{run("olfati_saber", 1, {{"safety.min", 0.98}}), run("olfati_saber", 2)};
  const Claim c = judge_claims(runs("starling"), b2, 50, 12)[1];
  EXPECT_EQ(c.verdict, Verdict::held) << c.sentence;
  EXPECT_NE(c.sentence.find("on safety:"), std::string::npos) << c.sentence;
  EXPECT_EQ(judge_claims(runs("starling"), b2, 50, 0)[1].verdict, Verdict::not_judged);
}

TEST(Claims, OrderDuringAvoidanceNeedsBothMinimumAndMean) {
  const auto higher_mean_deeper_dip =
      runs("olfati_saber", {{"avoidance.order_min", 0.95}, {"avoidance.order_mean", 0.9}});
  EXPECT_EQ(judge_claims(runs("starling"), higher_mean_deeper_dip, 50, 12)[2].verdict, Verdict::partly_held);
  const auto better = runs("olfati_saber", {{"avoidance.order_min", 0.95}, {"avoidance.order_mean", 0.99}});
  EXPECT_EQ(judge_claims(runs("starling"), better, 50, 12)[2].verdict, Verdict::not_held);
  const auto none = runs("olfati_saber", {{"avoidance.order_min", NAN}, {"avoidance.order_mean", NAN}});
  EXPECT_EQ(judge_claims(runs("starling"), none, 50, 12)[2].verdict, Verdict::not_judged);
}

TEST(Claims, TrackingWithinFifteenMetresForBoth) {
  const auto far =
      std::vector<RunStats>{run("olfati_saber", 1), run("olfati_saber", 2, {{"final.tracking_error", 15.5}})};
  const Claim c = judge_claims(runs("starling"), far, 50, 12)[3];
  EXPECT_EQ(c.verdict, Verdict::partly_held);
  EXPECT_NE(c.sentence.find("the olfati_saber swarm did not end within 15 m"), std::string::npos) << c.sentence;
  const Claim both = judge_claims(far, far, 50, 12)[3];
  EXPECT_EQ(both.verdict, Verdict::not_held);
  EXPECT_NE(both.sentence.find("neither swarm ended within 15 m"), std::string::npos) << both.sentence;
  const auto edge = runs("olfati_saber", {{"final.tracking_error", 15.0}});
  EXPECT_EQ(judge_claims(runs("starling"), edge, 50, 12)[3].verdict, Verdict::held);
}

TEST(Claims, IncompleteRunsLeaveEveryClaimUnjudged) {
  auto p = runs("starling");
  p[1].complete = false;
  for (const Claim& c : judge_claims(p, runs("olfati_saber"), 50, 12)) {
    EXPECT_EQ(c.verdict, Verdict::not_judged);
    EXPECT_NE(c.sentence.find("1 of 4 runs did not complete"), std::string::npos) << c.sentence;
  }
}

TEST(RunStats, SpreadSkipsUndefinedValues) {
  const std::vector<RunStats> r = {run("a", 1, {{"min_uav_distance.min", NAN}}),
                                   run("a", 2, {{"min_uav_distance.min", 2.0}}),
                                   run("a", 3, {{"min_uav_distance.min", 4.0}})};
  const Spread s = spread(r, "min_uav_distance.min");
  EXPECT_EQ(s.count, 2);
  EXPECT_DOUBLE_EQ(s.mean, 3.0);
  EXPECT_DOUBLE_EQ(s.min, 2.0);
  EXPECT_DOUBLE_EQ(s.max, 4.0);
  const Spread none = spread({run("a", 1, {{"min_uav_distance.min", NAN}})}, "min_uav_distance.min");
  EXPECT_EQ(none.count, 0);
  EXPECT_EQ(format_fixed(none.mean, 2), "n/a");
}

TEST(RunStats, FixedFormatting) {
  EXPECT_EQ(format_fixed(1.23456, 3), "1.235");
  EXPECT_EQ(format_fixed(-0.0001, 2), "0.00");
  EXPECT_EQ(format_fixed(-1.5, 0), "-2");
  EXPECT_EQ(format_fixed(INFINITY, 1), "n/a");
}

}  // namespace
}  // namespace starling::report
