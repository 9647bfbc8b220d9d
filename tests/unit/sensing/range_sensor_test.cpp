#include "starling/sensing/range_sensor.hpp"

#include <gtest/gtest.h>

#include <cmath>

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
  std::vector<int> scratch, struck;
  SensorReading reading;
  sensor.scan_labelled(world, uav[0], 0.0, 0.0, {}, scratch, reading, &struck);
  ASSERT_EQ(reading.ranges.size(), 360u);
  int hits = 0;
  for (std::size_t k = 0; k < reading.ranges.size(); ++k) {
    const double azimuth = sensor.fan().rays()[k].azimuth;
    const double range = reading.ranges[k];
    const double expected = analytic_distance(azimuth, 12, 3, 4);
    if (std::isnan(expected) || expected > cfg.range) {
      EXPECT_FALSE(std::isfinite(range)) << "azimuth " << azimuth;
      continue;
    }
    // Rays grazing the rim are ill-conditioned; the rest must be exact to 1 mm.
    const double grazing = std::fabs(std::sin(azimuth - std::atan2(3, 12))) * std::hypot(12, 3);
    if (grazing > 3.9) continue;
    ASSERT_TRUE(std::isfinite(range)) << "azimuth " << azimuth;
    EXPECT_NEAR(range, expected, 1e-3) << "azimuth " << azimuth;
    EXPECT_EQ(struck[k], 0);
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
  SensorReading reading;
  const ScanCounts counts = sensor.scan(world, uav[0], 0.0, 0.0, {}, scratch, reading);
  EXPECT_TRUE(scratch.empty());
  EXPECT_EQ(counts.returns, 0);
  for (double r : reading.ranges) EXPECT_FALSE(std::isfinite(r));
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
  SensorReading reading;
  sensor.scan(world, uav[0], kPi / 2, 0.0, {}, scratch, reading);  // heading +y: ray 0 points at it
  EXPECT_NEAR(reading.ranges[0], 8.0, 1e-3);
  EXPECT_FALSE(std::isfinite(reading.ranges[1]));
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
  CollisionWorld world({s, test::box({0, 10, 0}, {4, 4, 4})}, 1, 0.5, 0.0, GetParam());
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

namespace starling {
namespace {

/// A UAV at the origin facing a wall 8 m ahead, wide enough for every ray of
/// a 1-degree, one-ring fan within +-60 degrees.
struct FacingWall {
  static ObstacleSpec wall() { return test::box({9, 0, 0}, {2, 40, 40}); }
  FacingWall() { world.sync(0.0, std::vector<Vec3>{Vec3::Zero()}); }
  ScanCounts scan(const RangeSensor& sensor, const ScanKey& key, SensorReading& out) {
    return sensor.scan(world, Vec3::Zero(), 0.0, 0.0, key, scratch, out);
  }
  CollisionWorld world{{wall()}, 1, 0.5, 0.0};
  std::vector<int> scratch;
};

SensorConfig fine_ring() {
  SensorConfig cfg;
  cfg.azimuth_rays = 360;
  cfg.elevation_rays = 1;
  return cfg;
}

TEST(SensorImperfections, RangeNoiseHasTheConfiguredStandardDeviation) {
  SensorConfig cfg = fine_ring();
  const RangeSensor exact(cfg);
  cfg.range_noise = 0.1;
  const RangeSensor noisy(cfg);
  FacingWall scene;
  SensorReading truth, reading;
  scene.scan(exact, {}, truth);
  double sum = 0, sum2 = 0;
  std::int64_t n = 0;
  for (std::uint64_t step = 0; n < 100000; ++step) {
    scene.scan(noisy, {7, 0, step}, reading);
    for (std::size_t r = 0; r < truth.ranges.size(); ++r) {
      if (!std::isfinite(truth.ranges[r]) || truth.ranges[r] > 12.0) continue;  // well inside the range: no clipping
      const double e = reading.ranges[r] - truth.ranges[r];
      sum += e;
      sum2 += e * e;
      ++n;
    }
  }
  const double mean = sum / n, sd = std::sqrt(sum2 / n - mean * mean);
  EXPECT_NEAR(sd, 0.1, 0.005);  // within 5 % of the setting
  EXPECT_NEAR(mean, 0.0, 4 * 0.1 / std::sqrt(static_cast<double>(n)));
}

TEST(SensorImperfections, DropoutFractionFallsInItsBinomialInterval) {
  SensorConfig cfg = fine_ring();
  cfg.dropout = 0.3;
  const RangeSensor sensor(cfg);
  FacingWall scene;
  SensorReading reading;
  std::int64_t returns = 0, dropped = 0;
  for (std::uint64_t step = 0; returns + dropped < 100000; ++step) {
    const ScanCounts c = scene.scan(sensor, {7, 3, step}, reading);
    returns += c.returns;
    dropped += c.dropped;
    std::int64_t finite = 0;
    for (double r : reading.ranges) finite += std::isfinite(r);
    ASSERT_EQ(finite, c.returns);
  }
  const double n = static_cast<double>(returns + dropped), f = dropped / n;
  // 99.99 % two-sided binomial (normal approximation) interval.
  EXPECT_NEAR(f, 0.3, 3.9 * std::sqrt(0.3 * 0.7 / n));
}

TEST(SensorImperfections, DrawsDependOnSeedUavAndStepOnly) {
  SensorConfig cfg = fine_ring();
  cfg.range_noise = 0.05;
  cfg.dropout = 0.2;
  const RangeSensor sensor(cfg);
  FacingWall scene;
  SensorReading a, b, c;
  scene.scan(sensor, {5, 2, 40}, a);
  scene.scan(sensor, {5, 3, 40}, c);  // another UAV, same step
  scene.scan(sensor, {5, 2, 40}, b);  // the first key again, after other draws
  EXPECT_EQ(a.ranges, b.ranges);
  EXPECT_NE(a.ranges, c.ranges);
}

TEST(SensorImperfections, FieldOfViewKeepsTheColumnsWithinHalfOfItOfTheHeading) {
  SensorConfig cfg;
  cfg.fov_deg = 90;
  const RayFan fan(cfg);
  EXPECT_EQ(fan.columns(), 9);  // -40 ... +40 deg at 10 deg: the resolution is unchanged
  EXPECT_FALSE(fan.wraps());
  for (const auto& r : fan.rays()) EXPECT_LE(std::fabs(r.azimuth), 45.0 * kPi / 180.0 + 1e-12);
  // An obstacle behind the UAV returns nothing; ahead, it does.
  CollisionWorld world({test::tall_cylinder(-8, 0, 2)}, 1, 0.5, 0.0);
  const Vec3 p = Vec3::Zero();
  world.sync(0.0, std::vector<Vec3>{p});
  const RangeSensor sensor(cfg);
  std::vector<int> scratch;
  SensorReading reading;
  EXPECT_EQ(sensor.scan(world, p, 0.0, 0.0, {}, scratch, reading).returns, 0);
  EXPECT_GT(sensor.scan(world, p, kPi, 0.0, {}, scratch, reading).returns, 0);
}

}  // namespace
}  // namespace starling
