// The external controller (commands set from outside, e.g. Python) and the
// Simulation hooks it is driven through: sense_ahead() and decision_input().

#include "starling/control/external.hpp"

#include <gtest/gtest.h>

#include <vector>

#include "starling/sim/simulation.hpp"
#include "support/test_support.hpp"

namespace starling {
namespace {

DecisionInput input_for(int id) {
  DecisionInput in;
  in.self.id = id;
  return in;
}

TEST(ExternalController, HandsOutTheCommandSetForEachUavAndZeroBefore) {
  ExternalController c(3);
  EXPECT_EQ(c.decide(input_for(1)).u, Vec3::Zero());
  const std::vector<Vec3> u = {{1, 2, 3}, {-4, 5, 0.5}, {0, 0, -1}};
  c.set_commands(u);
  EXPECT_EQ(c.decide(input_for(0)).u, u[0]);
  EXPECT_EQ(c.decide(input_for(1)).u, u[1]);
  EXPECT_EQ(c.decide(input_for(2)).u, u[2]);
  EXPECT_EQ(c.decide(input_for(2)).mode, Mode::collective);
}

TEST(ExternalController, IsRegisteredUnderItsTypeName) {
  const Scenario s = test::shipped_scenario("dynamic_threat", {"controller.type=external", "swarm.count=4"});
  EXPECT_EQ(s.controller.type(), "external");
  Simulation sim(s);
  EXPECT_NE(dynamic_cast<ExternalController*>(&sim.controller()), nullptr);
}

/// Exact states of every UAV after `steps` steps.
std::vector<UavState> fly(Simulation& sim, int steps, bool external_leader_tracking, bool sense_first) {
  std::vector<NeighbourBroadcast> inbox;
  std::vector<Vec3> u(sim.uavs().size());
  for (int k = 0; k < steps; ++k) {
    if (sense_first) sim.sense_ahead();
    if (external_leader_tracking) {
      for (std::size_t i = 0; i < u.size(); ++i) {
        const DecisionInput in = sim.decision_input(static_cast<int>(i), inbox);
        u[i] = -1.0 * (in.self.q - in.leader.q) - 2.0 * (in.self.p - in.leader.p);  // c6 = 1, c7 = 2
      }
      dynamic_cast<ExternalController&>(sim.controller()).set_commands(u);
    }
    sim.step();
  }
  return {sim.uavs().begin(), sim.uavs().end()};
}

void expect_same_states(const std::vector<UavState>& a, const std::vector<UavState>& b) {
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].position, b[i].position) << "UAV " << i;
    EXPECT_EQ(a[i].psi, b[i].psi) << "UAV " << i;
    EXPECT_EQ(a[i].V, b[i].V) << "UAV " << i;
    EXPECT_EQ(a[i].hdot, b[i].hdot) << "UAV " << i;
  }
}

TEST(ExternalController, LeaderTrackingLawFromOutsideFliesLikeTheBuiltInController) {
  // Realistic conditions: the inputs are the believed states and the delayed, lossy radio.
  const std::vector<std::string> common = {"swarm.count=12", "conditions=realistic"};
  auto with = [&](const char* type) {
    auto o = common;
    o.push_back(std::string("controller.type=") + type);
    return test::shipped_scenario("dynamic_threat", o);
  };
  Simulation builtin(with("leader_tracking"));
  Simulation external(with("external"));
  const auto a = fly(builtin, 200, false, false);
  const auto b = fly(external, 200, true, true);
  expect_same_states(a, b);
  EXPECT_NE(a[0].position, Vec3::Zero());
}

TEST(ExternalController, SensingAheadChangesNothing) {
  // The starling controller reads perception's estimates: sensing early must give the same ones.
  const Scenario s = test::shipped_scenario("dynamic_threat", {"swarm.count=12", "conditions=realistic"});
  Simulation plain(s), ahead(s);
  expect_same_states(fly(plain, 200, false, false), fly(ahead, 200, false, true));
  std::vector<NeighbourBroadcast> inbox;
  ahead.sense_ahead();
  const DecisionInput in = ahead.decision_input(3, inbox);
  EXPECT_EQ(in.self.id, 3);
  EXPECT_DOUBLE_EQ(in.t, ahead.time());
}

}  // namespace
}  // namespace starling
