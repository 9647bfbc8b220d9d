// The circle fit's own centre covariance, and the tracker that weighs fitted
// centres by it (`sensor.track_fit_covariance`, docs/MODEL.md, Tracking).

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <vector>

#include "starling/common/rng.hpp"
#include "starling/sensing/circle_estimate.hpp"
#include "support/sensing_rig.hpp"
#include "support/test_support.hpp"

namespace starling {
namespace {

/// n points on the circle (centre, r), at bearings spread evenly over
/// [-half, half] about the direction from the circle to the origin, each
/// moved along its radius by sigma times the draw of (trial, k).
std::vector<Vec2> arc_hits(const Vec2& centre, double r, double half, int n, double sigma, std::uint64_t trial) {
  const CounterRng noise(7, 0, trial, 0);
  const double toward = std::atan2(-centre.y(), -centre.x());
  std::vector<Vec2> pts;
  for (int k = 0; k < n; ++k) {
    const double a = toward - half + 2.0 * half * k / (n - 1);
    pts.push_back(centre + (r + sigma * noise.normal(static_cast<std::uint64_t>(k))) * Vec2(std::cos(a), std::sin(a)));
  }
  return pts;
}

TEST(CircleFit, CentreSpreadIsTwoOverNForHitsAllRound) {
  // Hits evenly all round: the centre's variance per axis is 2 sigma^2 / n.
  const int n = 12;
  std::vector<Vec2> pts;
  for (int k = 0; k < n; ++k) pts.push_back(Vec2(3, 4) + 5.0 * Vec2(std::cos(2 * kPi * k / n), std::sin(2 * kPi * k / n)));
  const CircleEstimate e = estimate_circle(pts, Vec2(50, 0), 0.1, 0.01, true);
  ASSERT_TRUE(e.fitted);
  EXPECT_NEAR(e.center_spread(0, 0), 2.0 / n, 1e-9);
  EXPECT_NEAR(e.center_spread(1, 1), 2.0 / n, 1e-9);
  EXPECT_NEAR(e.center_spread(0, 1), 0.0, 1e-9);
  // Not asked for, it is not computed (a solve per fit that only a tracker under range noise reads).
  EXPECT_EQ(estimate_circle(pts, Vec2(50, 0), 0.1, 0.01).center_spread, Eigen::Matrix2d::Zero());
}

TEST(CircleFit, CentreSpreadMatchesTheScatterOfNoisyFits) {
  // Five hits on an 80-deg arc of a 10-m circle, as a UAV 5 m off its surface
  // sees it: the fitted centre scatters most along the bearing, and as the
  // spread of the exact fit predicts.
  const Vec2 centre(15, 0);
  const double r = 10, half = 40.0 * kPi / 180.0, sigma = 0.03;
  const CircleEstimate exact = estimate_circle(arc_hits(centre, r, half, 5, 0.0, 0), Vec2::Zero(), 0.17, 1.0, true);
  ASSERT_TRUE(exact.fitted);
  const int trials = 4000;
  Eigen::Matrix2d scatter = Eigen::Matrix2d::Zero();
  for (int t = 0; t < trials; ++t) {
    const CircleEstimate e = estimate_circle(arc_hits(centre, r, half, 5, sigma, static_cast<std::uint64_t>(t + 1)),
                                             Vec2::Zero(), 0.17, 1.0, true);
    ASSERT_TRUE(e.fitted);
    const Vec2 d = e.center - centre;
    scatter += d * d.transpose() / trials;
  }
  const Eigen::Matrix2d predicted = sigma * sigma * exact.center_spread;
  EXPECT_NEAR(scatter(0, 0), predicted(0, 0), 0.1 * predicted(0, 0));  // along the bearing
  EXPECT_NEAR(scatter(1, 1), predicted(1, 1), 0.1 * predicted(1, 1));  // across it
  EXPECT_GT(predicted(0, 0), 4.0 * predicted(1, 1));
  EXPECT_GT(std::sqrt(predicted(0, 0)), 3.0 * sigma);  // a fixed sigma of the range noise understates it
}

TEST(CircleFit, AnExtentCircleHasNoCentreSpread) {
  const CircleEstimate e = estimate_circle(std::vector<Vec2>{{10, -0.5}, {10, 0.5}}, Vec2::Zero(), 0.17, 0.05, true);
  ASSERT_FALSE(e.fitted);
  EXPECT_EQ(e.center_spread, Eigen::Matrix2d::Zero());
}

TEST(CircleFit, ThreeHitsAlwaysFitAFourthTestsRoundness) {
  // A box corner toward the viewpoint: three hits on two faces lie on some
  // circle exactly, so they pass any tolerance; with fit_min_hits 4 they get
  // an extent circle instead, while four hits on a real circle still fit.
  const std::vector<Vec2> corner{{10, -2}, {9, 0}, {10, 2}};
  EXPECT_TRUE(estimate_circle(corner, Vec2::Zero(), 0.17, 0.05).fitted);
  EXPECT_FALSE(estimate_circle(corner, Vec2::Zero(), 0.17, 0.05, false, 4).fitted);
  const std::vector<Vec2> arc = arc_hits(Vec2(15, 0), 5, 0.8, 4, 0.0, 0);
  const CircleEstimate e = estimate_circle(arc, Vec2::Zero(), 0.17, 0.05, false, 4);
  ASSERT_TRUE(e.fitted);
  EXPECT_NEAR((e.center - Vec2(15, 0)).norm(), 0.0, 1e-9);
  EXPECT_NEAR(e.radius, 5.0, 1e-9);
}

/// The track of a cylinder crossing in front of a UAV at 5 m/s, after 20 readings.
std::vector<ObstacleEstimate> crossing_track(const SensorConfig& cfg) {
  ObstacleSpec o = test::tall_cylinder(12, -2, 4);
  o.motion.type = MotionType::constant_velocity;
  o.motion.velocity = {0, 5, 0};
  test::SensingRig rig({o}, cfg);
  std::vector<ObstacleEstimate> est;
  for (int k = 0; k < 20; ++k) est = rig.sense(Vec3(0, 0, 0), 0.0, 0.025 * k, static_cast<std::uint64_t>(k));
  return est;
}

TEST(TrackFitCovariance, AHitSigmaFloorActsOnlyWhereItExceedsTheRangeNoise) {
  SensorConfig exact, floored;
  floored.track_fit_hit_sigma = 0.05;
  const auto a = crossing_track(exact), b = crossing_track(floored);
  ASSERT_EQ(a.size(), 1u);
  ASSERT_EQ(b.size(), 1u);
  EXPECT_NE(a[0].velocity, b[0].velocity);  // exact hits: the floor weighs the fits
  SensorConfig noisy = exact;
  noisy.range_noise = 0.08;
  SensorConfig noisy_floored = noisy;
  noisy_floored.track_fit_hit_sigma = 0.05;  // below the noise: the same filter, to the bit
  const auto c = crossing_track(noisy), d = crossing_track(noisy_floored);
  ASSERT_EQ(c.size(), 1u);
  ASSERT_EQ(d.size(), 1u);
  EXPECT_EQ(c[0].center, d[0].center);
  EXPECT_EQ(c[0].velocity, d[0].velocity);
}

/// RMS of the reported speed of a static cylinder seen at the edge of the
/// range through range noise, over readings 10-200.
double rms_speed_of_a_static_cylinder(bool fit_covariance) {
  SensorConfig cfg;
  cfg.range_noise = 0.03;  // the realistic preset's
  cfg.track_fit_covariance = fit_covariance;
  test::SensingRig rig({test::tall_cylinder(0, 0, 10)}, cfg);
  const Vec3 p(23.5, 0, 20);  // 13.5 m off the surface: a few hits on a short arc
  double sum = 0.0;
  int n = 0;
  for (int k = 0; k < 200; ++k) {
    const auto& est = rig.sense(p, kPi, 0.025 * k, static_cast<std::uint64_t>(k));
    if (k < 10 || est.size() != 1) continue;
    sum += est[0].velocity.squaredNorm();
    ++n;
  }
  EXPECT_GT(n, 150);
  return std::sqrt(sum / n);
}

TEST(TrackFitCovariance, ANoisyStaticCylinderAtTheEdgeOfTheRangeReadsSlower) {
  const double fixed = rms_speed_of_a_static_cylinder(false);
  const double weighed = rms_speed_of_a_static_cylinder(true);
  EXPECT_LT(weighed, 0.25 * fixed) << "fixed sigma " << fixed << " m/s, fit covariance " << weighed << " m/s";
}

TEST(TrackFitCovariance, WithoutRangeNoiseTheTrackIsTheSame) {
  // The fit covariance scales with the range variance: with exact ranges the
  // filter is the fixed-sigma one, to the bit.
  auto track = [](bool fit_covariance) {
    SensorConfig cfg;
    cfg.track_fit_covariance = fit_covariance;
    return crossing_track(cfg);
  };
  const auto a = track(false), b = track(true);
  ASSERT_EQ(a.size(), 1u);
  ASSERT_EQ(b.size(), 1u);
  EXPECT_EQ(a[0].center, b[0].center);
  EXPECT_EQ(a[0].velocity, b[0].velocity);
}

}  // namespace
}  // namespace starling
