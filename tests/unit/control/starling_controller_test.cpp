#include "starling/control/starling_controller.hpp"

#include "starling/control/collective_pattern.hpp"

#include <gtest/gtest.h>

#include <vector>

#include "starling/common/errors.hpp"
#include "starling/control/topological_set.hpp"
#include "starling/scenario/load_scenario.hpp"
#include "starling/sim/simulation.hpp"

namespace starling {
namespace {

ControllerContext context(int n = 16) {
  ControllerContext c;
  c.uav_count = n;
  return c;
}

SelfState uav(int id, const Vec3& q, const Vec3& p) {
  SelfState s;
  s.id = id;
  s.q = q;
  s.p = p;
  s.V = horizontal(p).norm();
  s.psi = std::atan2(p.y(), p.x());
  return s;
}

/// A perceived cylinder of radius 10 m, 20 m ahead of a UAV at the origin and slightly left.
ObstacleEstimate cylinder_ahead() {
  ObstacleEstimate o;
  o.track_id = 0;
  o.center = {20, 1};
  o.radius = 10;
  return o;
}

/// Ten neighbours flying like UAV 0 at (8, 0, 0); neighbour 7 has turned 90 degrees.
std::vector<NeighbourBroadcast> flock_with_a_turned_neighbour() {
  std::vector<NeighbourBroadcast> n;
  for (int j = 1; j <= 10; ++j)
    n.push_back({j, Vec3(0.0, 4.0 + 0.5 * j, 0.0), j == 7 ? Vec3(0, 8, 0) : Vec3(8, 0, 0), Mode::collective});
  return n;
}

TEST(StarlingProfiles, DefaultIsCalibratedAndPresetsDiffer) {
  StarlingParams defaults;
  EXPECT_EQ(defaults.profiles().front(), "calibrated");
  StarlingParams calibrated;
  calibrated.apply_profile("literal");
  calibrated.apply_profile("calibrated");
  // Every key equal: compare through the resolved YAML of two scenarios.
  const char* base = "duration: 1\nleader: {start: [0, 0, 0], velocity: [6, 6, 4]}\n";
  const Scenario a = parse_scenario(std::string(base) + "controller: {type: starling}\n", "a");
  const Scenario b = parse_scenario(std::string(base) + "controller: {type: starling, profile: calibrated}\n", "a");
  EXPECT_EQ(scenario_to_yaml(a), scenario_to_yaml(b));
  const auto& p = dynamic_cast<const StarlingParams&>(*a.controller.params);
  EXPECT_EQ(p.geometry, PredictionGeometry::virtual_zone);
  EXPECT_EQ(p.prediction, PredictionVelocity::relative_velocity);
  EXPECT_EQ(p.evasion_form, EvasionForm::velocity);
  EXPECT_DOUBLE_EQ(p.c5, 2.0);
  EXPECT_TRUE(p.evader_excludes_alignment);
  EXPECT_TRUE(p.c_r_latch);
  EXPECT_EQ(calibrated.geometry, defaults.geometry);
  EXPECT_EQ(calibrated.c5, defaults.c5);
}

TEST(StarlingProfiles, LiteralPresetAndKeysOverrideIt) {
  const char* base = "duration: 1\nleader: {start: [0, 0, 0], velocity: [6, 6, 4]}\n";
  const Scenario s =
      parse_scenario(std::string(base) + "controller: {type: starling, profile: literal, c5: 3, lof_scope: everywhere}\n", "s");
  const auto& p = dynamic_cast<const StarlingParams&>(*s.controller.params);
  EXPECT_EQ(s.controller.profile, "literal");
  EXPECT_EQ(p.geometry, PredictionGeometry::scope);
  EXPECT_EQ(p.prediction, PredictionVelocity::heading);
  EXPECT_EQ(p.evasion_form, EvasionForm::unit);
  EXPECT_FALSE(p.evader_excludes_alignment);
  EXPECT_DOUBLE_EQ(p.c5, 3.0);                  // key over preset
  EXPECT_EQ(p.lof_scope, LofScope::everywhere);  // key over preset
  // The resolved file reads back to the same parameters.
  const Scenario again = parse_scenario(scenario_to_yaml(s), "again");
  EXPECT_EQ(scenario_to_yaml(again), scenario_to_yaml(s));
}

TEST(StarlingController, TurnedNeighbourBecomesLocalLeaderNearAnObstacle) {
  StarlingController c(StarlingParams{}, context());
  const auto n = flock_with_a_turned_neighbour();
  DecisionInput in;
  in.self = uav(0, Vec3::Zero(), {8, 0, 0});
  in.neighbours = n;
  in.leader = {Vec3::Zero(), Vec3(8, 0, 0)};
  // An obstacle behind, in sensor range but not in the collision cone: near, not evading.
  ObstacleEstimate o;
  o.track_id = 0;
  o.center = {-20, 0};
  o.radius = 10;
  std::vector<ObstacleEstimate> obstacles = {o};
  in.obstacles = obstacles;
  StarlingTerms t;
  const Decision d = c.decide(in, t);
  EXPECT_EQ(t.gamma, 0);
  EXPECT_EQ(t.beta, 0);
  EXPECT_EQ(t.leader_id, 7);
  EXPECT_EQ(d.mode, Mode::following);
  EXPECT_NEAR((t.f_lof - Vec3(8, -8, 0)).norm(), 0.0, 1e-12);
  // The following term steers toward the leader's velocity: u_y > 0 from -c4 f_lof.
  EXPECT_GT(d.u.y(), 0.0);

  // In free space (lof_scope near) the same flock stays collective.
  in.obstacles = {};
  const Decision free = c.decide(in, t = {});
  EXPECT_EQ(t.beta, 1);
  EXPECT_EQ(free.mode, Mode::collective);
  // ... unless local-following is allowed everywhere.
  StarlingParams everywhere;
  everywhere.lof_scope = LofScope::everywhere;
  StarlingController e(everywhere, context());
  EXPECT_EQ(e.decide(in).mode, Mode::following);
}

TEST(StarlingController, EvasionSwitchesNavigationOffAndIsRecorded) {
  StarlingController c(StarlingParams{}, context());
  DecisionInput in;
  in.self = uav(0, Vec3::Zero(), {8, 0, 0});
  in.leader = {Vec3(-30, 0, 0), Vec3(8, 0, 0)};
  const std::vector<ObstacleEstimate> obstacles = {cylinder_ahead()};
  in.obstacles = obstacles;
  StarlingTerms t;
  const Decision d = c.decide(in, t);
  EXPECT_EQ(t.gamma, 1);
  EXPECT_EQ(d.mode, Mode::evasion);
  EXPECT_DOUBLE_EQ(t.f_neg.norm(), 0.0);
  EXPECT_LT(t.evasion.c_r, 0);  // the centre is to the left: turn right, the shorter way
  EXPECT_NEAR((d.u - t.f_obs).norm(), 0.0, 1e-12);  // no neighbours
  in.obstacles = {};
  c.decide(in, t = {});
  EXPECT_EQ(t.gamma, 0);
  EXPECT_NEAR((t.f_neg - Vec3(-30, 0, 0)).norm(), 0.0, 1e-12);  // -c6 (q - q_L)
}

TEST(StarlingProfiles, SafeIsCalibratedWithEvasionPriorityTheTurnGainTopologyVerticalExtentTheLatchAndTheFilter) {
  StarlingParams calibrated, safe;
  safe.apply_profile("safe");
  EXPECT_TRUE(safe.evasion_priority);
  EXPECT_FALSE(calibrated.evasion_priority);
  EXPECT_DOUBLE_EQ(safe.c5, 6.0);
  EXPECT_EQ(safe.interaction, Interaction::topological);
  EXPECT_EQ(calibrated.interaction, Interaction::metric);
  EXPECT_TRUE(safe.safety_filter.enabled);
  EXPECT_FALSE(calibrated.safety_filter.enabled);
  EXPECT_TRUE(safe.vertical_extent);
  EXPECT_FALSE(calibrated.vertical_extent);
  EXPECT_DOUBLE_EQ(safe.c_r_latch_max_turn_deg, 45.0);
  EXPECT_DOUBLE_EQ(calibrated.c_r_latch_max_turn_deg, 180.0);
  EXPECT_EQ(safe.safety_filter.motion, FilterMotion::reversing);
  // Nothing else differs: compare every key through a scenario's resolved YAML.
  const char* base = "duration: 1\nleader: {start: [0, 0, 0], velocity: [6, 6, 4]}\n";
  const Scenario a = parse_scenario(std::string(base) + "controller: {type: starling}\n", "a");
  const Scenario b = parse_scenario(
      std::string(base) + "controller: {type: starling, profile: safe, evasion_priority: false, c5: 2, interaction: metric, "
                  "vertical_extent: false, c_r_latch_max_turn_deg: 180, safety_filter: false, "
                  "safety_filter_motion: swept}\n",
      "a");
  std::string ya = scenario_to_yaml(a), yb = scenario_to_yaml(b);
  yb.replace(yb.find("profile: safe"), 13, "profile: calibrated");
  EXPECT_EQ(ya, yb);
}

TEST(StarlingController, EvasionPriorityKeepsOnlyTheRepulsionOfTheFlock) {
  // An evader with neighbours far beyond d (pure attraction, toward the
  // obstacle's side) and one closer than d (repulsion).
  StarlingParams p;
  p.apply_profile("safe");
  StarlingController c(p, context());
  DecisionInput in;
  in.self = uav(0, Vec3::Zero(), {8, 0, 0});
  const std::vector<ObstacleEstimate> obstacles = {cylinder_ahead()};
  in.obstacles = obstacles;
  std::vector<NeighbourBroadcast> n;
  for (int j = 1; j <= 8; ++j) n.push_back({j, Vec3(2.0 * j, 12.0, 0.0), Vec3(8, 0, 0), Mode::collective});
  n.push_back({9, Vec3(0.0, -2.0, 0.0), Vec3(8, 0, 0), Mode::collective});
  in.neighbours = n;
  StarlingTerms t;
  const Decision d = c.decide(in, t);
  ASSERT_EQ(t.gamma, 1);
  // Only neighbour 9 (2 m away, g(2) < 0) pushes: along -(q_9 - q_0), i.e. +y.
  const Vec3 repulsion = p.c3 * position_force(in.self.q, {&n.back(), 1}, p.R, p.d, p.position_form,
                                               p.position_direction);
  EXPECT_GT(repulsion.y(), 0.0);
  EXPECT_NEAR((t.f_nei - repulsion).norm(), 0.0, 1e-12);
  EXPECT_NEAR((d.u - t.f_obs - repulsion).norm(), 0.0, 1e-12);
  // The calibrated profile feels the whole attraction of the eight.
  StarlingController calibrated(StarlingParams{}, context());
  StarlingTerms tc;
  calibrated.decide(in, tc);
  EXPECT_GT(tc.f_nei.y(), 1.0);
}

TEST(StarlingController, IdenticalVelocitiesAtSpacingDGiveNoNeighbourForce) {
  StarlingController c(StarlingParams{}, context());
  std::vector<NeighbourBroadcast> n = {{1, Vec3(5, 0, 0), Vec3(8, 0, 0), Mode::collective}};
  DecisionInput in;
  in.self = uav(0, Vec3::Zero(), {8, 0, 0});
  in.neighbours = n;
  in.leader = {Vec3::Zero(), Vec3(8, 0, 0)};
  StarlingTerms t;
  const Decision d = c.decide(in, t);
  EXPECT_NEAR(d.u.norm(), 0.0, 1e-12);
}

TEST(StarlingController, DecisionsDoNotDependOnTheOrderUavsAreDecidedIn) {
  // Each UAV's latched c_r is its own: deciding UAV 1 between two decisions of
  // UAV 0 changes nothing for UAV 0.
  ObstacleEstimate o;
  o.track_id = 3;
  o.center = {20, 0};
  o.radius = 10;
  std::vector<ObstacleEstimate> obstacles = {o};
  auto input = [&](int id, double heading_deg) {
    DecisionInput in;
    const double a = heading_deg * kPi / 180.0;
    in.self = uav(id, Vec3::Zero(), {8 * std::cos(a), 8 * std::sin(a), 0});
    in.obstacles = obstacles;
    return in;
  };
  const StarlingController c(StarlingParams{}, context());
  std::vector<ControllerMemory> a(2), b(2);  // the two orders' memories, one slot per UAV
  const Decision a0 = c.decide(input(0, 5), a[0]);
  const Decision a1 = c.decide(input(1, -5), a[1]);
  const Decision a0_again = c.decide(input(0, -5), a[0]);  // latched: still turning left
  const Decision b1 = c.decide(input(1, -5), b[1]);
  const Decision b0 = c.decide(input(0, 5), b[0]);
  const Decision b0_again = c.decide(input(0, -5), b[0]);
  EXPECT_EQ(a0.u, b0.u);
  EXPECT_EQ(a1.u, b1.u);
  EXPECT_EQ(a0_again.u, b0_again.u);
  StarlingTerms t;
  ControllerMemory m;
  c.decide(input(0, 5), m);
  c.decide(input(0, -5), m, t);
  EXPECT_EQ(t.evasion.c_r, 1);
  EXPECT_EQ(m.rotation.entries().size(), 1u);  // the latch lives in the memory slot, not the controller
}

TEST(StarlingController, TopologicalInteractionAttractsAndAlignsToTheKNearestAndRepelsFromAllClose) {
  StarlingParams metric;
  StarlingParams topological;
  topological.interaction = Interaction::topological;
  topological.topological_neighbours = 1;
  // Neighbour 1 at 2 m (nearest), 2 at 3 m (also closer than d = 5 m), 3 at
  // 12 m (attracts under the metric rule) and flying across.
  std::vector<NeighbourBroadcast> n = {{1, Vec3(0, 2, 0), Vec3(8, 0, 0), Mode::collective},
                                       {2, Vec3(0, -3, 0), Vec3(8, 0, 0), Mode::collective},
                                       {3, Vec3(12, 0, 0), Vec3(0, 8, 0), Mode::collective}};
  DecisionInput in;
  in.self = uav(0, Vec3::Zero(), {8, 0, 0});
  in.neighbours = n;
  in.leader = {Vec3::Zero(), Vec3(8, 0, 0)};
  StarlingTerms tm, tt;
  StarlingController(metric, context()).decide(in, tm);
  StarlingController(topological, context()).decide(in, tt);
  auto part = [&](std::size_t j) {
    return position_force(in.self.q, {&n[j], 1}, metric.R, metric.d, metric.position_form, metric.position_direction);
  };
  EXPECT_NEAR((tm.f_pos - (part(0) + part(1) + part(2))).norm(), 0.0, 1e-12);
  EXPECT_NEAR((tt.f_pos - (part(0) + part(1))).norm(), 0.0, 1e-12);  // both repel; 3 is not in the set
  EXPECT_GT(tm.f_vel.norm(), 1.0);                                   // 3 flies across
  EXPECT_NEAR(tt.f_vel.norm(), 0.0, 1e-12);                          // the set {1} flies as UAV 0 does
  // With k = 3 every neighbour within R is in the set: the metric terms exactly.
  topological.topological_neighbours = 3;
  StarlingController(topological, context()).decide(in, tt);
  EXPECT_NEAR((tt.f_pos - tm.f_pos).norm(), 0.0, 1e-12);
  EXPECT_EQ(tt.f_vel, tm.f_vel);
}

TEST(StarlingProfiles, InteractionIsMetricInThePaperPresetsAndItsKeysAreChecked) {
  const std::string base = "duration: 1\nleader: {start: [0, 0, 0], velocity: [6, 6, 4]}\n";
  for (const char* profile : {"calibrated", "literal"}) {
    const Scenario s = parse_scenario(base + "controller: {type: starling, profile: " + profile + "}\n", "s");
    EXPECT_EQ(dynamic_cast<const StarlingParams&>(*s.controller.params).interaction, Interaction::metric);
  }
  const Scenario t = parse_scenario(
      base + "controller: {type: starling, interaction: topological, topological_neighbours: 6}\n", "t");
  const auto& p = dynamic_cast<const StarlingParams&>(*t.controller.params);
  EXPECT_EQ(p.interaction, Interaction::topological);
  EXPECT_EQ(p.topological_neighbours, 6);
  for (const char* bad : {"topological_neighbours: 0", "topological_neighbours: 65", "interaction: nearest"}) {
    SCOPED_TRACE(bad);
    EXPECT_THROW(parse_scenario(base + "controller: {type: starling, " + bad + "}\n", "bad"), InputError);
  }
}

TEST(StarlingSwarm, OrderRisesAbove095Within15sWithoutObstacles) {
  // The paper's random initial state (docs/MODEL.md, Vehicle), 50 UAVs, the
  // obstacle_dense leader, no obstacles.
  const char* text = R"(
name: free_flight
duration: 15
swarm:
  count: 50
  init: {x: [0, 10], y: [0, 10], h: [0, 10], speed: [0, 10], climb_rate: [0, 1], heading: [-1.5708, 1.5708]}
controller: {type: starling}
leader: {start: [0, 0, 0], velocity: [6, 6, 4]}
)";
  for (int seed : {1, 2, 3}) {
    SCOPED_TRACE(seed);
    Simulation sim(parse_scenario(text, "free_flight", {{"seed", std::to_string(seed)}}), 1);
    const double start = sim.metrics().order;
    while (sim.step_index() < sim.scenario().step_count()) sim.step();
    EXPECT_LT(start, 0.95);
    EXPECT_GT(sim.metrics().order, 0.95);
  }
}

TEST(StarlingSwarm, TopologicalFlockOrdersWithoutContactsOnGeneratedSwarms) {
  // Swarms of other sizes, in a box scaled to keep the paper's initial
  // density, flying with the 7-nearest rule: the flock orders and, once the
  // uniform random start (which can place two UAVs within a body width) has
  // spread out, no two UAVs touch. The metric rule fails this at 300 (its
  // summed attraction packs the flock: contacts in 90 recorded samples).
  for (const auto& [count, seed] : {std::pair{30, 4}, std::pair{120, 5}, std::pair{300, 6}}) {
    SCOPED_TRACE(count);
    const double side = 10.0 * std::cbrt(count / 50.0);
    const std::string box = "[0, " + std::to_string(side) + "]";
    const std::string text = "name: free_flight\nduration: 20\nswarm:\n  count: " + std::to_string(count) +
                             "\n  init: {x: " + box + ", y: " + box + ", h: " + box +
                             ", speed: [5, 10], climb_rate: [0, 1], heading: [-1.5708, 1.5708]}\n"
                             "controller: {type: starling, interaction: topological}\n"
                             "leader: {start: [0, 0, 0], velocity: [6, 6, 4]}\n";
    Simulation sim(parse_scenario(text, "free_flight", {{"seed", std::to_string(seed)}}), 1);
    int uav_contact_steps = 0;
    while (sim.step_index() < sim.scenario().step_count()) {
      sim.step();
      if (sim.step_index() * sim.scenario().dt > 2.0) uav_contact_steps += sim.metrics().uav_contacts > 0;
    }
    EXPECT_GT(sim.metrics().order, 0.9);
    EXPECT_EQ(uav_contact_steps, 0);
  }
}

}  // namespace
}  // namespace starling
