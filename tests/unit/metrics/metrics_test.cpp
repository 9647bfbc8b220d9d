#include "starling/metrics/metrics.hpp"

#include <gtest/gtest.h>

#include <algorithm>

#include <limits>

#include "starling/common/rng.hpp"

namespace starling {
namespace {

TEST(OrderParameter, ReferenceValues) {
  // docs/SPEC.md §12: identical velocities give 1, two opposite velocities give -1.
  const std::vector<Vec3> same(5, Vec3(1, 2, 0.5));
  EXPECT_NEAR(order_parameter(same), 1.0, 1e-12);
  const std::vector<Vec3> opposite{Vec3(1, 0, 0), Vec3(-3, 0, 0)};
  EXPECT_NEAR(order_parameter(opposite), -1.0, 1e-12);
}

TEST(OrderParameter, EqualsThePairwiseDefinition) {
  const std::vector<Vec3> v{Vec3(1, 0, 0), Vec3(0, 2, 0), Vec3(1, 1, 1), Vec3(-1, 0.5, 0)};
  double sum = 0;
  for (std::size_t i = 0; i < v.size(); ++i)
    for (std::size_t j = 0; j < v.size(); ++j)
      if (i != j) sum += v[i].dot(v[j]) / (v[i].norm() * v[j].norm());
  EXPECT_NEAR(order_parameter(v), sum / (4 * 3), 1e-12);
}

TEST(Metrics, TrackingSafetyAndClearance) {
  std::vector<UavState> uavs(2);
  uavs[0].position = {0, 0, 10};
  uavs[1].position = {4, 0, 14};
  uavs[0].V = uavs[1].V = 10;
  const std::vector<Mode> modes{Mode::evasion, Mode::following};
  ObstacleSpec c;
  c.shape = ShapeType::cylinder;
  c.radius = 3;
  c.z_min = -50;
  c.z_max = 50;
  c.center = {10, 0, 0};
  const std::vector<ObstacleSpec> obstacles{c};
  ContactReport contacts;
  contacts.in_zone = {0, 1};
  contacts.obstacle_pairs = 1;
  MetricsInput in;
  in.uavs = uavs;
  in.modes = modes;
  in.leader_position = {2, 0, 10};
  in.obstacles = obstacles;
  in.contacts = &contacts;
  in.virtual_zone_clearance = 5;
  std::vector<double> per;
  const Metrics m = compute_metrics(in, per);
  EXPECT_NEAR(m.tracking_error, 2.0, 1e-12);
  EXPECT_NEAR(m.altitude_error, 2.0, 1e-12);
  EXPECT_NEAR(m.safety, 0.5, 1e-12);
  EXPECT_NEAR(m.min_obstacle_clearance, 3.0, 1e-12);
  EXPECT_NEAR(per[0], 3.0, 1e-12);
  EXPECT_EQ(m.virtual_zone_uavs, 1);
  EXPECT_EQ(m.evading, 1);
  EXPECT_EQ(m.following, 1);
  EXPECT_NEAR(m.order, 1.0, 1e-12);
}

TEST(Metrics, ClearancesEqualTheBruteForceMinimaOverEveryPair) {
  // compute_metrics skips pairs by a box-distance bound; the minima, the
  // per-obstacle clearances and the virtual-zone count must still be those of
  // every (UAV, obstacle) pair. Mixed shapes, UAVs inside, near and far.
  Rng rng(11, 3);
  std::vector<ObstacleSpec> obstacles;
  for (int k = 0; k < 30; ++k) {
    ObstacleSpec o;
    o.shape = static_cast<ShapeType>(k % 3);
    o.center = {rng.uniform(-60, 60), rng.uniform(-60, 60), rng.uniform(0, 40)};
    o.radius = rng.uniform(1, 12);
    o.z_min = o.center.z() - rng.uniform(2, 30);
    o.z_max = o.center.z() + rng.uniform(2, 30);
    o.center.z() = 0.5 * (o.z_min + o.z_max);
    o.size = {rng.uniform(1, 20), rng.uniform(1, 20), rng.uniform(1, 20)};
    obstacles.push_back(o);
  }
  std::vector<UavState> uavs(400);
  for (std::size_t i = 0; i < uavs.size(); ++i) {
    uavs[i].position = {rng.uniform(-80, 80), rng.uniform(-80, 80), rng.uniform(-10, 60)};
    uavs[i].V = 8;
  }
  uavs[0].position = obstacles[0].center;  // deep inside a cylinder
  const std::vector<Mode> modes(uavs.size(), Mode::collective);
  MetricsInput in;
  in.uavs = uavs;
  in.modes = modes;
  in.obstacles = obstacles;
  in.virtual_zone_clearance = 5;
  std::vector<double> per;
  const Metrics m = compute_metrics(in, per);

  double want_min = std::numeric_limits<double>::infinity();
  std::vector<double> want_per(obstacles.size(), want_min);
  int want_zone = 0;
  for (const UavState& u : uavs) {
    double nearest = std::numeric_limits<double>::infinity();
    for (std::size_t k = 0; k < obstacles.size(); ++k) {
      const double d = obstacles[k].signed_distance(u.position, 0.0);
      want_per[k] = std::min(want_per[k], d);
      nearest = std::min(nearest, d);
    }
    want_min = std::min(want_min, nearest);
    want_zone += nearest < in.virtual_zone_clearance;
  }
  EXPECT_EQ(m.min_obstacle_clearance, want_min);
  EXPECT_LT(want_min, 0.0);
  EXPECT_EQ(per, want_per);
  EXPECT_EQ(m.virtual_zone_uavs, want_zone);
  EXPECT_GT(want_zone, 10);

  // The same in uneven blocks, merged in another order, as the step does on its pool.
  MetricsScratch placed;
  place_obstacles(in, placed);
  std::vector<ClearanceBlock> blocks(3);
  clearances(in, placed, 0, 7, blocks[0]);
  clearances(in, placed, 7, 290, blocks[1]);
  clearances(in, placed, 290, uavs.size(), blocks[2]);
  merge_clearances(blocks[2], blocks[0]);
  merge_clearances(blocks[2], blocks[1]);
  std::vector<double> per_blocks;
  const Metrics b = finish_metrics(in, blocks[2], per_blocks, placed);
  EXPECT_EQ(b.min_obstacle_clearance, want_min);
  EXPECT_EQ(per_blocks, want_per);
  EXPECT_EQ(b.virtual_zone_uavs, want_zone);

  // Seeded by an earlier call at other positions (the step reuses its scratch),
  // one seed out of range, and the UAVs in another order (sorted by x, so the
  // groups are places): still the brute-force minima.
  std::vector<UavState> earlier = uavs;
  for (UavState& u : earlier) u.position += Vec3(rng.uniform(-20, 20), rng.uniform(-20, 20), rng.uniform(-5, 5));
  MetricsInput before = in;
  before.uavs = earlier;
  MetricsScratch reused;
  place_obstacles(before, reused);
  ClearanceBlock first;
  clearances(before, reused, 0, earlier.size(), first);
  remember_seeds(first, reused);
  reused.seed_uav[1] = 100000;
  place_obstacles(in, reused);
  std::vector<int> by_x(uavs.size());
  for (std::size_t i = 0; i < by_x.size(); ++i) by_x[i] = static_cast<int>(i);
  std::sort(by_x.begin(), by_x.end(), [&](int a, int c) {
    return uavs[static_cast<std::size_t>(a)].position.x() < uavs[static_cast<std::size_t>(c)].position.x();
  });
  ClearanceBlock seeded;
  clearances(in, reused, by_x, seeded);
  std::vector<double> per_seeded;
  const Metrics c = finish_metrics(in, seeded, per_seeded, reused);
  EXPECT_EQ(c.min_obstacle_clearance, want_min);
  EXPECT_EQ(per_seeded, want_per);
  EXPECT_EQ(c.virtual_zone_uavs, want_zone);
}

}  // namespace
}  // namespace starling
