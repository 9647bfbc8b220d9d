#include "starling/control/evasion_pattern.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace starling {
namespace {

constexpr double kDeg = kPi / 180.0;

ObstacleEstimate cylinder(int id, const Vec2& c, double r = 10.0, const Vec2& v = Vec2::Zero()) {
  ObstacleEstimate e;
  e.track_id = id;
  e.center = c;
  e.radius = r;
  e.velocity = v;
  return e;
}

PredictionSettings settings(const StarlingParams& p) { return PredictionSettings::from(p, 15.0); }

StarlingParams profile(std::string_view name) {
  StarlingParams p;
  p.apply_profile(name);
  return p;
}

TEST(CollisionCone, HalfAnglesMatchModelReferenceValues) {
  // docs/SPEC.md §12: R_im = 15, r_obs = 10 -> 41.81 deg; R_im = 25, r_obs = 15 -> 36.87 deg.
  EXPECT_NEAR(cone_half_angle(15.0, 10.0) / kDeg, 41.81, 5e-3);
  EXPECT_NEAR(cone_half_angle(25.0, 15.0) / kDeg, 36.87, 5e-3);
}

TEST(CollisionCone, HeadingStraightAtACylinderIsPredictedHeadingAwayIsNot) {
  for (const char* name : {"literal", "calibrated"}) {
    SCOPED_TRACE(name);
    const PredictionSettings s = settings(profile(name));
    // Within R_d = 15 m of the axis: in range under both geometries.
    const ObstacleEstimate o = cylinder(0, {14, 0});
    const ConeTest toward = test_collision_cone(s, Vec2::Zero(), Vec2(8, 0), o);
    EXPECT_TRUE(toward.in_range);
    EXPECT_TRUE(toward.predicted);
    EXPECT_NEAR(toward.chi, 0.0, 1e-12);
    const ConeTest away = test_collision_cone(s, Vec2::Zero(), Vec2(-8, 0), o);
    EXPECT_TRUE(away.in_range);
    EXPECT_FALSE(away.predicted);
  }
}

TEST(CollisionCone, GeometriesDifferInRangeAndTangentCircle) {
  const ObstacleEstimate o = cylinder(0, {20, 0});  // surface 10 m away, centre 20 m
  // G1 (scope): only within the virtual zone, R_im <= 15.
  EXPECT_FALSE(test_collision_cone(settings(profile("literal")), Vec2::Zero(), Vec2(8, 0), o).in_range);
  // G2 (virtual_zone): while sensed, the cone tangent to the 15 m zone.
  const ConeTest g2 = test_collision_cone(settings(profile("calibrated")), Vec2::Zero(), Vec2(8, 0), o);
  EXPECT_TRUE(g2.predicted);
  EXPECT_NEAR(g2.half_angle, std::asin(15.0 / 20.0), 1e-12);
  // Beyond the sensor range to the surface, G2 does not run.
  EXPECT_FALSE(test_collision_cone(settings(profile("calibrated")), Vec2::Zero(), Vec2(8, 0), cylinder(0, {25.5, 0})).in_range);
}

TEST(CollisionCone, InsideTheTangentCircleEscapesOrNot) {
  StarlingParams p = profile("calibrated");
  const ObstacleEstimate o = cylinder(0, {12, 0});  // inside the 15 m zone
  const Vec2 heading = Vec2(std::cos(80 * kDeg), std::sin(80 * kDeg)) * 8.0;
  const ConeTest escape = test_collision_cone(settings(p), Vec2::Zero(), heading, o);
  EXPECT_TRUE(escape.predicted);  // any component toward the centre
  EXPECT_NEAR(escape.half_angle, 0.5 * kPi, 1e-12);
  p.inside_policy = InsidePolicy::none;
  EXPECT_FALSE(test_collision_cone(settings(p), Vec2::Zero(), heading, o).predicted);
}

TEST(CollisionCone, WindowMarginWidensTheCone) {
  StarlingParams p = profile("calibrated");
  const ObstacleEstimate o = cylinder(0, {20, 0});
  const double edge = std::asin(15.0 / 20.0) + 2 * kDeg;
  const Vec2 v(8 * std::cos(edge), 8 * std::sin(edge));
  EXPECT_FALSE(test_collision_cone(settings(p), Vec2::Zero(), v, o).predicted);
  p.window_margin_deg = 5;
  EXPECT_TRUE(test_collision_cone(settings(p), Vec2::Zero(), v, o).predicted);
}

TEST(CollisionCone, CrossingThreatIsPredictedWithRelativeVelocityNotWithHeading) {
  // A cylinder ahead to the right, moving +y at 15 m/s across the UAV's track.
  // Bearing -50.2 deg, half-angle 39.9 deg: the heading (0 deg) is outside the
  // cone, the relative velocity (8, -15) at -61.9 deg is inside.
  const ObstacleEstimate o = cylinder(0, {15, -18}, 10.0, {0, 15});
  StarlingParams p = profile("calibrated");
  EXPECT_TRUE(test_collision_cone(settings(p), Vec2::Zero(), Vec2(8, 0), o).predicted);
  p.prediction = PredictionVelocity::heading;
  EXPECT_FALSE(test_collision_cone(settings(p), Vec2::Zero(), Vec2(8, 0), o).predicted);
  // For a static obstacle both readings agree.
  const ObstacleEstimate still = cylinder(0, {15, -18});
  EXPECT_FALSE(test_collision_cone(settings(p), Vec2::Zero(), Vec2(8, 0), still).predicted);
  p.prediction = PredictionVelocity::relative_velocity;
  EXPECT_FALSE(test_collision_cone(settings(p), Vec2::Zero(), Vec2(8, 0), still).predicted);
}

TEST(Rotation, TurnsTheShorterWayRound) {
  const StarlingParams p = profile("calibrated");
  SelfState self;
  self.id = 0;
  // Heading 10 deg left of the centre line of a cylinder ahead: turn left (CCW).
  self.p = Vec3(8 * std::cos(10 * kDeg), 8 * std::sin(10 * kDeg), 0);
  std::vector<ObstacleEstimate> obstacles = {cylinder(0, {20, 0})};
  const EvasionOutcome left = evasion_pattern(p, settings(p), self, obstacles, nullptr);
  ASSERT_TRUE(left.gamma);
  EXPECT_EQ(left.c_r, 1);
  EXPECT_NEAR(left.theta, std::asin(15.0 / 20.0), 1e-12);  // the left tangent
  // The lateral part of f_obs turns the heading left: u_perp = -u_x sin psi + u_y cos psi > 0.
  const double psi = 10 * kDeg;
  EXPECT_GT(-left.force.x() * std::sin(psi) + left.force.y() * std::cos(psi), 0.0);
  // Mirrored: right of the centre line, turn right (CW).
  self.p.y() = -self.p.y();
  const EvasionOutcome right = evasion_pattern(p, settings(p), self, obstacles, nullptr);
  EXPECT_EQ(right.c_r, -1);
  EXPECT_NEAR(right.theta, -std::asin(15.0 / 20.0), 1e-12);
}

TEST(EvasionVerticalExtent, AnObstacleWellBelowIsNotEvadedWithTheKeyOn) {
  StarlingParams p = profile("calibrated");
  SelfState self;
  self.q = Vec3(0, 0, 50);
  self.p = Vec3(8, 0, 0);
  // Dead ahead, its top 6 m below the UAV: beyond obstacle_clearance (5 m).
  ObstacleEstimate low = cylinder(0, {20, 0});
  low.bottom = 20.0, low.top = 44.0;
  std::vector<ObstacleEstimate> obstacles = {low};
  EXPECT_TRUE(evasion_pattern(p, settings(p), self, obstacles, nullptr).gamma) << "A13: a tall column";
  p.vertical_extent = true;
  EXPECT_FALSE(evasion_pattern(p, settings(p), self, obstacles, nullptr).gamma);
  obstacles[0].top = 46.0;  // within the clearance: evaded
  EXPECT_TRUE(evasion_pattern(p, settings(p), self, obstacles, nullptr).gamma);
}

TEST(Rotation, FixedPoliciesIgnoreTheSide) {
  EXPECT_EQ(rotation_direction(RotationPolicy::nearest, 0.1), 1);
  EXPECT_EQ(rotation_direction(RotationPolicy::nearest, -0.1), -1);
  EXPECT_EQ(rotation_direction(RotationPolicy::fixed_cw, 0.1), -1);
  EXPECT_EQ(rotation_direction(RotationPolicy::fixed_ccw, -0.1), 1);
}

TEST(Rotation, LatchedPerObstacleWhilePredicted) {
  const StarlingParams p = profile("calibrated");
  SelfState self;
  std::vector<ObstacleEstimate> obstacles = {cylinder(4, {20, 0})};
  RotationLatch latch;
  self.p = Vec3(8 * std::cos(5 * kDeg), 8 * std::sin(5 * kDeg), 0);
  EXPECT_EQ(evasion_pattern(p, settings(p), self, obstacles, &latch).c_r, 1);
  // The heading crosses the centre line: the latched direction holds.
  self.p.y() = -self.p.y();
  EXPECT_EQ(evasion_pattern(p, settings(p), self, obstacles, &latch).c_r, 1);
  EXPECT_EQ(evasion_pattern(p, settings(p), self, obstacles, nullptr).c_r, -1);
  // Once not predicted it is forgotten.
  self.p = Vec3(-8, 0, 0);
  EXPECT_FALSE(evasion_pattern(p, settings(p), self, obstacles, &latch).gamma);
  self.p = Vec3(8 * std::cos(5 * kDeg), -8 * std::sin(5 * kDeg), 0);
  EXPECT_EQ(evasion_pattern(p, settings(p), self, obstacles, &latch).c_r, -1);
}

TEST(Rotation, ALatchThatWouldTurnTheRelativeVelocityRoundGivesWay) {
  // Inside the virtual zone (escape: half-angle 90 deg) beside a threat 13.6 m
  // to the south that overtakes at 15 m/s: the relative velocity points west,
  // and the latch takes the western tangent (c_r = -1).
  StarlingParams p = profile("safe");
  SelfState self;
  self.p = Vec3(12, -1, 0);
  std::vector<ObstacleEstimate> obstacles = {cylinder(7, {0, -13.6}, 10.0, {15, 0})};
  RotationLatch latch;
  ASSERT_EQ(evasion_pattern(p, settings(p), self, obstacles, &latch).c_r, -1);
  // The threat reverses: the relative velocity (27, -1) now points east. The
  // latched tangent would turn it by 178 deg, the UAV round into the threat's
  // path; beyond c_r_latch_max_turn_deg the nearest tangent is taken.
  obstacles[0].velocity = Vec2(-15, 0);
  p.c_r_latch_max_turn_deg = 135;
  RotationLatch kept = latch;
  const EvasionOutcome released = evasion_pattern(p, settings(p), self, obstacles, &latch);
  EXPECT_EQ(released.c_r, 1);
  EXPECT_NEAR(released.theta, 0.0, 1e-12);  // east, the way the relative velocity points
  EXPECT_EQ(evasion_pattern(p, settings(p), self, obstacles, &latch).c_r, 1) << "and that one is latched";
  p.c_r_latch_max_turn_deg = 180;  // always kept
  EXPECT_EQ(evasion_pattern(p, settings(p), self, obstacles, &kept).c_r, -1);
  // Against chattering it still holds: a heading that crosses the centre line
  // of a static cylinder ahead turns its velocity by 54 deg the latched way.
  p.c_r_latch_max_turn_deg = 135;
  std::vector<ObstacleEstimate> ahead = {cylinder(4, {20, 0})};
  RotationLatch crossing;
  self.q = Vec3::Zero();
  self.p = Vec3(8 * std::cos(5 * kDeg), 8 * std::sin(5 * kDeg), 0);
  ASSERT_EQ(evasion_pattern(p, settings(p), self, ahead, &crossing).c_r, 1);
  self.p.y() = -self.p.y();
  EXPECT_EQ(evasion_pattern(p, settings(p), self, ahead, &crossing).c_r, 1);
}

TEST(EvasionForce, FormsAndDirection) {
  StarlingParams p = profile("literal");  // unit, c5 = 1
  const Vec3 unit = evasion_force(p, 0.5 * kPi, Vec2(8, 0), Vec2(8, 0));
  EXPECT_NEAR((unit - Vec3(0, 1, 0)).norm(), 0.0, 1e-12);
  p.evasion_direction = EvasionDirection::away;
  EXPECT_NEAR((evasion_force(p, 0.5 * kPi, Vec2(8, 0), Vec2(8, 0)) - Vec3(0, -1, 0)).norm(), 0.0, 1e-12);
  p = profile("calibrated");  // velocity form, c5 = 2, obstacle frame
  // Own velocity (8, 0), obstacle moving (-4, 0): relative (12, 0) turned to +y.
  const Vec3 v = evasion_force(p, 0.5 * kPi, Vec2(8, 0), Vec2(12, 0));
  EXPECT_NEAR((v - Vec3(-24, 24, 0)).norm(), 0.0, 1e-12);
  p.evasion_frame = EvasionFrame::ground;
  EXPECT_NEAR((evasion_force(p, 0.5 * kPi, Vec2(8, 0), Vec2(12, 0)) - Vec3(-16, 16, 0)).norm(), 0.0, 1e-12);
}

TEST(EvasionPattern, SteersAroundTheNearestPredictedSurface) {
  const StarlingParams p = profile("calibrated");
  SelfState self;
  self.p = Vec3(8, 0, 0);
  // Two obstacles straight ahead; the second (by id) is nearer to its surface.
  std::vector<ObstacleEstimate> obstacles = {cylinder(1, {22, 0}, 10.0), cylinder(2, {21, 0}, 12.0)};
  const EvasionOutcome out = evasion_pattern(p, settings(p), self, obstacles, nullptr);
  EXPECT_TRUE(out.near);
  EXPECT_EQ(out.obstacle, 1);
  self.p = Vec3(-8, 0, 0);
  const EvasionOutcome none = evasion_pattern(p, settings(p), self, obstacles, nullptr);
  EXPECT_TRUE(none.near);
  EXPECT_FALSE(none.gamma);
  EXPECT_DOUBLE_EQ(none.force.norm(), 0.0);
}

}  // namespace
}  // namespace starling
