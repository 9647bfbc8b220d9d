#include "starling/world/collision_world.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <tuple>

#include "support/test_support.hpp"

namespace starling {
namespace {

TEST(CollisionWorld, CountsAUavInsideAnObstacleZoneAndNotOneOutside) {
  CollisionWorld world({test::tall_cylinder(0, 0, 10)}, 2, 0.5, 0.0);
  const std::vector<Vec3> uavs{Vec3(9.0, 0, 10), Vec3(12.0, 0, 10)};
  world.sync(0.0, uavs);
  const ContactReport r = world.check_contacts();
  EXPECT_EQ(r.obstacle_pairs, 1);
  EXPECT_EQ(r.in_zone[0], 1);
  EXPECT_EQ(r.in_zone[1], 0);
  EXPECT_EQ(r.uav_pairs, 0);
}

TEST(CollisionWorld, SafetyMarginInflatesTheZone) {
  const std::vector<Vec3> uav{Vec3(12.0, 0, 10)};  // body surface 1.5 m from the cylinder
  CollisionWorld tight({test::tall_cylinder(0, 0, 10)}, 1, 0.5, 1.0);
  tight.sync(0.0, uav);
  EXPECT_EQ(tight.check_contacts().obstacle_pairs, 0);
  CollisionWorld wide({test::tall_cylinder(0, 0, 10)}, 1, 0.5, 2.0);
  wide.sync(0.0, uav);
  EXPECT_EQ(wide.check_contacts().obstacle_pairs, 1);
}

TEST(CollisionWorld, UavBodiesTouchBelowTwiceTheirRadius) {
  CollisionWorld world({}, 3, 0.5, 0.0);
  const std::vector<Vec3> uavs{Vec3(0, 0, 0), Vec3(0.9, 0, 0), Vec3(5, 0, 0)};
  world.sync(0.0, uavs);
  EXPECT_EQ(world.check_contacts().uav_pairs, 1);
  const std::vector<Vec3> apart{Vec3(0, 0, 0), Vec3(1.1, 0, 0), Vec3(5, 0, 0)};
  world.sync(0.0, apart);
  EXPECT_EQ(world.check_contacts().uav_pairs, 0);
}

TEST(CollisionWorld, MovingObstaclesAreWhereTheirPathSays) {
  ObstacleSpec o = test::tall_cylinder(0, 0, 2);
  o.motion.type = MotionType::constant_velocity;
  o.motion.velocity = {10, 0, 0};
  CollisionWorld world({o}, 1, 0.5, 0.0);
  const std::vector<Vec3> uav{Vec3(20, 0, 0)};
  world.sync(0.0, uav);
  EXPECT_EQ(world.check_contacts().obstacle_pairs, 0);
  world.sync(2.0, uav);  // the cylinder is now centred on the UAV
  EXPECT_EQ(world.check_contacts().obstacle_pairs, 1);
  std::vector<int> near;
  world.obstacles_near(Vec3(20, 0, 0), 1.0, near);
  EXPECT_EQ(near, std::vector<int>{0});
}

TEST(CollisionWorld, SpheresAndBoxes) {
  ObstacleSpec s;
  s.shape = ShapeType::sphere;
  s.center = {0, 0, 0};
  s.radius = 3;
  CollisionWorld world({s, test::box({20, 0, 0}, {4, 4, 4})}, 3, 0.5, 0.0);
  const std::vector<Vec3> uavs{Vec3(3.3, 0, 0), Vec3(22.4, 0, 0), Vec3(10, 0, 0)};
  world.sync(0.0, uavs);
  const ContactReport r = world.check_contacts();
  EXPECT_EQ(r.obstacle_pairs, 2);
  EXPECT_EQ(r.in_zone, (std::vector<std::uint8_t>{1, 1, 0}));
  const RayHit hit = world.cast_ray({10, 0, 0}, {30, 0, 0}, std::vector<int>{0, 1});
  ASSERT_TRUE(hit.hit);
  EXPECT_EQ(hit.obstacle, 1);
  EXPECT_NEAR(hit.distance, 8.0, 1e-3);
}

struct ShapeCase {
  ObstacleSpec obstacle;
  double half_extent;  ///< centre-to-surface distance along each axis
};

ShapeCase cylinder_case() { return {test::tall_cylinder(0, 0, 4), 4.0}; }
ShapeCase sphere_case() {
  ObstacleSpec s;
  s.shape = ShapeType::sphere;
  s.center = {0, 0, 0};
  s.radius = 4;
  return {s, 4.0};
}
ShapeCase box_case() { return {test::box({0, 0, 0}, {8, 8, 8}), 4.0}; }

// Both ray targets (tessellated surface and exact convex shape) and all three shapes.
class RayTargetShapes : public ::testing::TestWithParam<std::tuple<double, int>> {
 protected:
  ShapeCase shape() const {
    switch (std::get<1>(GetParam())) {
      case 0: return cylinder_case();
      case 1: return sphere_case();
      default: return box_case();
    }
  }
  double tolerance() const { return std::get<0>(GetParam()); }
};

INSTANTIATE_TEST_SUITE_P(MeshAndExact, RayTargetShapes,
                         ::testing::Combine(::testing::Values(kDefaultRayMeshTolerance, 0.0), ::testing::Values(0, 1, 2)));

TEST_P(RayTargetShapes, RaysFromOutsideHitTheNearSurfaceFromEverySide) {
  const ShapeCase c = shape();
  CollisionWorld world({c.obstacle}, 0, 0.5, 0.0, tolerance());
  world.sync(0.0, {});
  const Vec3 centre = c.obstacle.center;
  // Horizontal sides for every shape; vertical ones where the shape is closed nearby.
  std::vector<Vec3> sides{Vec3::UnitX(), -Vec3::UnitX(), Vec3::UnitY(), -Vec3::UnitY()};
  if (c.obstacle.shape != ShapeType::cylinder) {
    sides.push_back(Vec3::UnitZ());
    sides.push_back(-Vec3::UnitZ());
  }
  for (const Vec3& side : sides) {
    const RayHit hit = world.cast_ray(centre + 10.0 * side, centre, std::vector<int>{0});
    ASSERT_TRUE(hit.hit) << "from side " << side.transpose();
    EXPECT_NEAR(hit.distance, 10.0 - c.half_extent, 1e-3) << "from side " << side.transpose();
  }
}

TEST_P(RayTargetShapes, RaysFromInsideSeeNothing) {
  // A sensor inside a solid gets no return; in particular the far wall seen
  // from within must not pass for an obstacle surface.
  const ShapeCase c = shape();
  CollisionWorld world({c.obstacle}, 0, 0.5, 0.0, tolerance());
  world.sync(0.0, {});
  const Vec3 inside = c.obstacle.center + Vec3(1.0, 0.5, 0.0);
  for (int k = 0; k < 16; ++k) {
    const double a = 2 * kPi * k / 16;
    const Vec3 dir(std::cos(a), std::sin(a), 0.0);
    EXPECT_FALSE(world.cast_ray(inside, inside + 15.0 * dir, std::vector<int>{0}).hit) << "ray " << k;
  }
}

TEST(CollisionWorld, ObstaclesSharingAMeshKeepTheirOwnDimensions) {
  // Ray targets of one shape share a unit mesh scaled per obstacle: a small
  // short cylinder next to a large tall one must be hit where its own
  // geometry says, and not above its top.
  ObstacleSpec small = test::tall_cylinder(0, 0, 2);
  small.z_min = 0;
  small.z_max = 10;
  small.center.z() = 5;
  const ObstacleSpec large = test::tall_cylinder(40, 0, 9);
  CollisionWorld world({small, large}, 0, 0.5, 0.0);
  world.sync(0.0, {});
  const std::vector<int> both{0, 1};
  const RayHit s = world.cast_ray({-10, 0.5, 5}, {10, 0.5, 5}, both);
  ASSERT_TRUE(s.hit);
  EXPECT_EQ(s.obstacle, 0);
  EXPECT_NEAR(s.distance, 10 - std::sqrt(4 - 0.25), 1e-3);
  EXPECT_FALSE(world.cast_ray({-10, 0, 10.5}, {10, 0, 10.5}, both).hit);  // just above its top
  const RayHit l = world.cast_ray({20, 3, 200}, {40, 3, 200}, both);
  ASSERT_TRUE(l.hit);
  EXPECT_EQ(l.obstacle, 1);
  EXPECT_NEAR(l.distance, 20 - std::sqrt(81 - 9), 1e-3);
}

}  // namespace
}  // namespace starling
