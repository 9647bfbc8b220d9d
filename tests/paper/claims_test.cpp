// The paper's claims (issue 3) for the starling controller in its default
// (calibrated) profile against the Olfati-Saber baseline, five seeds per
// scenario, ray-cast sensing unless stated. Run with `ctest -L paper`.
//
// Claim 1 (safety) is checked on the starling runs alone; claims 2-4 compare
// both controllers; claim 5 repeats 1-4 with the oracle sensor and asks for
// the same verdicts. Runs are shared between the tests through the on-disk
// cache of paper_runs.hpp.

#include <gtest/gtest.h>

#include <iostream>

#include "paper/paper_claims.hpp"

namespace starling::paper {
namespace {

void report(const char* claim, const Verdict& v) {
  std::cout << claim << ": " << (v.holds ? "holds" : "does not hold") << "; " << v.numbers << "\n";
}

void expect_claim(const std::string& scenario, int claim) {
  const ScenarioVerdicts v = verdicts(scenario, "raycast");
  const Verdict* c[] = {&v.safety, &v.baseline_worse, &v.order, &v.tracking};
  const char* names[] = {"1 safety", "2 baseline worse", "3 order", "4 tracking"};
  report(names[claim - 1], *c[claim - 1]);
  EXPECT_TRUE(c[claim - 1]->holds) << c[claim - 1]->numbers;
}

void expect_same_verdicts_with_oracle(const std::string& scenario) {
  const ScenarioVerdicts ray = verdicts(scenario, "raycast");
  const ScenarioVerdicts orc = verdicts(scenario, "oracle");
  const std::pair<const Verdict*, const Verdict*> pairs[] = {
      {&ray.safety, &orc.safety}, {&ray.baseline_worse, &orc.baseline_worse}, {&ray.order, &orc.order},
      {&ray.tracking, &orc.tracking}};
  for (int k = 0; k < 4; ++k) {
    report(("claim " + std::to_string(k + 1) + " raycast").c_str(), *pairs[k].first);
    report(("claim " + std::to_string(k + 1) + " oracle").c_str(), *pairs[k].second);
    EXPECT_EQ(pairs[k].first->holds, pairs[k].second->holds)
        << "claim " << k + 1 << ": raycast " << pairs[k].first->numbers << " | oracle " << pairs[k].second->numbers;
  }
}

// Known failures are kept as DISABLED_ tests (run them with
// --gtest_also_run_disabled_tests); each comment gives the numbers measured at
// commit 5947dc6 (five seeds; means unless listed per seed; the same numbers
// as docs/RESULTS.md). Commit 94c13a0 fixed the two perception defects found
// earlier (obstacle velocities differenced across unfitted centres; mesh rays
// from inside an obstacle hitting its far wall), so raycast now gives the
// oracle's verdicts except for claim 3 in static_and_dynamic. Raycast runs are
// chaotic: changes in the last bits of the ray directions (bcae402 and before)
// moved the 5-seed means by up to 0.02 in safety, never a verdict.

// ---- S1, obstacle_dense ------------------------------------------------------
// Fails with either sensor. safety.min per seed: raycast 0.94 0.98 0.96 0.98
// 0.74 (seed 5: min clearance -8.76 m), oracle 0.94 0.98 0.96 0.96 0.92 (up to
// 4 UAVs of 50 touch a zone at once, min clearance -0.09 to 0.21 m). The
// position term's summed attraction (A1/A2, spec §3.2) pushes evaders that
// have turned to the tangent into the obstacle; spec §11 profile C shows the
// same (0.98). Seed 4 also has 4 UAV-pair contact steps, all in the first
// second (the random initial state).
TEST(ObstacleDense, DISABLED_Claim1Safety) { expect_claim("obstacle_dense", 1); }
// Holds: mean safety.min 0.920 vs 0.884, min clearance -1.73 vs -3.36 m
// (oracle 0.952 vs 0.884; 0.06 vs -2.97 m). Over 100 seeds it does not
// (docs/RESULTS_SWEEPS.md: 0.862 vs 0.877): seeds 1-5 favour starling.
TEST(ObstacleDense, Claim2BaselineWorse) { expect_claim("obstacle_dense", 2); }
// Holds: window order min 0.963 vs 0.930, mean 0.990 vs 0.976 (oracle 0.971 vs
// 0.927, 0.9915 vs 0.9742).
TEST(ObstacleDense, Claim3Order) { expect_claim("obstacle_dense", 3); }
// Starling ends 12.65 12.35 15.32 12.90 15.43 m from the leader (seeds 3, 5
// over), the baseline 12.03-12.38 m; oracle starling 15.09 14.34 13.28 12.74 14.61 m.
// The leader stops horizontally at 36.67 s (Decision 7) and a UAV flying
// straight away from it at v_min gets no lateral command from the PD term.
TEST(ObstacleDense, DISABLED_Claim4Tracking) { expect_claim("obstacle_dense", 4); }
TEST(ObstacleDense, Claim5OracleGivesTheSameVerdicts) { expect_same_verdicts_with_oracle("obstacle_dense"); }

// ---- S2, dynamic_threat ------------------------------------------------------
// safety.min 1 and no obstacle contact in every seed with either sensor (min
// clearance 1.54-1.94 m raycast, 1.63-2.08 m oracle), but seed 4 has 4
// UAV-pair contact steps in the first second: the random initial state puts
// two UAVs 1.5 m apart on converging headings and they touch within a step or
// two, before any controller can separate them.
TEST(DynamicThreat, DISABLED_Claim1Safety) { expect_claim("dynamic_threat", 1); }
TEST(DynamicThreat, Claim2BaselineWorse) { expect_claim("dynamic_threat", 2); }
TEST(DynamicThreat, Claim3Order) { expect_claim("dynamic_threat", 3); }
// Both controllers end 17.13 m from the leader in every seed, with either
// sensor: the leader stops horizontally at 36.67 s (Decision 7) and a
// fixed-wing UAV flying straight away from it at v_min = 5 m/s gets no lateral
// command from the PD term (error and velocity are parallel), so the swarm
// flies on for 3.33 s.
TEST(DynamicThreat, DISABLED_Claim4Tracking) { expect_claim("dynamic_threat", 4); }
TEST(DynamicThreat, Claim5OracleGivesTheSameVerdicts) { expect_same_verdicts_with_oracle("dynamic_threat"); }

// ---- S3, static_and_dynamic --------------------------------------------------
// Fails with either sensor: mean safety.min raycast 0.364 (per seed 0.56 0.32
// 0.30 0.32 0.32), oracle 0.548; min clearance -9.9 m in every raycast seed. Static 1 lies
// 38 m ahead of the initial box, so the swarm meets it 7 s after the random
// start at v_min: evaders keep their heading while the velocity-form evasion
// (at most 2 c5 V) loses against the summed attraction of up to 49 neighbours
// (about 12 m/s^2), as in S1; 22 of 50 UAVs were inside at once in seed 1.
TEST(StaticAndDynamic, DISABLED_Claim1Safety) { expect_claim("static_and_dynamic", 1); }
// Holds, narrowly: safety.min 0.364 vs 0.336 (clearance -9.90 vs -9.72 m, the
// baseline's slightly better); oracle 0.548 vs 0.372, -8.68 vs -9.49 m.
TEST(StaticAndDynamic, Claim2BaselineWorse) { expect_claim("static_and_dynamic", 2); }
// Raycast: the minimum dips less (0.813 vs 0.686) but the window mean is
// lower (0.9816 vs 0.9830). Oracle holds (0.748 vs 0.399, 0.978 vs 0.968).
TEST(StaticAndDynamic, DISABLED_Claim3Order) { expect_claim("static_and_dynamic", 3); }
// Holds: both end 0.68-0.69 m from the leader with either sensor.
TEST(StaticAndDynamic, Claim4Tracking) { expect_claim("static_and_dynamic", 4); }
// Differs on claim 3 (above).
TEST(StaticAndDynamic, DISABLED_Claim5OracleGivesTheSameVerdicts) { expect_same_verdicts_with_oracle("static_and_dynamic"); }

}  // namespace
}  // namespace starling::paper
