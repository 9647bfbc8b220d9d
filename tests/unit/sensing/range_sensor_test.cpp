#include "starling/sensing/range_sensor.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "starling/sensing/perception.hpp"
#include "support/test_support.hpp"

namespace starling {
namespace {

/// Distance along a horizontal ray from the origin at angle a to a vertical
/// cylinder of radius r centred at (cx, cy); NaN if it misses.
double analytic_distance(double a, double cx, double cy, double r) {
  const double dx = std::cos(a), dy = std::sin(a);
  const double b = dx * cx + dy * cy;
  const double disc = b * b - (cx * cx + cy * cy - r * r);
  if (disc < 0 || b - std::sqrt(disc) < 0) return std::nan("");  // misses, or behind the origin
  return b - std::sqrt(disc);
}

class RayTargets : public ::testing::TestWithParam<double> {};

// Both ray targets: the tessellated surface (default) and Bullet's exact convex shape (0).
INSTANTIATE_TEST_SUITE_P(MeshAndExact, RayTargets, ::testing::Values(kDefaultRayMeshTolerance, 0.0));

TEST_P(RayTargets, HorizontalRaysReturnAnalyticDistancesToACylinder) {
  SensorConfig cfg;
  cfg.elevation_rays = 1;
  cfg.azimuth_rays = 360;
  cfg.range = 15;
  CollisionWorld world({test::tall_cylinder(12, 3, 4)}, 1, 0.5, 0.0, GetParam());
  const std::vector<Vec3> uav{Vec3(0, 0, 10)};
  world.sync(0.0, uav);
  RangeSensor sensor(cfg);
  std::vector<int> scratch;
  std::vector<RayReading> rays;
  sensor.scan(world, uav[0], 0.0, scratch, rays);
  ASSERT_EQ(rays.size(), 360u);
  int hits = 0;
  for (const RayReading& r : rays) {
    const double expected = analytic_distance(r.azimuth, 12, 3, 4);
    if (std::isnan(expected) || expected > cfg.range) {
      EXPECT_FALSE(r.hit.hit) << "azimuth " << r.azimuth;
      continue;
    }
    // Rays grazing the rim are ill-conditioned; the rest must be exact to 1 mm.
    const double grazing = std::fabs(std::sin(r.azimuth - std::atan2(3, 12))) * std::hypot(12, 3);
    if (grazing > 3.9) continue;
    ASSERT_TRUE(r.hit.hit) << "azimuth " << r.azimuth;
    EXPECT_NEAR(r.hit.distance, expected, 1e-3) << "azimuth " << r.azimuth;
    EXPECT_EQ(r.hit.obstacle, 0);
    ++hits;
  }
  EXPECT_GT(hits, 20);
}

TEST(RangeSensor, CastsNoRayWithoutObstaclesInRange) {
  SensorConfig cfg;
  CollisionWorld world({test::tall_cylinder(100, 0, 5)}, 1, 0.5, 0.0);
  const std::vector<Vec3> uav{Vec3::Zero()};
  world.sync(0.0, uav);
  RangeSensor sensor(cfg);
  std::vector<int> scratch;
  std::vector<RayReading> rays;
  sensor.scan(world, uav[0], 0.0, scratch, rays);
  EXPECT_TRUE(scratch.empty());
  for (const RayReading& r : rays) EXPECT_FALSE(r.hit.hit);
}

TEST(RangeSensor, FanIsFixedInTheHeadingFrame) {
  SensorConfig cfg;
  cfg.elevation_rays = 1;
  cfg.azimuth_rays = 4;
  CollisionWorld world({test::tall_cylinder(0, 10, 2)}, 1, 0.5, 0.0);  // straight along +y
  const std::vector<Vec3> uav{Vec3::Zero()};
  world.sync(0.0, uav);
  RangeSensor sensor(cfg);
  std::vector<int> scratch;
  std::vector<RayReading> rays;
  sensor.scan(world, uav[0], kPi / 2, scratch, rays);  // heading +y: ray 0 points at it
  ASSERT_TRUE(rays[0].hit.hit);
  EXPECT_NEAR(rays[0].hit.distance, 8.0, 1e-3);
  EXPECT_FALSE(rays[1].hit.hit);
}

TEST(Perception, CircleFitRecoversACylinderFromItsHits) {
  SensorConfig cfg;  // the default fan: 36 x 5
  const Vec2 centre(9, -7);
  CollisionWorld world({test::tall_cylinder(centre.x(), centre.y(), 6)}, 1, 0.5, 0.0);
  const std::vector<Vec3> uav{Vec3(0, 0, 20)};
  world.sync(0.0, uav);
  RangeSensor sensor(cfg);
  std::vector<int> scratch;
  std::vector<RayReading> rays;
  sensor.scan(world, uav[0], 0.3, scratch, rays);
  Perception p(cfg);
  p.update_from_rays(0.0, uav[0], rays);
  std::vector<ObstacleEstimate> est;
  p.estimates_at(0.0, uav[0], est);
  ASSERT_EQ(est.size(), 1u);
  EXPECT_GE(est[0].hits, 3);
  EXPECT_NEAR(est[0].center.x(), centre.x(), 0.03);
  EXPECT_NEAR(est[0].center.y(), centre.y(), 0.03);
  EXPECT_NEAR(est[0].radius, 6.0, 0.03);
  EXPECT_NEAR(est[0].distance, centre.norm(), 0.03);
  EXPECT_NEAR(est[0].bearing, std::atan2(centre.y(), centre.x()), 1e-3);
}

TEST(Perception, AngularExtentFormulaWithTwoHits) {
  // Two hits symmetric about the x-axis on a circle of radius 3 centred at (10, 0).
  const double r = 3, c = 10, half = 0.05;
  std::vector<Vec2> pts;
  for (double a : {-half, half}) {
    const double d = c * std::cos(a) - std::sqrt(r * r - c * c * std::sin(a) * std::sin(a));
    pts.emplace_back(d * std::cos(a), d * std::sin(a));
  }
  const double spacing = 2 * std::asin(r / c) - 2 * half;  // so that half-extent + spacing/2 = tangent angle
  const CircleEstimate e = estimate_circle(pts, Vec2::Zero(), spacing);
  EXPECT_NEAR(e.center.y(), 0.0, 1e-9);
  EXPECT_GT(e.radius, 0.0);
  // With the extent equal to the tangent half-angle and rho on the central ray, US = rho / (1 - sin delta).
  EXPECT_NEAR(e.center.x(), (c - r) / (1 - r / c), 0.2);
}

TEST(Perception, VelocityIsEstimatedFromSuccessiveReadings) {
  SensorConfig cfg;
  cfg.velocity_smoothing_s = 0.0;  // no smoothing: the finite difference itself
  RangeSensor sensor(cfg);
  Perception p(cfg);
  std::vector<int> scratch;
  std::vector<RayReading> rays;
  const std::vector<Vec3> uav{Vec3(0, 0, 0)};
  ObstacleSpec o = test::tall_cylinder(12, 0, 4);
  o.motion.type = MotionType::constant_velocity;
  o.motion.velocity = {0, 5, 0};
  CollisionWorld world({o}, 1, 0.5, 0.0);
  for (int k = 0; k < 3; ++k) {
    const double t = 0.025 * k;
    world.sync(t, uav);
    sensor.scan(world, uav[0], 0.0, scratch, rays);
    p.update_from_rays(t, uav[0], rays);
  }
  std::vector<ObstacleEstimate> est;
  p.estimates_at(0.05, uav[0], est);
  ASSERT_EQ(est.size(), 1u);
  EXPECT_NEAR(est[0].velocity.x(), 0.0, 0.2);
  EXPECT_NEAR(est[0].velocity.y(), 5.0, 0.2);
}

TEST(Perception, AStaticObstacleComingIntoViewDoesNotAppearToMove) {
  // The UAV closes on a static cylinder from beyond range: the first readings
  // have one or two hits (angular-extent centres, metres off), later ones are
  // fitted. Differencing across the two kinds once gave 85 m/s here.
  SensorConfig cfg;
  RangeSensor sensor(cfg);
  Perception p(cfg);
  CollisionWorld world({test::tall_cylinder(0, 0, 10)}, 1, 0.5, 0.0);
  std::vector<int> scratch;
  std::vector<RayReading> rays;
  std::vector<ObstacleEstimate> est;
  int fitted_readings = 0;
  for (int k = 0; k < 60; ++k) {
    const double t = 0.025 * k;
    const std::vector<Vec3> uav{Vec3(-25.5 + 8.0 * t, 3.0 + 6.0 * t, 20)};
    world.sync(t, uav);
    sensor.scan(world, uav[0], 0.6, scratch, rays);
    p.update_from_rays(t, uav[0], rays);
    p.estimates_at(t, uav[0], est);
    if (est.empty()) continue;
    fitted_readings += est[0].hits >= 3;
    EXPECT_LT(est[0].velocity.norm(), 0.5) << "t = " << t << ", hits " << est[0].hits;
  }
  EXPECT_GT(fitted_readings, 10);
}

}  // namespace
}  // namespace starling

