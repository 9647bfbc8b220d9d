// The trackers' manoeuvre restart (`sensor.track_manoeuvre_sigma`, docs/MODEL.md,
// Sensing, "Tracking"): a fitted centre or a face offset too far from its
// prediction restarts the filter there, so a reversal is followed within a
// few readings, while a centre that jumps once is not read as motion and a
// noisy static obstacle does not restart more often than the gate allows.

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "starling/sensing/tracker.hpp"
#include "support/sensing_rig.hpp"
#include "support/test_support.hpp"

namespace starling {
namespace {

SensorConfig with_gate(double sigma) {
  SensorConfig cfg;
  cfg.track_manoeuvre_sigma = sigma;
  return cfg;
}

/// |reported vy - truth| at each of readings 41..45 of a cylinder that
/// reverses from +15 to -15 m/s at reading 40 (t = 1 s).
std::vector<double> velocity_errors_after_a_reversal(const SensorConfig& cfg, std::int64_t* manoeuvres) {
  ObstacleSpec o = test::tall_cylinder(12, -7.5, 4);
  o.motion.type = MotionType::back_and_forth;
  o.motion.to = {12, 7.5, 175};
  o.motion.speed = 15;
  test::SensingRig rig({o}, cfg);
  std::vector<double> errors;
  for (int k = 0; k <= 45; ++k) {
    const auto& est = rig.sense(Vec3(0, 0, 0), 0.0, 0.025 * k, static_cast<std::uint64_t>(k));
    if (k < 41) continue;
    EXPECT_EQ(est.size(), 1u);
    if (est.size() == 1) errors.push_back(std::fabs(est[0].velocity.y() + 15.0));
  }
  *manoeuvres = rig.perception.counts().manoeuvres;
  return errors;
}

TEST(TrackManoeuvre, AReversalIsFollowedWithinATenthOfASecond) {
  std::int64_t restarts = 0, without = 0;
  const auto gated = velocity_errors_after_a_reversal(with_gate(4), &restarts);
  const auto plain = velocity_errors_after_a_reversal(with_gate(0), &without);
  ASSERT_EQ(gated.size(), 5u);
  ASSERT_EQ(plain.size(), 5u);
  // Reading 41 lies beyond the gate and restarts the filter, 42 measures the
  // new velocity (to about 1 m/s), and from 44 it is within 1 m/s.
  EXPECT_LT(gated[3], 1.0) << "reading 44";
  EXPECT_LT(gated[4], 1.0) << "reading 45";
  EXPECT_EQ(restarts, 1);
  // The constant-velocity filter alone is still far off (it takes ~0.5 s).
  EXPECT_GT(plain[3], 5.0) << "reading 44 without the gate";
  EXPECT_EQ(without, 0);
}

TEST(TrackManoeuvre, AFaceThatReversesIsFollowedWithinAFifthOfASecond) {
  // A wall whose face closes at 15 m/s and backs off at 15 m/s from t = 0.5 s,
  // seen by a UAV flying along it. A face offset is looser than a fitted
  // centre (its sigma has 0.1 m of slack): a change of 30 m/s stands out at
  // once, one of 16 m/s is left to the filter (not tested here).
  auto normal_velocity_error = [](double sigma) {
    ObstacleSpec wall = test::box({0, 13, 0}, {200, 2, 400});
    wall.motion.type = MotionType::back_and_forth;
    wall.motion.to = {0, 5.5, 0};
    wall.motion.speed = 15;
    test::SensingRig rig({wall}, with_gate(sigma));
    std::vector<ObstacleEstimate> est;
    for (int k = 0; k <= 28; ++k) est = rig.sense(Vec3(-20 + 10 * 0.025 * k, 0, 20), 0.0, 0.025 * k, static_cast<std::uint64_t>(k));
    EXPECT_GE(est.size(), 3u);
    double worst = 0.0;
    for (const ObstacleEstimate& e : est) worst = std::max(worst, std::fabs(e.velocity.y() - 15.0));
    return worst;
  };
  const double gated = normal_velocity_error(4), plain = normal_velocity_error(0);
  EXPECT_LT(gated, 1.0) << "0.2 s after the reversal";
  EXPECT_GT(plain, 4.0) << "0.2 s after the reversal, without the gate";
}

/// A tracker fed one fitted circle per 25 ms: a static circle at (10, 0)
/// whose centre jumps by 1 m at reading 20 and stays there.
Vec2 velocity_after_a_jump(double sigma) {
  TrackerParams p;
  p.manoeuvre_sigma = sigma;
  Tracker tracker(p);
  std::vector<ObstacleEstimate> out;
  for (int k = 0; k < 40; ++k) {
    ClusterMeasurement m;
    m.circle.fitted = true;
    m.circle.center = Vec2(k < 20 ? 10.0 : 11.0, 0.0);
    m.circle.radius = 3.0;
    m.hits = 8;
    const double t = 0.025 * k;
    tracker.update({t, Vec2::Zero(), 0.0, 15.0, kPi}, std::span<const ClusterMeasurement>(&m, 1));
  }
  tracker.reported_at(1.0, out);
  EXPECT_EQ(out.size(), 1u);
  return out.empty() ? Vec2::Zero() : out[0].velocity;
}

TEST(TrackManoeuvre, ACentreThatJumpsOnceIsNotReadAsMotion) {
  // The restart moves the position, not the velocity: 20 readings after the
  // jump the track is at rest again, where the plain filter still drifts.
  const Vec2 gated = velocity_after_a_jump(4);
  const Vec2 plain = velocity_after_a_jump(0);
  EXPECT_LT(gated.norm(), 0.1);
  EXPECT_GT(plain.norm(), 3.0 * gated.norm());
}

TEST(TrackManoeuvre, ANoisyStaticCylinderAtTheEdgeOfTheRangeRarelyRestarts) {
  // Under the realistic preset's 3 cm of noise, 13.5 m from a 10-m cylinder
  // (a few hits on a short arc), the fit covariance makes the innovations of
  // a static cylinder about unit-normal: beyond 4 sigma is rare. Each restart
  // re-learns the velocity from a few noisy fits, so the reported speed is
  // noisier than without the gate (measured: 3.1 against 1.0 m/s RMS; the
  // fixed-sigma filter read 12.5): the price of following reversals at once.
  auto rms_speed = [](double sigma, std::int64_t* restarts, int* fits) {
    SensorConfig cfg = with_gate(sigma);
    cfg.range_noise = 0.03;
    test::SensingRig rig({test::tall_cylinder(0, 0, 10)}, cfg);
    double sum = 0.0;
    int n = 0;
    for (int k = 0; k < 400; ++k) {
      const auto& est = rig.sense(Vec3(23.5, 0, 20), kPi, 0.025 * k, static_cast<std::uint64_t>(k));
      if (k < 10 || est.size() != 1) continue;
      sum += est[0].velocity.squaredNorm();
      ++n;
    }
    *restarts = rig.perception.counts().manoeuvres;
    *fits = n;
    return std::sqrt(sum / n);
  };
  std::int64_t restarts = 0, none = 0;
  int fits = 0, plain_fits = 0;
  const double gated = rms_speed(4, &restarts, &fits);
  const double plain = rms_speed(0, &none, &plain_fits);
  ASSERT_GT(fits, 300);
  EXPECT_LE(restarts, fits / 40) << "at most 2.5 % of the readings";
  EXPECT_EQ(none, 0);
  EXPECT_LT(gated, 4.0) << "gated " << gated << " m/s, plain " << plain << " m/s";
}

}  // namespace
}  // namespace starling
