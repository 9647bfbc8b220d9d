// Simulation's State: snapshot, restore and hash. A run continued from a
// restored state is the run that was never interrupted, in the same or in a
// second Simulation of the scenario, on one thread or two.

#include "starling/sim/simulation.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <string>
#include <tuple>
#include <vector>

#include "starling/common/errors.hpp"
#include "support/test_support.hpp"

namespace starling {
namespace {

struct Continuation {
  std::uint64_t hash = 0;
  std::vector<UavState> uavs;
  Metrics metrics;
};

Continuation continue_for(Simulation& sim, int steps) {
  for (int k = 0; k < steps; ++k) sim.step();
  return {sim.state_hash(), {sim.uavs().begin(), sim.uavs().end()}, sim.metrics()};
}

/// Bit-for-bit equal UAV states and metrics, and the same hash.
void expect_identical(const Continuation& a, const Continuation& b) {
  EXPECT_EQ(a.hash, b.hash);
  ASSERT_EQ(a.uavs.size(), b.uavs.size());
  for (std::size_t i = 0; i < a.uavs.size(); ++i) {
    SCOPED_TRACE("UAV " + std::to_string(i));
    EXPECT_EQ(a.uavs[i].position, b.uavs[i].position);
    EXPECT_EQ(a.uavs[i].psi, b.uavs[i].psi);
    EXPECT_EQ(a.uavs[i].V, b.uavs[i].V);
    EXPECT_EQ(a.uavs[i].hdot, b.uavs[i].hdot);
  }
  EXPECT_EQ(a.metrics.order, b.metrics.order);
  EXPECT_EQ(a.metrics.min_obstacle_clearance, b.metrics.min_obstacle_clearance);
}

/// The field two states differ in, "" if none (for failure messages).
std::string first_difference(const State& a, const State& b) {
  const auto ha = state_field_hashes(a), hb = state_field_hashes(b);
  for (std::size_t k = 0; k < ha.size(); ++k)
    if (ha[k].second != hb[k].second) return ha[k].first;
  return "";
}

// (scenario, conditions, threads)
using RestoreCase = std::tuple<std::string, std::string, int>;

class StateRestore : public ::testing::TestWithParam<RestoreCase> {
 protected:
  Scenario scenario() const {
    const auto& [name, conditions, threads] = GetParam();
    return test::shipped_scenario(name, {"conditions=" + conditions, "swarm.count=16"});
  }
  int threads() const { return std::get<2>(GetParam()); }
  /// A step in the middle of the first encounter with obstacles (of 16 UAVs).
  int snapshot_step() const {
    const std::string& name = std::get<0>(GetParam());
    return name == "obstacle_dense" ? 300 : name == "dynamic_threat" ? 600 : 200;
  }
};

TEST_P(StateRestore, ContinuesAsIfNeverInterrupted) {
  const int before = snapshot_step(), kAfter = 160;
  const Scenario s = scenario();
  Simulation sim(s, threads());
  for (int k = 0; k < before; ++k) sim.step();
  const State snap = sim.snapshot();
  const std::uint64_t at_snapshot = sim.state_hash();
  // The snapshot is taken while UAVs track and steer around obstacles.
  std::size_t latched = 0, estimates = 0;
  for (std::size_t i = 0; i < snap.uavs.size(); ++i) {
    latched += snap.controller[i].rotation.entries().size();
    estimates += snap.estimates[i].size();
  }
  EXPECT_GT(latched, 0u);
  EXPECT_GT(estimates, 0u);
  const Continuation first = continue_for(sim, kAfter);
  EXPECT_NE(first.hash, at_snapshot);

  sim.restore(snap);
  EXPECT_EQ(sim.state_hash(), at_snapshot);
  EXPECT_EQ(sim.step_index(), before);
  const Continuation again = continue_for(sim, kAfter);
  expect_identical(first, again);
  EXPECT_EQ(first_difference(sim.state(), sim.snapshot()), "");

  // A second Simulation of the scenario, on the other thread count.
  Simulation other(s, 3 - threads());
  other.restore(snap);
  EXPECT_EQ(other.state_hash(), at_snapshot);
  const Continuation elsewhere = continue_for(other, kAfter);
  expect_identical(first, elsewhere);
  EXPECT_EQ(first_difference(sim.state(), other.state()), "");
}

TEST_P(StateRestore, AStateTakenAfterSensingAheadContinuesIdentically) {
  const Scenario s = scenario();
  Simulation sim(s, threads());
  for (int k = 0; k < snapshot_step(); ++k) sim.step();
  sim.sense_ahead();
  const State snap = sim.snapshot();
  const Continuation first = continue_for(sim, 60);
  Simulation other(s, threads());
  other.restore(snap);
  expect_identical(first, continue_for(other, 60));
}

INSTANTIATE_TEST_SUITE_P(Scenarios, StateRestore,
                         ::testing::Combine(::testing::Values("obstacle_dense", "dynamic_threat", "static_and_dynamic"),
                                            ::testing::Values("ideal", "realistic"), ::testing::Values(1, 2)),
                         [](const ::testing::TestParamInfo<RestoreCase>& info) {
                           return std::get<0>(info.param) + "_" + std::get<1>(info.param) + "_" +
                                  std::to_string(std::get<2>(info.param)) + "threads";
                         });

TEST(StateRestoreChecks, FaultsBeforeAndAfterTheSnapshotReplayAlike) {
  Scenario s = test::shipped_scenario("static_and_dynamic", {"conditions=realistic", "swarm.count=16"});
  s.faults = {{3, 6.0, FaultKind::stop}, {5, 1.0, FaultKind::radio}, {7, 2.0, FaultKind::sensor},
              {9, 1.5, FaultKind::stop}, {2, 4.0, FaultKind::radio}};
  Simulation sim(s, 2);
  for (int k = 0; k < 100; ++k) sim.step();  // t = 2.5 s: three faults applied, two to come
  const State snap = sim.snapshot();
  EXPECT_EQ(snap.next_fault, 3u);
  const Continuation first = continue_for(sim, 200);
  EXPECT_EQ(sim.fault_totals().applied, 5);
  Simulation other(s, 1);
  other.restore(snap);
  expect_identical(first, continue_for(other, 200));
  EXPECT_EQ(first_difference(sim.state(), other.state()), "");
}

TEST(StateHash, TwoRunsOfAScenarioHashAlike) {
  const Scenario s = test::shipped_scenario("dynamic_threat", {"conditions=realistic", "swarm.count=8"});
  Simulation a(s, 1), b(s, 2);
  EXPECT_EQ(a.state_hash(), b.state_hash());
  EXPECT_EQ(continue_for(a, 80).hash, continue_for(b, 80).hash);
}

TEST(StateHash, ChangesWhenOneFieldChanges) {
  const Scenario s = test::shipped_scenario("obstacle_dense", {"conditions=realistic", "swarm.count=16"});
  Simulation sim(s, 1);
  for (int k = 0; k < 200; ++k) sim.step();
  const State base = sim.snapshot();
  const std::uint64_t h = state_hash(base);
  auto expect_change = [&](const char* field, auto&& change) {
    State changed = base;
    change(changed);
    EXPECT_NE(state_hash(changed), h) << field;
    EXPECT_EQ(first_difference(base, changed), field);
  };
  expect_change("step", [](State& x) { ++x.step; });
  expect_change("uavs", [](State& x) { x.uavs[3].psi = std::nextafter(x.uavs[3].psi, 10.0); });
  expect_change("modes", [](State& x) { x.modes[5] = x.modes[5] == Mode::evasion ? Mode::collective : Mode::evasion; });
  expect_change("leader", [](State& x) { x.leader.stopped[2] = !x.leader.stopped[2]; });
  expect_change("estimates", [](State& x) { x.estimates[0].emplace_back(); });
  expect_change("controller", [](State& x) {
    x.controller[7].rotation.resolve(99, 1);
    x.controller[7].rotation.commit();
  });
  expect_change("rounds", [](State& x) { x.rounds[0].broadcasts[2].q.z() += 1e-9; });
  expect_change("held", [](State& x) { x.held[1].emplace_back(); });
  expect_change("gnss_error", [](State& x) { x.gnss_error[4].common.x() = -x.gnss_error[4].common.x() + 1.0; });
  expect_change("gust", [](State& x) { x.gust[0].y() += 0.5; });
  expect_change("flying", [](State& x) { x.flying[2] = 0; });
  expect_change("limits", [](State& x) { ++x.limits.speed; });
  expect_change("metrics", [](State& x) { x.metrics.order = std::nextafter(x.metrics.order, 0.0); });
  // Perception's tracks are private to it: one more reading in flight changes its hash.
  expect_change("delays", [&](State& x) { x.delays[0].push(sim.watched_reading()); });
}

TEST(StateHash, IgnoresCapacity) {
  const Scenario s = test::shipped_scenario("dynamic_threat", {"swarm.count=8"});
  Simulation sim(s, 1);
  State roomy = sim.snapshot();
  roomy.uavs.reserve(1000);
  roomy.estimates[0].reserve(100);
  EXPECT_EQ(state_hash(roomy), sim.state_hash());
}

TEST(StateRestoreChecks, RefusesAStateOfAnotherScenario) {
  Simulation eight(test::shipped_scenario("dynamic_threat", {"swarm.count=8"}), 1);
  Simulation nine(test::shipped_scenario("dynamic_threat", {"swarm.count=9"}), 1);
  EXPECT_THROW(eight.restore(nine.snapshot()), InputError);
}

}  // namespace
}  // namespace starling