namespace starling {
namespace {

TEST_P(RayTargets, ElevatedRaysHitSpheresAndBoxesWhereGeometrySays) {
  ObstacleSpec s;
  s.shape = ShapeType::sphere;
  s.center = {10, 0, 0};
  s.radius = 3;
  ObstacleSpec b;
  b.shape = ShapeType::box;
  b.center = {0, 10, 0};
  b.size = {4, 4, 4};
  CollisionWorld world({s, b}, 1, 0.5, 0.0, GetParam());
  const std::vector<Vec3> uav{Vec3::Zero()};
  world.sync(0.0, uav);
  const std::vector<int> both{0, 1};
  const RayHit hs = world.cast_ray({0, 0, 0}, {15, 0, 0}, both);
  ASSERT_TRUE(hs.hit);
  EXPECT_EQ(hs.obstacle, 0);
  EXPECT_NEAR(hs.distance, 7.0, 1e-3);
  // A ray climbing at 10 degrees toward the box face at y = 8 meets it at 8 / cos(10 deg).
  const double e = 10.0 * kPi / 180;
  const RayHit hb = world.cast_ray({0, 0, 0}, Vec3(0, std::cos(e), std::sin(e)) * 15, both);
  ASSERT_TRUE(hb.hit);
  EXPECT_EQ(hb.obstacle, 1);
  EXPECT_NEAR(hb.distance, 8.0 / std::cos(e), 1e-3);
}

}  // namespace
}  // namespace starling
