// The gatekeeper safety filter (docs/MODEL.md, "The safety filter"), flown in
// closed loop with the vehicle's own solver and kinematics against estimates
// that move as the obstacles do.
#include "starling/control/safety_filter.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <limits>
#include <optional>
#include <vector>

#include "starling/control/olfati_saber.hpp"
#include "starling/vehicle/fixed_wing.hpp"

namespace starling {
namespace {

constexpr double kDt = 0.025;

SafetyFilterParams enabled() {
  SafetyFilterParams p;
  p.enabled = true;
  return p;
}

DecisionInput input(const UavState& s, std::span<const ObstacleEstimate> obstacles) {
  DecisionInput in;
  in.self.q = s.position;
  in.self.p = velocity_vector(s);
  in.self.V = s.V;
  in.self.psi = s.psi;
  in.self.hdot = s.hdot;
  in.obstacles = obstacles;
  return in;
}

ObstacleEstimate circle(const Vec2& centre, double radius, const Vec2& velocity = Vec2::Zero()) {
  ObstacleEstimate o;
  o.track_id = 0;
  o.center = centre;
  o.radius = radius;
  o.velocity = velocity;
  return o;
}

/// A prism estimate: the circle between `bottom` and `top`.
ObstacleEstimate prism(const Vec2& centre, double radius, double bottom, double top) {
  ObstacleEstimate o = circle(centre, radius);
  o.bottom = bottom;
  o.top = top;
  return o;
}

/// m, from p to the prism of an estimate (the obstacle these tests fly among).
double distance_to(const ObstacleEstimate& o, const Vec3& p) {
  const double across = (p.head<2>() - o.center).norm() - o.radius;
  const double up = o.vertical_gap(p.z());
  return across > 0.0 && up > 0.0 ? std::hypot(across, up) : std::max(across, up);
}

/// A nominal controller that flies at `goal` at full speed and to its
/// altitude, whatever lies between.
Vec3 seek(const UavState& s, const Vec3& goal, const VehicleParams& v) {
  const Vec2 wanted = (goal.head<2>() - s.position.head<2>()).normalized() * v.v_max;
  const Vec2 u = 2.0 * (wanted - velocity_vector(s).head<2>());
  return {u.x(), u.y(), 1.0 * (goal.z() - s.position.z()) - 2.0 * s.hdot};
}

struct Flight {
  double closest = std::numeric_limits<double>::infinity();  ///< m, smallest body-to-surface distance
  int overridden = 0;                                         ///< steps the filter flew a backup
};

/// Flies `seconds` from `s` seeking `goal`, the obstacles moving on, with or without the filter.
Flight fly(UavState s, std::vector<ObstacleEstimate> obstacles, const Vec3& goal, double seconds, bool filtered,
           std::optional<double> ground = std::nullopt) {
  const VehicleParams vehicle;
  const SafetyFilter filter(enabled(), vehicle, kDt, ground);
  Flight f;
  for (double t = 0.0; t < seconds; t += kDt) {
    Vec3 u = seek(s, goal, vehicle);
    if (filtered) {
      FilterVerdict verdict;
      u = filter.filter(input(s, obstacles), u, &verdict);
      f.overridden += verdict.kept ? 0 : 1;
    }
    s = integrate(s, solve_instruction(s, u, vehicle), vehicle, kDt);
    for (ObstacleEstimate& o : obstacles) o.center += kDt * o.velocity;
    for (const ObstacleEstimate& o : obstacles)
      f.closest = std::min(f.closest, distance_to(o, s.position) - vehicle.body_radius);
    if (ground) f.closest = std::min(f.closest, s.position.z() - *ground - vehicle.body_radius);
  }
  return f;
}

UavState heading_east(double V) { return {Vec3::Zero(), 0.0, V, 0.0}; }

TEST(SafetyFilter, KeepsTheCommandWhenNothingIsInReach) {
  const SafetyFilter filter(enabled(), VehicleParams{}, kDt);
  const std::vector<ObstacleEstimate> far = {circle({200, 0}, 5)};
  const Vec3 u(1, 2, 3);
  FilterVerdict verdict;
  EXPECT_EQ(filter.filter(input(heading_east(15), far), u, &verdict), u);
  EXPECT_FALSE(verdict.in_reach);
  EXPECT_TRUE(verdict.kept);
}

TEST(SafetyFilter, KeepsACommandThatFliesPastAnObstacle) {
  const SafetyFilter filter(enabled(), VehicleParams{}, kDt);
  // 10 m to the side, flying parallel to it: in reach, but no turn is needed.
  const std::vector<ObstacleEstimate> beside = {circle({10, 13}, 3)};
  FilterVerdict verdict;
  const Vec3 u(0, 0, 0);
  EXPECT_EQ(filter.filter(input(heading_east(15), beside), u, &verdict), u);
  EXPECT_TRUE(verdict.in_reach);
  EXPECT_TRUE(verdict.kept);
}

TEST(SafetyFilter, AUavSentIntoACylinderTurnsAwayInTime) {
  // Straight at a cylinder whose surface is 12 m ahead, at full speed, goal behind it.
  const std::vector<ObstacleEstimate> ahead = {circle({17, 0.3}, 5)};
  const Flight unfiltered = fly(heading_east(15), ahead, {60, 0, 0}, 4.0, false);
  ASSERT_LT(unfiltered.closest, 0.0) << "the nominal controller must collide for this test to mean something";
  const Flight filtered = fly(heading_east(15), ahead, {60, 0, 0}, 4.0, true);
  EXPECT_GT(filtered.closest, 0.0);
  EXPECT_GT(filtered.overridden, 0);
}

TEST(SafetyFilter, AUavBetweenTwoWallsOfCirclesStaysOutOfBoth) {
  // A corridor closed at its end by a row of circles, as a wall chain reports a face.
  std::vector<ObstacleEstimate> wall;
  for (int k = -6; k <= 6; ++k) wall.push_back(circle({25, 2.0 * k}, 1.0));
  for (int k = 0; k < 8; ++k) wall.push_back(circle({25 - 2.0 * k, 12}, 1.0));
  const Flight filtered = fly(heading_east(15), wall, {80, 0, 0}, 6.0, true);
  EXPECT_GT(filtered.closest, 0.0);
}

TEST(SafetyFilter, AMovingObstacleComingHeadOnIsAvoided) {
  // Closing at 15 + 8 m/s, 20 m apart, the centre a little off the UAV's line.
  const std::vector<ObstacleEstimate> threat = {circle({26, 1.0}, 4, {-8, 0})};
  const Flight unfiltered = fly(heading_east(15), threat, {100, 0, 0}, 3.0, false);
  ASSERT_LT(unfiltered.closest, 0.0);
  const Flight filtered = fly(heading_east(15), threat, {100, 0, 0}, 3.0, true);
  EXPECT_GT(filtered.closest, 0.0);
}

/// Closest approach (m, body to surface) of a UAV seeking `goal` past a static
/// cylinder whose estimate reads `read_velocity`, the filter set to `motion`.
double past_a_misread_cylinder(FilterMotion motion, const Vec2& read_velocity) {
  const VehicleParams vehicle;
  SafetyFilterParams params = enabled();
  params.motion = motion;
  const SafetyFilter filter(params, vehicle, kDt);
  const ObstacleEstimate truth = circle({17, 0.3}, 5);
  ObstacleEstimate read = circle(truth.center, truth.radius, read_velocity);
  UavState s = heading_east(15);
  double closest = std::numeric_limits<double>::infinity();
  for (double t = 0.0; t < 4.0; t += kDt) {
    const Vec3 u = filter.filter(input(s, std::span<const ObstacleEstimate>(&read, 1)), seek(s, {60, 0, 0}, vehicle));
    s = integrate(s, solve_instruction(s, u, vehicle), vehicle, kDt);
    closest = std::min(closest, distance_to(truth, s.position) - vehicle.body_radius);
  }
  return closest;
}

TEST(SafetyFilter, AStaticObstacleMisreadAsFleeingIsStillAvoided) {
  // A track's velocity from jumping fits once read 50 m/s on a static box,
  // away from the UAV: re-read each step where the sensor sees it, standing.
  ASSERT_LT(past_a_misread_cylinder(FilterMotion::estimated, {50, 0}), 0.0)
      << "trusting the velocity must fail for this test to mean something";
  EXPECT_GT(past_a_misread_cylinder(FilterMotion::swept, {50, 0}), 0.0);
  // Read right, it is avoided either way.
  EXPECT_GT(past_a_misread_cylinder(FilterMotion::estimated, {0, 0}), 0.0);
}

/// Closest approach (m, body to surface) of a UAV seeking a goal far ahead,
/// behind a cylinder that flies ahead of it at `speed` and turns back at
/// `reverse_at` s (a back-and-forth threat), the estimate read right at every
/// step, the filter set to `motion`.
double behind_a_reversing_threat(FilterMotion motion, double speed, double reverse_at) {
  const VehicleParams vehicle;
  SafetyFilterParams params = enabled();
  params.motion = motion;
  const SafetyFilter filter(params, vehicle, kDt);
  ObstacleEstimate threat = circle({20, 0.5}, 4, {speed, 0});
  UavState s = heading_east(15);
  double closest = std::numeric_limits<double>::infinity();
  for (double t = 0.0; t < reverse_at + 3.0; t += kDt) {
    if (t >= reverse_at) threat.velocity = {-speed, 0};
    const Vec3 u = filter.filter(input(s, std::span<const ObstacleEstimate>(&threat, 1)), seek(s, {200, 0, 0}, vehicle));
    s = integrate(s, solve_instruction(s, u, vehicle), vehicle, kDt);
    threat.center += kDt * threat.velocity;
    closest = std::min(closest, distance_to(threat, s.position) - vehicle.body_radius);
  }
  return closest;
}

TEST(SafetyFilter, AThreatThatTurnsBackIsAvoidedOnlyIfTheFilterAllowsForIt) {
  // The UAV (15 m/s) gains on a threat ahead (10 m/s), which turns back toward it.
  ASSERT_LT(behind_a_reversing_threat(FilterMotion::swept, 10, 4.0), 0.0)
      << "a threat that may stand but not turn back must be met for this test to mean something";
  EXPECT_GT(behind_a_reversing_threat(FilterMotion::reversing, 10, 4.0), 0.0);
}

TEST(SafetyFilter, AUavInsideTheMarginMayLeaveButNotGoDeeper) {
  const VehicleParams vehicle;
  const SafetyFilter filter(enabled(), vehicle, kDt);
  // Body 1 m from the surface, inside the 1-m margin (clearance -0.5 m).
  const std::vector<ObstacleEstimate> o = {circle({0, -6.5}, 5)};
  FilterVerdict verdict;
  const Vec3 away(0, 20, 0);  // a turn to the left, away from the obstacle
  EXPECT_EQ(filter.filter(input(heading_east(10), o), away, &verdict), away);
  EXPECT_TRUE(verdict.kept);
  const Vec3 toward(0, -40, 0);
  const Vec3 flown = filter.filter(input(heading_east(10), o), toward, &verdict);
  EXPECT_FALSE(verdict.kept);
  EXPECT_GE(flown.y(), 0.0) << "the backup does not turn toward the obstacle";
}

/// Within the margin of a cylinder dead ahead (body 0.7 m from its surface): any
/// command that flies on straight gets closer, so the filter flies a backup.
std::vector<ObstacleEstimate> just_ahead() { return {circle({4.2, 0}, 3)}; }

TEST(SafetyFilter, LeavesTheVerticalCommandAloneAmongTallColumns) {
  const SafetyFilter filter(enabled(), VehicleParams{}, kDt);
  const std::vector<ObstacleEstimate> ahead = just_ahead();
  FilterVerdict verdict;
  const Vec3 flown = filter.filter(input(heading_east(15), ahead), Vec3(0, 0, 1.5), &verdict);
  ASSERT_FALSE(verdict.kept);
  EXPECT_EQ(flown.z(), 1.5);
}

TEST(SafetyFilter, AUavClimbingUnderABoxStaysOutOfItsUnderside) {
  // Already under a box 40 m across whose underside is 3 m above it, seeking
  // an altitude 10 m up: no turn takes it out from under in time, and a filter
  // that read the box as a tall column would see it deep inside already.
  const std::vector<ObstacleEstimate> box = {prism({10, 0}, 20, 3, 20)};
  const UavState start = heading_east(12);
  const Flight unfiltered = fly(start, box, {100, 0, 10}, 4.0, false);
  ASSERT_LT(unfiltered.closest, 0.0) << "the nominal controller must climb into it for this test to mean something";
  const Flight filtered = fly(start, box, {100, 0, 10}, 4.0, true);
  EXPECT_GT(filtered.closest, 0.0);
  EXPECT_GT(filtered.overridden, 0);
}

TEST(SafetyFilter, AUavDescendingOverABoxStaysOffItsTop) {
  const std::vector<ObstacleEstimate> box = {prism({10, 0}, 20, -20, -3)};
  const UavState start = heading_east(12);
  const Flight unfiltered = fly(start, box, {100, 0, -10}, 4.0, false);
  ASSERT_LT(unfiltered.closest, 0.0);
  const Flight filtered = fly(start, box, {100, 0, -10}, 4.0, true);
  EXPECT_GT(filtered.closest, 0.0);
}

TEST(SafetyFilter, AUavSinkingTowardTheGroundLevelsOffAboveIt) {
  // 6 m above the ground, seeking an altitude below it, nothing else around.
  UavState start = heading_east(12);
  start.position.z() = 6.0;
  const Flight unfiltered = fly(start, {}, {100, 0, -10}, 4.0, false, 0.0);
  ASSERT_LT(unfiltered.closest, 0.0);
  const Flight filtered = fly(start, {}, {100, 0, -10}, 4.0, true, 0.0);
  EXPECT_GT(filtered.closest, 0.0);
  EXPECT_GT(filtered.overridden, 0);
  // Without a ground the same flight passes untouched.
  EXPECT_EQ(fly(start, {}, {100, 0, -10}, 4.0, true).overridden, 0);
}

TEST(SafetyFilter, AnObstacleFarBelowIsOutOfReach) {
  // 30 m under the UAV: more than a horizon of the steepest glide.
  const SafetyFilter filter(enabled(), VehicleParams{}, kDt);
  const std::vector<ObstacleEstimate> below = {prism({5, 0}, 10, -60, -30)};
  FilterVerdict verdict;
  const Vec3 u(0, 0, -3);
  EXPECT_EQ(filter.filter(input(heading_east(12), below), u, &verdict), u);
  EXPECT_FALSE(verdict.in_reach);
}

/// The climb rate reached after two seconds of commanding a 5 m/s climb at 5 m/s
/// airspeed, the sensor's rings looking up to `elevation` rad, with `near` in view.
double climb_after_two_seconds(double elevation, bool within_fan, std::vector<ObstacleEstimate> near) {
  const VehicleParams vehicle;
  SafetyFilterParams params = enabled();
  params.within_fan = within_fan;
  const SafetyFilter filter(params, vehicle, kDt, std::nullopt, elevation);
  UavState s{Vec3::Zero(), 0.0, vehicle.v_min, 0.0};
  for (double t = 0.0; t < 2.0; t += kDt) {
    const Vec3 u = filter.filter(input(s, near), {0, 0, 10.0 * (vehicle.climb_max - s.hdot)});
    s = integrate(s, solve_instruction(s, u, vehicle), vehicle, kDt);
  }
  return s.hdot;
}

TEST(SafetyFilter, NearAnObstacleBoundedVerticallyClimbsNoSteeperThanItsTopRingLooks) {
  // A box 25 m off to the side whose underside is 8 m up: in reach, never in the way.
  const std::vector<ObstacleEstimate> box = {prism({20, 15}, 3, 8, 20)};
  const double climb_max = VehicleParams{}.climb_max;
  // Rings up to 30 deg at 5 m/s: at most 5 tan 30 = 2.89 m/s, where the top ring looks
  // along the path; the vehicle alone would climb at 5.
  EXPECT_NEAR(climb_after_two_seconds(kPi / 6.0, true, box), 5.0 * std::tan(kPi / 6.0), 0.05);
  EXPECT_NEAR(climb_after_two_seconds(kPi / 6.0, false, box), climb_max, 0.05);
  // Among columns, or in open air, there is nothing above to run into.
  EXPECT_NEAR(climb_after_two_seconds(kPi / 6.0, true, {circle({20, 15}, 3)}), climb_max, 0.05);
  EXPECT_NEAR(climb_after_two_seconds(kPi / 6.0, true, {}), climb_max, 0.05);
  // The oracle sees all round, a single ring nothing off level: neither bounds the climb.
  EXPECT_NEAR(climb_after_two_seconds(kPi / 2.0, true, box), climb_max, 0.05);
  EXPECT_NEAR(climb_after_two_seconds(0.0, true, box), climb_max, 0.05);
}

/// Two UAVs on crossing paths, each seeking its goal through the filter and
/// hearing the other's state as a broadcast; returns the closest their
/// centres come (m).
double closest_crossing(bool neighbours) {
  const VehicleParams vehicle;
  SafetyFilterParams p = enabled();
  p.neighbours = neighbours;
  const SafetyFilter filter(p, vehicle, kDt);
  // Head for the same point from 90 deg apart, 40 m out each, at full speed.
  std::array<UavState, 2> s = {UavState{{-40, 0, 0}, 0.0, 15, 0.0}, UavState{{0, -40, 0}, kPi / 2, 15, 0.0}};
  const std::array<Vec3, 2> goal = {Vec3(60, 0, 0), Vec3(0, 60, 0)};
  double closest = std::numeric_limits<double>::infinity();
  for (double t = 0.0; t < 6.0; t += kDt) {
    std::array<Vec3, 2> u;
    for (std::size_t i = 0; i < 2; ++i) {
      const UavState& other = s[1 - i];
      const std::array<NeighbourBroadcast, 1> heard = {
          NeighbourBroadcast{static_cast<int>(1 - i), other.position, velocity_vector(other)}};
      DecisionInput in = input(s[i], {});
      in.neighbours = heard;
      u[i] = filter.filter(in, seek(s[i], goal[i], vehicle));
    }
    for (std::size_t i = 0; i < 2; ++i) s[i] = integrate(s[i], solve_instruction(s[i], u[i], vehicle), vehicle, kDt);
    closest = std::min(closest, (s[0].position - s[1].position).norm());
  }
  return closest;
}

TEST(SafetyFilter, WithNeighboursTwoUavsOnCrossingPathsKeepTheirMargin) {
  const VehicleParams vehicle;
  const double contact = 2.0 * vehicle.body_radius;
  ASSERT_LT(closest_crossing(false), contact) << "without the neighbours the two must collide, or the test means nothing";
  EXPECT_GT(closest_crossing(true), contact + SafetyFilterParams{}.neighbour_margin - 0.1);
}

TEST(SafetyFilter, WhenNoBackupClearsBothANeighbourIsLeftOut) {
  // A flockmate 6 m ahead coming head-on (closing at 30 m/s: no backup keeps
  // its margin) and a cylinder 12 m ahead: the filter decides as it would
  // without the flockmate, so the UAV does not trade the cylinder for it.
  const VehicleParams vehicle;
  SafetyFilterParams p = enabled();
  p.neighbours = true;
  const SafetyFilter with(p, vehicle, kDt), without(enabled(), vehicle, kDt);
  const std::vector<ObstacleEstimate> ahead = {circle({17, 0.3}, 5)};
  const std::array<NeighbourBroadcast, 1> oncoming = {NeighbourBroadcast{1, {6, 0.6, 0}, {-15, 0, 0}}};
  DecisionInput in = input(heading_east(15), ahead);
  const Vec3 u = seek(heading_east(15), {60, 0, 0}, vehicle);
  const Vec3 alone = without.filter(in, u);
  in.neighbours = oncoming;
  EXPECT_EQ(with.filter(in, u), alone);
  // Without the cylinder the flockmate alone is in reach, and the filter does its best against it.
  DecisionInput open = input(heading_east(15), {});
  open.neighbours = oncoming;
  FilterVerdict verdict;
  with.filter(open, u, &verdict);
  EXPECT_TRUE(verdict.in_reach);
  EXPECT_FALSE(verdict.kept);
}

TEST(SafetyFilter, WrapsAnyControllerAndIsOffByDefault) {
  OlfatiSaberParams params;
  ControllerContext context;
  EXPECT_FALSE(params.safety_filter.enabled);
  const auto plain = params.make(context);
  params.safety_filter.enabled = true;
  const auto filtered = params.make(context);
  const std::vector<ObstacleEstimate> ahead = just_ahead();
  DecisionInput in = input(heading_east(15), ahead);
  in.leader = {{100, 0, 0}, {15, 0, 0}};  // the leader is behind the obstacle
  const Decision a = plain->decide(in);
  const Decision b = filtered->decide(in);
  EXPECT_NE(a.u, b.u);
  EXPECT_EQ(a.mode, b.mode);
}

}  // namespace
}  // namespace starling
