// Perception from ranges alone: circle estimates, segmentation, and the
// tracker's association, confirmation, deletion and velocity.

#include "starling/sensing/perception.hpp"
#include "starling/sensing/wall_chain.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <optional>

#include "support/sensing_rig.hpp"
#include "support/test_support.hpp"

namespace starling {
namespace {

ObstacleSpec moving_cylinder(double x, double y, double r, double vx, double vy) {
  ObstacleSpec o = test::tall_cylinder(x, y, r);
  o.motion.type = MotionType::constant_velocity;
  o.motion.velocity = {vx, vy, 0};
  return o;
}

/// m, from p to the nearest point of an estimate's circle (negative inside).
double gap_to(const ObstacleEstimate& e) { return e.distance - e.radius; }

TEST(Perception, CircleFitRecoversACylinderFromItsHits) {
  const Vec2 centre(9, -7);
  test::SensingRig rig({test::tall_cylinder(centre.x(), centre.y(), 6)}, SensorConfig{});  // the default 36 x 5 fan
  const Vec3 p(0, 0, 20);
  rig.sense(p, 0.3, 0.0, 0);
  const auto& est = rig.sense(p, 0.3, 0.025, 1);  // confirmed on the second reading (M = 2)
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
  const CircleEstimate e = estimate_circle(pts, Vec2::Zero(), spacing, 0.05);
  EXPECT_FALSE(e.fitted);
  EXPECT_NEAR(e.center.y(), 0.0, 1e-9);
  // With the extent equal to the tangent half-angle and rho on the central ray, US = rho / (1 - sin delta).
  EXPECT_NEAR(e.center.x(), (c - r) / (1 - r / c), 0.2);
}

TEST(Perception, OneReadingIsNotEnoughToReportATrack) {
  SensorConfig cfg;
  cfg.confirm_hits = 2;
  cfg.confirm_window = 3;
  test::SensingRig rig({test::tall_cylinder(10, 0, 3)}, cfg);
  EXPECT_TRUE(rig.sense({0, 0, 0}, 0.0, 0.0, 0).empty());
  EXPECT_EQ(rig.sense({0, 0, 0}, 0.0, 0.025, 1).size(), 1u);
  EXPECT_EQ(rig.perception.counts().confirmed, 1);
}

TEST(Perception, AStaticCylinderIsEstimatedFromFifteenTenAndFiveMetres) {
  // Bounds (docs/MODEL.md, Sensing): the nearest surface within 0.25 m at
  // 14.5 m, within 5 cm at 10 and 5 m; the centre within 1 m and 5 cm.
  struct Case {
    double surface, gap_tol, centre_tol;
  };
  for (const Case& c : {Case{14.5, 0.25, 1.0}, Case{10.0, 0.05, 0.05}, Case{5.0, 0.05, 0.05}}) {
    const double radius = 4.0;
    for (double bearing : {0.1, 1.3, 2.9, 4.4}) {
      test::SensingRig rig({test::tall_cylinder(0, 0, radius)}, SensorConfig{});
      const Vec3 p((radius + c.surface) * std::cos(bearing), (radius + c.surface) * std::sin(bearing), 20.0);
      std::vector<ObstacleEstimate> est;
      for (int k = 0; k < 4; ++k) est = rig.sense(p, bearing + 2.0, 0.025 * k, static_cast<std::uint64_t>(k));
      ASSERT_EQ(est.size(), 1u) << "surface " << c.surface << " bearing " << bearing;
      EXPECT_NEAR(gap_to(est[0]), c.surface, c.gap_tol) << "surface " << c.surface << " bearing " << bearing;
      EXPECT_LT(est[0].center.norm(), c.centre_tol) << "surface " << c.surface << " bearing " << bearing;
      EXPECT_LT(est[0].velocity.norm(), 0.1);
    }
  }
}

TEST(Perception, VelocityOfAMovingCylinderIsTracked) {
  test::SensingRig rig({moving_cylinder(12, -2, 4, 0, 5)}, SensorConfig{});
  const Vec3 p(0, 0, 0);
  std::vector<ObstacleEstimate> est;
  for (int k = 0; k < 20; ++k) est = rig.sense(p, 0.0, 0.025 * k, static_cast<std::uint64_t>(k));
  ASSERT_EQ(est.size(), 1u);
  EXPECT_NEAR(est[0].velocity.x(), 0.0, 0.2);
  EXPECT_NEAR(est[0].velocity.y(), 5.0, 0.2);
  EXPECT_NEAR(est[0].center.y(), -2 + 5 * 0.475, 0.05);
}

TEST(Perception, AnObstacleThatReversesIsTrackedAgainWithinHalfASecond) {
  // back_and_forth at 15 m/s: the velocity flips from +15 to -15 m/s at 1 s.
  ObstacleSpec o = test::tall_cylinder(12, -7.5, 4);
  o.motion.type = MotionType::back_and_forth;
  o.motion.to = {12, 7.5, 175};
  o.motion.speed = 15;
  test::SensingRig rig({o}, SensorConfig{});
  const Vec3 p(0, 0, 0);
  for (int k = 0; k < 80; ++k) {  // readings every 25 ms; the reversal at reading 40
    const double t = 0.025 * k;
    const auto& est = rig.sense(p, 0.0, t, static_cast<std::uint64_t>(k));
    if (k < 20 || (k >= 40 && k < 60)) continue;
    ASSERT_EQ(est.size(), 1u) << "t = " << t;
    const double truth = k < 40 ? 15.0 : -15.0;
    EXPECT_NEAR(est[0].velocity.y(), truth, 1.0) << "t = " << t;
    EXPECT_NEAR(est[0].velocity.x(), 0.0, 1.0) << "t = " << t;
  }
}

TEST(Perception, AStaticObstacleComingIntoViewDoesNotAppearToMove) {
  // The UAV closes on a static cylinder from beyond range: the first readings
  // have one or two hits (angular-extent centres, metres off), later ones are
  // fitted. Differencing across the two kinds once gave 85 m/s here.
  test::SensingRig rig({test::tall_cylinder(0, 0, 10)}, SensorConfig{});
  int fitted_readings = 0;
  for (int k = 0; k < 60; ++k) {
    const double t = 0.025 * k;
    const auto& est = rig.sense(Vec3(-25.5 + 8.0 * t, 3.0 + 6.0 * t, 20), 0.6, t, static_cast<std::uint64_t>(k));
    if (est.empty()) continue;
    ASSERT_EQ(est.size(), 1u) << "t = " << t;
    fitted_readings += est[0].hits >= 3;
    EXPECT_LT(est[0].velocity.norm(), 0.5) << "t = " << t << ", hits " << est[0].hits;
  }
  EXPECT_GT(fitted_readings, 10);
}

TEST(Perception, TwoCylindersCrossingEachOthersPathKeepTheirTracks) {
  // Paths cross at (10, 0), 8 m ahead of the UAV, 2 s apart: A heading
  // north-east, B south-east. Apart, they stay wider than the segmentation gap.
  const double speed = 5.0, r = 1.0;
  const Vec2 cross(10, 0), da = Vec2(1, 1).normalized(), db = Vec2(1, -1).normalized();
  const Vec2 a0 = cross - da * speed * 1.0, b0 = cross - db * speed * 3.0;
  test::SensingRig rig({moving_cylinder(a0.x(), a0.y(), r, speed * da.x(), speed * da.y()),
                        moving_cylinder(b0.x(), b0.y(), r, speed * db.x(), speed * db.y())},
                       SensorConfig{});
  const Vec3 p(10, -8, 0);
  auto in_view = [&](const Vec2& c) { return (c - horizontal(p)).norm() - r < 14.0; };
  int id_a = -1, id_b = -1, checked = 0;
  for (int k = 0; k <= 160; ++k) {
    const double t = 0.025 * k;
    const Vec2 a = a0 + da * speed * t, b = b0 + db * speed * t;
    const auto& est = rig.sense(p, kPi / 2, t, static_cast<std::uint64_t>(k));
    if (k < 4 || !in_view(a) || !in_view(b)) continue;
    ASSERT_EQ(est.size(), 2u) << "t = " << t;
    // Each estimate is near its own cylinder (one or two hits at 12 m put an
    // extent centre up to 2 m off), under the same id throughout.
    const auto& ea = (est[0].center - a).norm() < (est[1].center - a).norm() ? est[0] : est[1];
    const auto& eb = &ea == &est[0] ? est[1] : est[0];
    EXPECT_LT((ea.center - a).norm(), 2.5) << "t = " << t;
    EXPECT_LT((eb.center - b).norm(), 2.5) << "t = " << t;
    if (id_a < 0) {
      id_a = ea.track_id;
      id_b = eb.track_id;
    }
    EXPECT_EQ(ea.track_id, id_a) << "t = " << t;
    EXPECT_EQ(eb.track_id, id_b) << "t = " << t;
    ++checked;
  }
  EXPECT_NE(id_a, id_b);
  EXPECT_GT(checked, 40);
}

TEST(Perception, TouchingCylindersMergeIntoOneConservativeEstimate) {
  // Documented (docs/MODEL.md, Sensing): closer than the segmentation gap,
  // two obstacles are one cluster; its circle is anchored at the nearest hit
  // and spans both, so the controllers see one larger obstacle.
  const double r = 3.0;
  // They touch at a bearing between two rays, so no ray slips between them.
  test::SensingRig rig({test::tall_cylinder(10, -2.5, r), test::tall_cylinder(10, 3.55, r)}, SensorConfig{});
  const Vec3 p(0, 0, 0);
  rig.sense(p, 0.0, 0.0, 0);
  const auto& est = rig.sense(p, 0.0, 0.025, 1);
  ASSERT_EQ(est.size(), 1u);
  const double true_gap = std::hypot(10.0, 2.5) - r;
  EXPECT_LE(gap_to(est[0]), true_gap + 0.25);  // the nearest hit, a ray's width from the nearest point
  EXPECT_GT(gap_to(est[0]), true_gap - 1.0);
  // Its angular extent covers both cylinders' centres.
  const double half = std::asin(std::min(1.0, est[0].radius / est[0].distance));
  for (double y : {-2.5, 3.55}) EXPECT_LE(std::fabs(wrap_angle(std::atan2(y, 10.0) - est[0].bearing)), half);
}

TEST(Perception, CylindersApartBeyondTheGapAreTwoTracks) {
  test::SensingRig rig({test::tall_cylinder(10, -5, 2), test::tall_cylinder(10, 5, 2)}, SensorConfig{});
  rig.sense({0, 0, 0}, 0.0, 0.0, 0);
  EXPECT_EQ(rig.sense({0, 0, 0}, 0.0, 0.025, 1).size(), 2u);
}

TEST(Perception, ALongWallIsAChainOfSmallCirclesOnItsFace) {
  // A box wall 200 m long, 6 m to the side of a UAV flying along it: the hits
  // are collinear, so no circle fits and the extent circle would be huge; the
  // wall becomes a chain of small circles centred on its face (y = 6) that
  // contain the hits: the nearest is between 6 m and two link radii nearer.
  test::SensingRig rig({test::box({0, 7, 0}, {200, 2, 400})}, SensorConfig{});
  for (int k = 0; k < 40; ++k) {
    const double t = 0.025 * k;
    const Vec3 p(-20 + 10 * t, 0, 20);
    const auto& est = rig.sense(p, 0.0, t, static_cast<std::uint64_t>(k));
    if (k < 1) continue;
    ASSERT_GE(est.size(), 3u) << "t = " << t;
    double nearest = 1e9;
    for (const ObstacleEstimate& e : est) {
      nearest = std::min(nearest, gap_to(e));
      EXPECT_NEAR(e.center.y(), 6.0, 0.05) << "t = " << t;
      EXPECT_LE(e.radius, 2.0 * kChainLinkRadius + 0.05) << "t = " << t;
      EXPECT_LT(e.velocity.norm(), 1e-9) << "a static wall reads static as the UAV flies along it, t = " << t;
    }
    EXPECT_LE(nearest, 6.0 + 0.05) << "t = " << t;
    EXPECT_GE(nearest, 6.0 - 2.0 * kChainLinkRadius - 0.05) << "t = " << t;
  }
}

/// Level-ring hits of the rig's last reading that lie outside every estimate's circle (by more than 5 cm).
int hits_outside_estimates(const test::SensingRig& rig, const std::vector<ObstacleEstimate>& est) {
  const RayFan& fan = rig.sensor.fan();
  const double cp = std::cos(rig.reading.heading), sp = std::sin(rig.reading.heading);
  int outside = 0;
  for (std::size_t r = 0; r < fan.size(); ++r) {
    if (!std::isfinite(rig.reading.ranges[r]) || fan.rays()[r].elevation != 0.0) continue;
    const Vec2 hit = horizontal(rig.reading.origin + rig.reading.ranges[r] * fan.direction(r, cp, sp));
    bool inside = false;
    for (const ObstacleEstimate& e : est) inside = inside || (hit - e.center).norm() <= e.radius + 0.05;
    outside += inside ? 0 : 1;
  }
  return outside;
}

TEST(Perception, WithChainsOfAnyShapeBothArmsOfANotchAreSeen) {
  // Two tall cylinders of radius 17 m overlapping ahead of the UAV: one
  // cluster, two arcs meeting in a notch 12 m ahead, their nearest points 8 m
  // away at +-37 deg. No circle fits, and the arcs are not a polyline. With
  // `chains: flat` the cluster is one extent circle anchored on one arm, and
  // the other arm lies outside it: a UAV turning along that "wall" flies into
  // it (generated scene_105). With `any` it is a chain of small circles that
  // holds every hit. `any` is the default: a scenario that sets nothing (the
  // third pass) sees both arms too.
  const std::vector<ObstacleSpec> notch = {test::tall_cylinder(20, 15, 17), test::tall_cylinder(20, -15, 17)};
  for (std::optional<ChainShapes> chains : {std::optional(ChainShapes::flat), std::optional(ChainShapes::any),
                                            std::optional<ChainShapes>()}) {
    SensorConfig config;
    if (chains) config.chains = *chains;
    test::SensingRig rig(notch, config);
    rig.sense({0, 0, 0}, 0.0, 0.0, 0);
    const auto& est = rig.sense({0, 0, 0}, 0.0, 0.025, 1);
    if (chains == ChainShapes::flat) {
      EXPECT_GT(hits_outside_estimates(rig, est), 0) << "flat: the far arm is outside the extent circle";
      continue;
    }
    EXPECT_EQ(hits_outside_estimates(rig, est), 0);
    double nearest = 1e9;
    for (const ObstacleEstimate& e : est) nearest = std::min(nearest, gap_to(e));
    EXPECT_LE(nearest, 8.0 + 0.05);
    EXPECT_GE(nearest, 8.0 - 2.0 * kChainLinkRadius - 0.05);
  }
}

TEST(Perception, AUavUnderABoxSeesItsUndersideOverhead) {
  // A 30 x 30 x 8 m box whose underside is 3 m above the UAV, which flies beneath it:
  // only the upper rings hit, all around, at one height. The estimate holds the UAV
  // horizontally, so its bottom is what keeps them apart (an extent circle was
  // kilometres wide, its near side metres beside the UAV).
  test::SensingRig rig({test::box({5, 0, 27}, {30, 30, 8})}, SensorConfig{});
  for (int k = 0; k < 20; ++k) {
    const double t = 0.025 * k;
    const auto& est = rig.sense(Vec3(-2 + 5 * t, 0, 20), 0.0, t, static_cast<std::uint64_t>(k));
    if (k < 2) continue;
    ASSERT_FALSE(est.empty()) << "t = " << t;
    for (const ObstacleEstimate& e : est) {
      EXPECT_LT(gap_to(e), 0.0) << "over the UAV, t = " << t;
      EXPECT_LE(e.radius, 15.0) << "no wider than the rays' reach, t = " << t;
      EXPECT_GE(e.bottom, 20.0) << "t = " << t;
      EXPECT_LE(e.bottom, 23.0) << "never above the underside, t = " << t;
    }
  }
}

TEST(Perception, ABoxAboveAWallsEdgeIsSeenApartFromTheWall) {
  // Generated scene_009 at t = 43.4 s: a UAV 5 m south of a building's face
  // (y = 116.8) and 2 m below a smaller box (bottom 132 m) that juts 10 m south of
  // that face, 0.5 m from it. The box's underside hits join the face's in one
  // cluster, whose shape comes from its level ring: without the overhang split
  // the box is nowhere among the estimates, and the UAV climbed into it.
  const std::vector<ObstacleSpec> scene = {test::box({239.84, 128.19, 133.61}, {29.02, 22.76, 29.82}),
                                           test::box({256.2, 111.59, 136.38}, {8.01, 10.06, 8.77})};
  const Vec3 uav(249.2, 112.0, 130.24);
  for (bool split : {false, true}) {
    SensorConfig config;
    config.split_overhangs = split;
    test::SensingRig rig(scene, config);
    rig.sense(uav, 44.0 * kPi / 180.0, 0.0, 0);
    const auto& est = rig.sense(uav, 44.0 * kPi / 180.0, 0.025, 1);
    int overhead = 0;  // estimates of the box: bounded below near its underside, over its footprint
    for (const ObstacleEstimate& e : est)
      if (e.bottom > 128.0 && e.bottom <= 132.0 + 0.05 && e.center.x() > 250.0 && e.center.y() < 117.0) ++overhead;
    if (split)
      EXPECT_GE(overhead, 1) << "the box is seen";
    else
      EXPECT_EQ(overhead, 0) << "the box is lost in the wall's cluster (the model without the split)";
  }
}

/// A wall 200 m long along x at y = 7 (face at y = 6) moving at (vx, vy), seen by a UAV
/// flying along it at 10 m/s from x = -20; the links reported after `seconds`.
std::vector<ObstacleEstimate> moving_wall_links(double vx, double vy, double seconds, const SensorConfig& cfg) {
  ObstacleSpec wall = test::box({0, 9, 0}, {200, 2, 400});
  wall.motion.type = MotionType::constant_velocity;
  wall.motion.velocity = {vx, vy, 0};
  test::SensingRig rig({wall}, cfg);
  std::vector<ObstacleEstimate> est;
  for (int k = 0; 0.025 * k <= seconds; ++k) {
    const double t = 0.025 * k;
    est = rig.sense(Vec3(-20 + 10 * t, 0, 20), 0.0, t, static_cast<std::uint64_t>(k));
  }
  return est;
}

TEST(Perception, AWallMovingTowardTheUavReadsItsVelocityAlongItsNormal) {
  // The face closes from 8 m at 4 m/s: 6 m away after 0.5 s.
  const auto est = moving_wall_links(0, -4, 0.5, SensorConfig{});
  ASSERT_GE(est.size(), 3u);
  for (const ObstacleEstimate& e : est) {
    EXPECT_NEAR(e.velocity.y(), -4.0, 0.2);
    EXPECT_NEAR(e.velocity.x(), 0.0, 0.05);
  }
}

TEST(Perception, AWallSlidingAlongItselfReadsNoNormalMotion) {
  // Motion along a flat face cannot be seen in its hits (the aperture
  // problem): nothing along the face is reported, and nothing across it.
  const auto est = moving_wall_links(6, 0, 0.5, SensorConfig{});
  ASSERT_GE(est.size(), 3u);
  for (const ObstacleEstimate& e : est) EXPECT_LT(e.velocity.norm(), 1e-6);
}

TEST(Perception, ANoisyStaticWallReadsNearlyStatic) {
  SensorConfig cfg;
  cfg.range_noise = 0.03;  // the realistic preset's
  const auto est = moving_wall_links(0, 0, 1.0, cfg);
  ASSERT_GE(est.size(), 3u);
  double mean = 0.0;
  for (const ObstacleEstimate& e : est) mean += e.velocity.norm() / static_cast<double>(est.size());
  EXPECT_LT(mean, 0.5);
}

TEST(Perception, GroundReturnsAreGroundNotObstacles) {
  // 5 m above the ground the fan's lower rings (down to -30 deg) hit it within
  // range; the UAV knows the ground's height, so no estimate comes of them.
  test::SensingRig rig({}, SensorConfig{}, 15.0);
  const Vec3 p(0, 0, 20);
  rig.sense(p, 0.0, 0.0, 0);
  const auto& est = rig.sense(p, 0.0, 0.025, 1);
  EXPECT_TRUE(est.empty());
  int ground_returns = 0;
  for (double r : rig.reading.ranges) ground_returns += std::isfinite(r);
  EXPECT_GT(ground_returns, 0);  // the rays did hit it
  // The same returns without the ground known would be an obstacle.
  Perception blind(SensorConfig{});
  blind.update(rig.sensor.fan(), rig.reading, rig.scratch);
  blind.update(rig.sensor.fan(), rig.reading, rig.scratch);
  std::vector<ObstacleEstimate> seen;
  blind.estimates_at(0.025, p, seen);
  EXPECT_FALSE(seen.empty());
}

TEST(Perception, AReportedTrackIsDroppedAfterKMissesInView) {
  SensorConfig cfg;
  cfg.delete_misses = 4;
  test::SensingRig rig({test::tall_cylinder(10, 0, 3)}, cfg);
  const Vec3 p(0, 0, 0);
  rig.sense(p, 0.0, 0.0, 0);
  ASSERT_EQ(rig.sense(p, 0.0, 0.025, 1).size(), 1u);
  // Readings with no return at all: the cylinder, still in view, is missed.
  SensorReading empty = rig.reading;
  std::fill(empty.ranges.begin(), empty.ranges.end(), kNoReturn);
  std::vector<ObstacleEstimate> est;
  for (int miss = 1; miss <= 4; ++miss) {
    empty.time = 0.025 * (1 + miss);
    rig.perception.update(rig.sensor.fan(), empty, rig.scratch);
    rig.perception.estimates_at(empty.time, p, est);
    EXPECT_EQ(est.size(), miss < 4 ? 1u : 0u) << "after " << miss << " misses";
  }
  EXPECT_EQ(rig.perception.counts().dropped, 1);
}

TEST(Perception, ATrackIsNotMissedFromInsideItsCircle) {
  // Rays from inside an obstacle see none of it; the track is kept (for its memory).
  test::SensingRig rig({test::tall_cylinder(0, 0, 5)}, SensorConfig{});
  rig.sense({-9, 0, 0}, 0.0, 0.0, 0);
  ASSERT_EQ(rig.sense({-9, 0, 0}, 0.0, 0.025, 1).size(), 1u);
  for (int k = 2; k < 10; ++k) EXPECT_EQ(rig.sense({-2, 0, 0}, 0.0, 0.025 * k, static_cast<std::uint64_t>(k)).size(), 1u);
}

TEST(Perception, ATrackOutOfTheFieldOfViewIsKeptForItsMemory) {
  SensorConfig cfg;
  cfg.fov_deg = 90;
  cfg.track_memory = 0.5;
  test::SensingRig rig({test::tall_cylinder(10, 0, 3)}, cfg);
  const Vec3 p(0, 0, 0);
  rig.sense(p, 0.0, 0.0, 0);
  ASSERT_EQ(rig.sense(p, 0.0, 0.025, 1).size(), 1u);
  // Turned away: the cylinder is behind, out of view, and remembered for 0.5 s.
  EXPECT_EQ(rig.sense(p, kPi, 0.3, 2).size(), 1u);
  EXPECT_EQ(rig.sense(p, kPi, 0.5, 3).size(), 1u);
  EXPECT_EQ(rig.sense(p, kPi, 0.6, 4).size(), 0u);
}

TEST(Perception, NoObjectIdentityIsNeededToSegment) {
  // Clusters come from ranges and geometry alone: the same ranges give the
  // same clusters whatever the world's obstacle order.
  const std::vector<ObstacleSpec> ab{test::tall_cylinder(8, -6, 2), test::tall_cylinder(9, 6, 3)};
  const std::vector<ObstacleSpec> ba{ab[1], ab[0]};
  test::SensingRig one(ab, SensorConfig{}), two(ba, SensorConfig{});
  for (int k = 0; k < 3; ++k) {
    const auto& e1 = one.sense({0, 0, 0}, 0.2, 0.025 * k, static_cast<std::uint64_t>(k));
    const auto& e2 = two.sense({0, 0, 0}, 0.2, 0.025 * k, static_cast<std::uint64_t>(k));
    ASSERT_EQ(e1.size(), e2.size());
    for (std::size_t i = 0; i < e1.size(); ++i) {
      EXPECT_EQ(e1[i].track_id, e2[i].track_id);
      EXPECT_EQ(e1[i].center, e2[i].center);
      EXPECT_EQ(e1[i].radius, e2[i].radius);
    }
  }
}

}  // namespace
}  // namespace starling
