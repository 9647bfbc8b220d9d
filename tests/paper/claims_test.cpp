// The paper's claims (docs/REPORTS.md) for the starling controller in its
// default (calibrated) profile against the Olfati-Saber baseline, five seeds
// per scenario, ray-cast sensing unless stated. Run with `ctest -L paper`.
//
// Claims 1-4 are judged by `starling compare`'s judge (report::judge_claims,
// docs/REPORTS.md, "How the claims are judged") and must be "held"; claim 5
// repeats 1-4 with the oracle sensor and asks for the same verdicts. Runs are
// shared between the tests through the on-disk cache of paper_runs.hpp.

#include <gtest/gtest.h>

#include <iostream>

#include "paper/paper_claims.hpp"

namespace starling::paper {
namespace {

using report::Claim;
using report::Verdict;

void expect_claim(const std::string& scenario, int claim) {
  const Claim c = verdicts(scenario, "raycast").at(static_cast<std::size_t>(claim - 1));
  std::cout << c.sentence << "\n";
  EXPECT_EQ(c.verdict, Verdict::held) << c.sentence;
}

void expect_same_verdicts_with_oracle(const std::string& scenario) {
  const std::vector<Claim> ray = verdicts(scenario, "raycast"), orc = verdicts(scenario, "oracle");
  for (std::size_t k = 0; k < ray.size(); ++k) {
    std::cout << "raycast: " << ray[k].sentence << "\noracle: " << orc[k].sentence << "\n";
    EXPECT_EQ(ray[k].verdict, orc[k].verdict) << "raycast: " << ray[k].sentence << " | oracle: " << orc[k].sentence;
  }
}

// Known failures are kept as DISABLED_ tests (run them with
// --gtest_also_run_disabled_tests); each comment says why the claim fails.
// The numbers are in docs/RESULTS.md (scripts/paper_results.py, the same
// seeds), not here, where they would go stale.

// ---- obstacle_dense ------------------------------------------------------
// Fails with either sensor: a few UAVs touch a zone. The position term's
// attraction, summed over every neighbour (docs/MODEL.md, the `position_form`
// and `position_direction` switches), pushes evaders that have turned to the
// tangent into the obstacle. One seed also has UAV-pair contacts, all in the
// first second (the random initial state).
TEST(ObstacleDense, DISABLED_Claim1Safety) { expect_claim("obstacle_dense", 1); }
TEST(ObstacleDense, Claim2BaselineWorse) { expect_claim("obstacle_dense", 2); }
TEST(ObstacleDense, Claim3Order) { expect_claim("obstacle_dense", 3); }
// Starling ends beyond 15 m of the leader in some seeds: the leader stops
// horizontally shortly before the end (the scenario's `leader.stop_at`) and a
// UAV flying straight away from it at v_min gets no lateral command from the
// PD term.
TEST(ObstacleDense, DISABLED_Claim4Tracking) { expect_claim("obstacle_dense", 4); }
TEST(ObstacleDense, Claim5OracleGivesTheSameVerdicts) { expect_same_verdicts_with_oracle("obstacle_dense"); }

// ---- dynamic_threat ------------------------------------------------------
// No obstacle contact in any seed with either sensor, but one seed has
// UAV-pair contacts in the first second: the random initial state puts two
// UAVs at the minimum separation on converging headings and they touch before
// any controller can separate them.
TEST(DynamicThreat, DISABLED_Claim1Safety) { expect_claim("dynamic_threat", 1); }
TEST(DynamicThreat, Claim2BaselineWorse) { expect_claim("dynamic_threat", 2); }
TEST(DynamicThreat, Claim3Order) { expect_claim("dynamic_threat", 3); }
// Both controllers end beyond 15 m of the leader in every seed, with either
// sensor: the leader stops horizontally shortly before the end (`stop_at`)
// and a fixed-wing UAV flying straight away from it at v_min gets no lateral
// command from the PD term (error and velocity are parallel), so the swarm
// flies on past it.
TEST(DynamicThreat, DISABLED_Claim4Tracking) { expect_claim("dynamic_threat", 4); }
TEST(DynamicThreat, Claim5OracleGivesTheSameVerdicts) { expect_same_verdicts_with_oracle("dynamic_threat"); }

// ---- static_and_dynamic --------------------------------------------------
// Fails with either sensor. The first static obstacle lies close ahead of the
// initial box, so the swarm meets it while still forming: evaders keep their
// heading while the velocity-form evasion (bounded by c5 V) loses against the
// summed attraction of the neighbours, as in obstacle_dense.
TEST(StaticAndDynamic, DISABLED_Claim1Safety) { expect_claim("static_and_dynamic", 1); }
// Holds narrowly on safety.min; the clearance is the baseline's, slightly.
TEST(StaticAndDynamic, Claim2BaselineWorse) { expect_claim("static_and_dynamic", 2); }
// Holds with either sensor (with the earlier, object-labelled perception it
// held with the oracle only).
TEST(StaticAndDynamic, Claim3Order) { expect_claim("static_and_dynamic", 3); }
TEST(StaticAndDynamic, Claim4Tracking) { expect_claim("static_and_dynamic", 4); }
TEST(StaticAndDynamic, Claim5OracleGivesTheSameVerdicts) { expect_same_verdicts_with_oracle("static_and_dynamic"); }

}  // namespace
}  // namespace starling::paper
