// Sensing-based avoidance against perfect perception (docs/MODEL.md, Sensing): the
// collision-prediction decision made from ray-cast estimates equals the one
// made from the oracle's, over a sweep of positions and headings around
// cylinders of several radii. Disagreements are allowed only in far readings
// (few hits), and only close to the cone boundary.

#include <gtest/gtest.h>

#include <cmath>
#include <iostream>

#include "starling/control/evasion_pattern.hpp"
#include "starling/sensing/oracle_sensor.hpp"
#include "starling/sensing/perception.hpp"
#include "starling/sensing/range_sensor.hpp"
#include "support/test_support.hpp"

namespace starling {
namespace {

struct Agreement {
  int cases = 0;
  int disagreements = 0;
  double worst_boundary_distance = 0.0;  ///< rad, largest |delta - half-angle| (oracle's) of a disagreement
};

Agreement sweep(double radius, double surface_lo, double surface_hi) {
  const std::vector<ObstacleSpec> obstacles{test::tall_cylinder(0, 0, radius)};
  SensorConfig cfg;  // the paper fan: 36 x 5 over +-30 deg, 15 m
  cfg.confirm_hits = 1;  // the decision from one reading, as the oracle's
  cfg.confirm_window = 1;
  CollisionWorld world(obstacles, 1, 0.5, 0.0);
  RangeSensor sensor(cfg);
  PredictionSettings settings;  // calibrated: G2, relative velocity, escape
  settings.sensor_range = cfg.range;
  std::vector<int> scratch;
  SensorReading reading;
  PerceptionScratch perception_scratch;
  std::vector<ObstacleEstimate> seen, truth;
  Agreement a;
  const int bearings = 12, headings = 36, distances = 10;
  for (int b = 0; b < bearings; ++b)
    for (int k = 0; k < distances; ++k) {
      const double bearing = 2 * kPi * (b + 0.37) / bearings;
      const double surface = surface_lo + (surface_hi - surface_lo) * (k + 0.5) / distances;
      const Vec3 p((radius + surface) * std::cos(bearing), (radius + surface) * std::sin(bearing), 20.0);
      world.sync(0.0, std::vector<Vec3>{p});
      for (int h = 0; h < headings; ++h) {
        const double psi = 2 * kPi * (h + 0.5) / headings;
        Perception perception(cfg);
        sensor.scan(world, p, psi, 0.0, {}, scratch, reading);
        perception.update(sensor.fan(), reading, perception_scratch);
        perception.estimates_at(0.0, p, seen);
        oracle_estimates(obstacles, 0.0, p, cfg.range, truth);
        EXPECT_EQ(truth.size(), 1u);
        if (truth.empty()) continue;
        const Vec2 v = 8.0 * Vec2(std::cos(psi), std::sin(psi));
        const ConeTest want = test_collision_cone(settings, horizontal(p), v, truth[0]);
        const bool got = !seen.empty() && test_collision_cone(settings, horizontal(p), v, seen[0]).predicted;
        ++a.cases;
        if (got != want.predicted) {
          ++a.disagreements;
          a.worst_boundary_distance = std::max(a.worst_boundary_distance, std::fabs(std::fabs(want.delta) - want.half_angle));
        }
      }
    }
  return a;
}

/// Sweeps radii 4, 10 and 25 m over surface distances [lo, hi] and checks the
/// disagreement rate and how far from the cone boundary disagreements lie.
void expect_agreement(double surface_lo, double surface_hi, double max_rate, double max_boundary_distance) {
  for (double radius : {4.0, 10.0, 25.0}) {
    const Agreement a = sweep(radius, surface_lo, surface_hi);
    const double rate = static_cast<double>(a.disagreements) / a.cases;
    std::cout << "radius " << radius << " m, surface " << surface_lo << "-" << surface_hi << " m: " << a.disagreements
              << " of " << a.cases << " decisions differ (" << 100 * rate << " %), worst " << a.worst_boundary_distance
              << " rad from the cone boundary\n";
    EXPECT_LT(rate, max_rate) << "radius " << radius;
    EXPECT_LT(a.worst_boundary_distance, max_boundary_distance) << "radius " << radius;
  }
}

// Near readings: almost no disagreement, none far from the cone boundary.
TEST(PredictionAgreement, RaycastDecidesAsTheOracleWithinTenMetres) { expect_agreement(0.5, 10.0, 0.005, 0.05); }

// Far readings (few rays hit): a small share of decisions may differ, all near the cone boundary.
TEST(PredictionAgreement, FarReadingsDisagreeOnlyNearTheBoundary) { expect_agreement(10.0, 14.5, 0.02, 0.35); }

}  // namespace
}  // namespace starling
