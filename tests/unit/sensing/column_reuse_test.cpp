// The range sensor casts one horizontal Bullet ray per fan column against the
// vertical prisms (cylinders, boxes) and derives the other rings' hits from
// it (docs/MODEL.md, Sensing). Pinned here against casting every ray of the
// fan on its own, on generated scenes: prisms of random sizes and heights,
// short boxes the rays pass over and under, spheres among them, and sensor
// positions beside, above and below obstacles.

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "starling/sensing/range_sensor.hpp"

namespace starling {
namespace {

std::vector<ObstacleSpec> random_scene(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> xy(-18, 18), size(0.5, 8), height(-10, 10), kind(0, 1);
  std::vector<ObstacleSpec> scene;
  const int n = std::uniform_int_distribution<int>(1, 8)(rng);
  for (int i = 0; i < n; ++i) {
    ObstacleSpec o;
    const double k = kind(rng);
    o.shape = k < 0.4 ? ShapeType::cylinder : k < 0.8 ? ShapeType::box : ShapeType::sphere;
    o.center = Vec3(xy(rng), xy(rng), height(rng));
    if (o.shape == ShapeType::cylinder) {
      o.radius = size(rng);
      o.z_min = o.center.z() - size(rng);
      o.z_max = o.center.z() + size(rng);
      o.center.z() = 0.5 * (o.z_min + o.z_max);
    } else if (o.shape == ShapeType::box) {
      o.size = Vec3(size(rng), size(rng), size(rng));
    } else {
      o.radius = 0.5 * size(rng);
    }
    scene.push_back(o);
  }
  return scene;
}

TEST(ColumnReuse, ScanEqualsEveryRayCastOnItsOwnOnGeneratedScenes) {
  std::mt19937_64 rng(20261215);
  std::uniform_real_distribution<double> unit(-1, 1);
  SensorConfig cfg;
  cfg.range = 15;
  cfg.azimuth_rays = 72;
  cfg.elevation_rays = 7;
  cfg.elevation_spread_deg = 90;
  const RangeSensor sensor(cfg);
  int compared = 0, returns = 0, derived_from_over_or_under = 0;
  for (int scene = 0; scene < 30; ++scene) {
    const std::vector<ObstacleSpec> obstacles = random_scene(rng);
    CollisionWorld world(obstacles, 1, 0.5, 0.0);
    for (int pose = 0; pose < 10; ++pose) {
      const Vec3 p(8 * unit(rng), 8 * unit(rng), 12 * unit(rng));
      const double psi = 3.2 * unit(rng);
      const std::vector<Vec3> uav{p};
      world.sync(0.0, uav);
      std::vector<int> candidates, struck;
      SensorReading reading;
      sensor.scan_labelled(world, p, psi, 0.0, {}, candidates, reading, &struck);
      std::vector<int> all;
      world.obstacles_near(p, cfg.range, all);
      for (std::size_t r = 0; r < sensor.fan().size(); ++r) {
        const Vec3 dir = sensor.fan().direction(r, psi);
        const RayHit hit = world.cast_ray(p, p + cfg.range * dir, all);
        ++compared;
        if (!hit.hit) {
          EXPECT_FALSE(std::isfinite(reading.ranges[r])) << "scene " << scene << " pose " << pose << " ray " << r;
          continue;
        }
        ASSERT_TRUE(std::isfinite(reading.ranges[r])) << "scene " << scene << " pose " << pose << " ray " << r;
        EXPECT_NEAR(reading.ranges[r], hit.distance, 1e-9) << "scene " << scene << " pose " << pose << " ray " << r;
        EXPECT_EQ(struck[r], hit.obstacle) << "scene " << scene << " pose " << pose << " ray " << r;
        ++returns;
        const ObstacleSpec& o = obstacles[static_cast<std::size_t>(hit.obstacle)];
        const double half = o.half_extents().z();
        if (o.shape != ShapeType::sphere && std::fabs(hit.point.z() - o.center.z()) > half - 1e-6)
          ++derived_from_over_or_under;  // a top or bottom: the fallback cast
      }
    }
  }
  // The scenes exercise what the reuse must get right, not only the easy case.
  EXPECT_GT(returns, compared / 20);
  EXPECT_GT(derived_from_over_or_under, 50);
}

}  // namespace
}  // namespace starling
