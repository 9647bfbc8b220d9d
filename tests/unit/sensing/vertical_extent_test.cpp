// The vertical extent of ray-cast estimates (docs/MODEL.md, Sensing,
// "Vertical extent"): an obstacle below the UAV is bounded above, one above
// it bounded below, one level with it stays a tall column; and on random
// obstacles the bounds of an obstacle's estimates always hold it whole. The oracle's extents
// are the true ones.

#include "starling/sensing/vertical_extent.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "starling/sensing/oracle_sensor.hpp"
#include "support/sensing_rig.hpp"
#include "support/test_support.hpp"

namespace starling {
namespace {

using test::box;

/// The estimates of `obstacle` after three readings from p (the track is then confirmed).
std::vector<ObstacleEstimate> sensed(const ObstacleSpec& obstacle, const Vec3& p) {
  test::SensingRig rig({obstacle}, SensorConfig{});
  for (int k = 0; k < 3; ++k) rig.sense(p, 0.0, 0.025 * k, static_cast<std::uint64_t>(k));
  return rig.estimates;
}

/// The lowest bottom and highest top of one obstacle's estimates: a rim hit
/// at grazing incidence can make a track of its own, bounded by its own rays.
VerticalExtent span_of(const std::vector<ObstacleEstimate>& estimates) {
  VerticalExtent x{std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity()};
  for (const ObstacleEstimate& e : estimates) x = {std::min(x.bottom, e.bottom), std::max(x.top, e.top)};
  return x;
}

TEST(VerticalExtent, ATallCylinderIsOpenAboveAndBelow) {
  const auto e = sensed(test::tall_cylinder(10, 0, 3), {0, 0, 20});
  ASSERT_EQ(e.size(), 1u);
  EXPECT_EQ(e[0].bottom, -std::numeric_limits<double>::infinity());
  EXPECT_EQ(e[0].top, std::numeric_limits<double>::infinity());
}

TEST(VerticalExtent, ABoxLevelWithTheUavStaysATallColumn) {
  const auto e = sensed(box({10, 0, 20}, {4, 4, 4}), {0, 0, 20});
  ASSERT_EQ(e.size(), 1u);
  EXPECT_EQ(e[0].bottom, -std::numeric_limits<double>::infinity());
  EXPECT_EQ(e[0].top, std::numeric_limits<double>::infinity());
}

TEST(VerticalExtent, ABoxBelowIsBoundedAboveBetweenItsTopAndTheUav) {
  // Top 4 m below the UAV, the near face 6 m away.
  const VerticalExtent e = span_of(sensed(box({10, 0, 12}, {8, 8, 8}), {0, 0, 20}));
  EXPECT_GE(e.top, 16.0);
  EXPECT_LE(e.top, 20.0);
  EXPECT_LE(e.bottom, 8.0);
}

TEST(VerticalExtent, ABoxAboveIsBoundedBelowBetweenTheUavAndItsBottom) {
  // Bottom 3 m above the UAV: the UAV sees it with its upper rings only.
  const auto estimates = sensed(box({10, 0, 27}, {8, 8, 8}), {0, 0, 20});
  ASSERT_FALSE(estimates.empty());
  const VerticalExtent e = span_of(estimates);
  EXPECT_GE(e.bottom, 20.0);
  EXPECT_LE(e.bottom, 23.0);
  EXPECT_GE(e.top, 31.0);
}

TEST(VerticalExtent, BoundsHoldRandomObstaclesWhole) {
  // Boxes, capped cylinders and spheres of random sizes, above, level with
  // and below the UAV, wholly within the fan's horizontal reach (a top
  // beyond the rays' range is not bounded). The bounds may be loose, never
  // short: the column planes sample a round top or bottom 10 deg apart,
  // hence the 0.1 m.
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const auto draw = [&](double lo, double hi) { return lo + (hi - lo) * unit(rng); };
  const Vec3 uav(0, 0, 50);
  const double reach = SensorConfig{}.range * std::cos(kPi / 6);  // the outermost ring's horizontal reach
  int seen = 0, below = 0, below_topped = 0, above = 0, above_bottomed = 0;
  for (int k = 0; k < 150; ++k) {
    ObstacleSpec o;
    const int kind = k % 3;
    const double dz = draw(-14, 14);
    double half_width = 0;
    if (kind == 0) {
      o = box({0, 0, uav.z() + dz}, {draw(2, 10), draw(2, 10), draw(2, 16)});
      half_width = 0.5 * std::hypot(o.size.x(), o.size.y());
    } else if (kind == 1) {
      o.shape = ShapeType::cylinder;
      o.radius = draw(1, 5);
      const double h = draw(2, 16);
      o.z_min = uav.z() + dz - 0.5 * h, o.z_max = uav.z() + dz + 0.5 * h;
      o.center = {0, 0, uav.z() + dz};
      half_width = o.radius;
    } else {
      o.shape = ShapeType::sphere;
      o.radius = draw(1, 5);
      o.center = {0, 0, uav.z() + dz};
      half_width = o.radius;
    }
    const double bearing = draw(-kPi, kPi);
    const double near = draw(1.5, reach - 2 * half_width);
    if (near <= 1.5) continue;
    const double d = near + half_width;
    o.center.x() = d * std::cos(bearing), o.center.y() = d * std::sin(bearing);
    const VerticalExtent truth = o.vertical_extent_about(o.center);
    const auto estimates = sensed(o, uav);
    if (estimates.empty()) continue;
    ++seen;
    const VerticalExtent e = span_of(estimates);
    EXPECT_GE(e.top, truth.top - 0.1) << "obstacle " << k << " top " << truth.top;
    EXPECT_LE(e.bottom, truth.bottom + 0.1) << "obstacle " << k << " bottom " << truth.bottom;
    if (truth.top < uav.z()) ++below, below_topped += std::isfinite(e.top);
    if (truth.bottom > uav.z()) ++above, above_bottomed += std::isfinite(e.bottom);
  }
  EXPECT_GT(seen, 75);
  // Useful as well as safe: most obstacles wholly below (above) the UAV get a top (bottom).
  EXPECT_GT(below_topped, 0.8 * below) << below_topped << " of " << below;
  EXPECT_GT(above_bottomed, 0.8 * above) << above_bottomed << " of " << above;
}

TEST(VerticalExtent, TheOracleGivesTheTrueSpanAndTheWidestCircleAboveOrBelow) {
  ObstacleSpec sphere;
  sphere.shape = ShapeType::sphere;
  sphere.center = {10, 0, 10};
  sphere.radius = 4;
  const std::vector<ObstacleSpec> obstacles{sphere};
  std::vector<ObstacleEstimate> out;
  oracle_estimates(obstacles, 0.0, {0, 0, 10}, 15.0, out);  // level with the centre
  ASSERT_EQ(out.size(), 1u);
  EXPECT_DOUBLE_EQ(out[0].bottom, 6.0);
  EXPECT_DOUBLE_EQ(out[0].top, 14.0);
  EXPECT_DOUBLE_EQ(out[0].radius, 4.0);
  oracle_estimates(obstacles, 0.0, {0, 0, 20}, 15.0, out);  // 6 m above its top
  ASSERT_EQ(out.size(), 1u);
  EXPECT_DOUBLE_EQ(out[0].radius, 4.0);
  EXPECT_DOUBLE_EQ(out[0].top, 14.0);
}

}  // namespace
}  // namespace starling
