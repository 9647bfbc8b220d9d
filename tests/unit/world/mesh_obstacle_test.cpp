// Mesh obstacles and the ground in the collision world: rays meet the exact
// triangles at the analytic distance, a UAV flown into a mesh wall or into the
// ground is a contact, and the ground-truth distance of a mesh is signed.

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include "starling/world/collision_world.hpp"
#include "support/test_support.hpp"
#include "support/box_mesh.hpp"

namespace starling {
namespace {

/// A closed box x in [-1, 1], y in [-0.25, 0.25], z in [0, 1], wound outward (a wall's shape).
ObjTriangles wall_obj() { return test::box_mesh({-1, -0.25, 0}, {1, 0.25, 1}); }

constexpr double kYaw = 0.3, kScale = 4.0;  // the wall: 8 m long, 2 m thick, 4 m high
const Vec3 kOrigin(10, 5, 0);

ObstacleSpec wall() {
  ObstacleSpec o;
  o.shape = ShapeType::mesh;
  o.center = kOrigin;
  o.mesh = make_mesh_geometry(wall_obj(), "wall.obj", kYaw, kScale);
  return o;
}

Vec3 normal() { return {-std::sin(kYaw), std::cos(kYaw), 0.0}; }  // the wall's +y face, turned by yaw
Vec3 along() { return {std::cos(kYaw), std::sin(kYaw), 0.0}; }

TEST(MeshObstacle, RaysHitTheTrianglesAtTheAnalyticDistance) {
  CollisionWorld world({wall()}, 0, 0.5, 0.0);
  world.sync(0.0, {});
  const std::vector<int> all{0};
  const double face = 0.25 * kScale;  // the +y face lies this far from the origin along the normal
  for (double offset : {-3.0, 0.0, 2.5})
    for (double angle : {0.0, 0.4, -0.7}) {
      // From 6 m in front of the face, toward it at `angle` off the normal.
      const Vec3 from = kOrigin + Vec3(0, 0, 2) + offset * along() + (face + 6.0) * normal();
      const Vec3 dir = -std::cos(angle) * normal() + std::sin(angle) * along();
      const double expected = 6.0 / std::cos(angle);
      const Vec3 end = from + 20.0 * dir;
      if (std::fabs(offset + 6.0 * std::tan(angle)) >= kScale) continue;  // would pass beside the wall
      const RayHit hit = world.cast_ray(from, end, all);
      ASSERT_TRUE(hit.hit) << offset << " " << angle;
      EXPECT_NEAR(hit.distance, expected, 1e-9) << offset << " " << angle;
      EXPECT_EQ(hit.obstacle, 0);
    }
  // Over the top (4 m high) it sees nothing.
  const Vec3 above = kOrigin + Vec3(0, 0, 4.5) + 7.0 * normal();
  EXPECT_FALSE(world.cast_ray(above, above - 20.0 * normal(), all).hit);
}

TEST(MeshObstacle, AUavFlownIntoTheWallIsAContact) {
  // Zone: the triangles against the body (0.5 m) grown by the margin (1 m).
  CollisionWorld world({wall()}, 1, 0.5, 1.0);
  const double face = 0.25 * kScale;
  auto contacts_at = [&](double gap) {
    const std::vector<Vec3> p{kOrigin + Vec3(0, 0, 2) + (face + gap) * normal()};
    world.sync(0.0, p);
    return world.check_contacts();
  };
  EXPECT_EQ(contacts_at(1.6).obstacle_pairs, 0);
  const ContactReport in = contacts_at(1.4);
  EXPECT_EQ(in.obstacle_pairs, 1);
  EXPECT_EQ(in.in_zone[0], 1);
  EXPECT_EQ(contacts_at(0.2).obstacle_pairs, 1);  // flown right into it
}

TEST(MeshObstacle, SignedDistanceIsNegativeInside) {
  const ObstacleSpec o = wall();
  const double face = 0.25 * kScale;
  EXPECT_NEAR(o.signed_distance(kOrigin + Vec3(0, 0, 2) + (face + 3.0) * normal(), 0.0), 3.0, 1e-9);
  EXPECT_NEAR(o.signed_distance(kOrigin + Vec3(0, 0, 2) + (face - 0.5) * normal(), 0.0), -0.5, 1e-9);
  EXPECT_NEAR(o.signed_distance(kOrigin + Vec3(0, 0, 7), 0.0), 3.0, 1e-9);  // above the roof
}

TEST(Ground, RaysHitItAndAUavTouchingItHasCrashed) {
  CollisionWorld world({}, 2, 0.5, 1.0, kDefaultRayMeshTolerance, 3.0);
  std::vector<Vec3> p{{0, 0, 3.4}, {20, 0, 3.6}};
  world.sync(0.0, p);
  const ContactReport c = world.check_contacts();
  EXPECT_EQ(c.obstacle_pairs, 1);
  EXPECT_EQ(c.in_zone[0], 1);  // 0.4 m above the ground with a 0.5 m body
  EXPECT_EQ(c.in_zone[1], 0);  // the margin is for obstacles; the ground's zone is the plane itself
  const RayHit down = world.cast_ground({0, 0, 13}, {8, 0, -3});  // slope 2:1 down
  ASSERT_TRUE(down.hit);
  EXPECT_EQ(down.obstacle, kGroundHit);
  EXPECT_NEAR(down.distance, 5.0 * std::sqrt(5.0), 1e-12);
  EXPECT_NEAR(down.point.x(), 5.0, 1e-12);
  EXPECT_FALSE(world.cast_ground({0, 0, 13}, {8, 0, 4}).hit);  // ends above it
  EXPECT_FALSE(world.cast_ground({0, 0, 13}, {8, 0, 20}).hit);  // going up
}

}  // namespace
}  // namespace starling
