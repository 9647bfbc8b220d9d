#include "starling/world/obstacle_spec.hpp"

#include <gtest/gtest.h>

#include "support/test_support.hpp"

namespace starling {
namespace {

ObstacleSpec moving_cylinder(MotionType type) {
  ObstacleSpec o;
  o.shape = ShapeType::cylinder;
  o.radius = 10;
  o.z_min = -50;
  o.z_max = 400;
  o.center = {150, 75, 175};
  o.motion.type = type;
  return o;
}

TEST(ObstacleMotion, BackAndForthIsATriangleWave) {
  ObstacleSpec o = moving_cylinder(MotionType::back_and_forth);
  o.motion.to = {200, 75, 175};
  o.motion.speed = 15;
  const double period = 2 * 50 / 15.0;
  EXPECT_NEAR((o.center_at(0) - Vec3(150, 75, 175)).norm(), 0, 1e-12);
  EXPECT_NEAR(o.center_at(1.0).x(), 165, 1e-9);
  EXPECT_NEAR(o.center_at(period / 2).x(), 200, 1e-9);
  EXPECT_NEAR(o.center_at(period / 2 + 1.0).x(), 185, 1e-9);
  EXPECT_NEAR(o.center_at(period + 1.0).x(), 165, 1e-9);
  EXPECT_NEAR(o.velocity_at(1.0).x(), 15, 1e-12);
  EXPECT_NEAR(o.velocity_at(period / 2 + 1.0).x(), -15, 1e-12);
}

TEST(ObstacleMotion, ConstantVelocity) {
  ObstacleSpec o = moving_cylinder(MotionType::constant_velocity);
  o.motion.velocity = {-10, -10, 0};
  EXPECT_NEAR((o.center_at(2.5) - Vec3(125, 50, 175)).norm(), 0, 1e-12);
}

TEST(ObstacleMotion, WaypointLoopReturnsToTheStart) {
  ObstacleSpec o = moving_cylinder(MotionType::waypoint_loop);
  o.motion.waypoints = {{160, 75, 175}, {160, 85, 175}};
  o.motion.speed = 2;
  // Loop length 10 + 10 + sqrt(200).
  const double length = 20 + std::sqrt(200.0);
  EXPECT_NEAR(o.center_at(2.5).x(), 155, 1e-9);
  EXPECT_NEAR(o.center_at(7.5).y(), 80, 1e-9);
  EXPECT_NEAR((o.center_at(length / 2) - Vec3(150, 75, 175)).norm(), 0, 1e-9);
}

TEST(ObstacleGeometry, SignedDistances) {
  ObstacleSpec c = moving_cylinder(MotionType::fixed);
  EXPECT_NEAR(c.signed_distance({165, 75, 0}, 0), 5, 1e-12);
  EXPECT_NEAR(c.signed_distance({152, 75, 0}, 0), -8, 1e-12);
  EXPECT_NEAR(c.signed_distance({150, 75, 403}, 0), 3, 1e-12);  // above the top cap
  ObstacleSpec s;
  s.shape = ShapeType::sphere;
  s.center = {0, 0, 10};
  s.radius = 4;
  EXPECT_NEAR(s.signed_distance({0, 6, 10}, 0), 2, 1e-12);
  EXPECT_NEAR(s.cross_section_radius(10, 0), 4, 1e-12);
  EXPECT_NEAR(s.cross_section_radius(14, 0), 0, 1e-12);
  const ObstacleSpec b = test::box({0, 0, 0}, {2, 4, 6});
  EXPECT_NEAR(b.signed_distance({3, 0, 0}, 0), 2, 1e-12);
  EXPECT_NEAR(b.signed_distance({0, 0, 0}, 0), -1, 1e-12);
  EXPECT_NEAR(b.signed_distance({2, 3, 0}, 0), std::sqrt(2.0), 1e-12);
}

}  // namespace
}  // namespace starling
