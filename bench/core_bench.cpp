// Benchmarks of the simulation core: one full step at several swarm sizes,
// and the phases that dominate it (neighbour search, the topological set,
// sensing, the safety filter, contacts, the metrics' clearances).
// Swarms keep the paper's density as they grow: the initial box scales with
// the cube root of the count.

#include <benchmark/benchmark.h>

#include <cmath>
#include <string>

#include "starling/common/rng.hpp"
#include "starling/control/safety_filter.hpp"
#include "starling/control/topological_set.hpp"
#include "starling/metrics/metrics.hpp"
#include "starling/scenario/load_scenario.hpp"
#include "starling/sensing/range_sensor.hpp"
#include "starling/sim/neighbour_grid.hpp"
#include "starling/sim/neighbour_lists.hpp"
#include "starling/sim/simulation.hpp"

namespace starling {
namespace {

Scenario paper_scene(int count, const std::string& name = "obstacle_dense") {
  const double side = 10.0 * std::cbrt(count / 50.0);
  const std::string box = "[0, " + std::to_string(side) + "]";
  return load_scenario(std::string(STARLING_SOURCE_DIR) + "/scenarios/" + name + ".yaml",
                       {{"swarm.count", std::to_string(count)},
                        {"swarm.init.x", box},
                        {"swarm.init.y", box},
                        {"swarm.init.h", box},
                        {"obstacles", "[]"}});
}

/// A simulation advanced until the swarm has formed up (2 s), then stepped.
void BM_Step(benchmark::State& state) {
  const Scenario s = paper_scene(static_cast<int>(state.range(0)));
  Simulation sim(s, static_cast<int>(state.range(1)));
  for (int k = 0; k < 80; ++k) sim.step();
  for (auto _ : state) sim.step();
  state.counters["uav_steps/s"] = benchmark::Counter(static_cast<double>(state.iterations()) * state.range(0),
                                                     benchmark::Counter::kIsRate);
}
BENCHMARK(BM_Step)->Args({50, 1})->Args({1000, 1})->Args({1000, 2})->Args({10000, 2})->Unit(benchmark::kMillisecond);

/// The paper's obstacle field with the 50-UAV swarm next to an obstacle.
void BM_StepObstacleDense(benchmark::State& state) {
  const Scenario s = load_scenario(std::string(STARLING_SOURCE_DIR) + "/scenarios/obstacle_dense.yaml");
  Simulation sim(s, 1);
  for (int k = 0; k < 400; ++k) sim.step();  // t = 10 s: inside the obstacle field
  for (auto _ : state) sim.step();
}
BENCHMARK(BM_StepObstacleDense)->Unit(benchmark::kMillisecond);

void BM_NeighbourGrid(benchmark::State& state) {
  const Scenario s = paper_scene(static_cast<int>(state.range(0)));
  Simulation sim(s, 1);
  std::vector<Vec3> points;
  for (const UavState& u : sim.uavs()) points.push_back(u.position);
  NeighbourGrid grid(15.0);
  std::vector<int> out;
  for (auto _ : state) {
    grid.build(points);
    for (int i = 0; i < static_cast<int>(points.size()); ++i) grid.query(i, 15.0, out);
    benchmark::DoNotOptimize(out.data());
  }
}
BENCHMARK(BM_NeighbourGrid)->Arg(50)->Arg(1000)->Arg(10000)->Unit(benchmark::kMillisecond);

/// The radio's neighbour search as a step does it: Verlet lists (15 m + 15 %
/// skin) over points that fly 0.25 m per step (10 m/s, dt = 0.025 s), so the
/// lists are rebuilt about every fourth step; the time is per step.
void BM_NeighbourLists(benchmark::State& state) {
  const Scenario s = paper_scene(static_cast<int>(state.range(0)));
  Simulation sim(s, 1);
  std::vector<Vec3> points, heading;
  for (const UavState& u : sim.uavs()) {
    points.push_back(u.position);
    heading.push_back(Vec3(std::cos(u.psi), std::sin(u.psi), 0.0));
  }
  NeighbourLists lists(15.0, 2.25, points.size(), 256);
  std::vector<int> out;
  for (auto _ : state) {
    for (std::size_t i = 0; i < points.size(); ++i) points[i] += 0.25 * heading[i];
    if (lists.begin_step(points))
      for (std::size_t i = 0; i < points.size(); ++i) lists.refill(i);
    for (std::size_t i = 0; i < points.size(); ++i) lists.query(i, out);
    benchmark::DoNotOptimize(out.data());
  }
}
BENCHMARK(BM_NeighbourLists)->Arg(50)->Arg(1000)->Arg(10000)->Unit(benchmark::kMillisecond);

/// The topological set (7 nearest) of one UAV among `n` received broadcasts within 15 m.
void BM_TopologicalSet(benchmark::State& state) {
  Rng rng(5, 1);
  std::vector<NeighbourBroadcast> inbox;
  for (int j = 0; j < state.range(0); ++j)
    inbox.push_back({j + 1, Vec3(rng.uniform(-8, 8), rng.uniform(-8, 8), rng.uniform(-8, 8)), Vec3(8, 0, 0),
                     Mode::collective});
  TopologicalBuffer buffer;
  for (auto _ : state) benchmark::DoNotOptimize(nearest_neighbours(Vec3::Zero(), inbox, 15.0, 7, buffer).data());
}
BENCHMARK(BM_TopologicalSet)->Arg(30)->Arg(100)->Arg(300)->Unit(benchmark::kMicrosecond);

/// The safety filter's decision for one UAV flying at 12 m/s into a patch of
/// six columns and two boxes (bounded above and below), all within its reach,
/// with a command that turns it toward them.
void BM_SafetyFilter(benchmark::State& state) {
  SafetyFilterParams params;
  params.enabled = true;
  const SafetyFilter filter(params, VehicleParams{}, 0.025);
  std::vector<ObstacleEstimate> estimates;
  for (int k = 0; k < 8; ++k) {
    ObstacleEstimate e;
    e.track_id = k;
    e.center = Vec2(12.0 + 6.0 * (k % 4), -9.0 + 6.0 * (k / 4));
    e.radius = 2.5;
    if (k >= 6) e.bottom = 3.0, e.top = 15.0;
    estimates.push_back(e);
  }
  DecisionInput in;
  in.self.q = Vec3::Zero();
  in.self.V = 12.0;
  in.self.p = Vec3(12.0, 0.0, 0.0);
  in.obstacles = estimates;
  const Vec3 u(0.0, -30.0, 2.0);
  for (auto _ : state) benchmark::DoNotOptimize(filter.filter(in, u));
}
BENCHMARK(BM_SafetyFilter)->Unit(benchmark::kMicrosecond);

/// The metrics' obstacle clearances of murmuration's 10,000 UAVs among its 240 cylinders, one block.
void BM_Clearances(benchmark::State& state) {
  const Scenario s = load_scenario(std::string(STARLING_SOURCE_DIR) + "/scenarios/murmuration.yaml");
  Simulation sim(s, 1);
  MetricsInput in;
  in.uavs = sim.uavs();
  in.obstacles = s.obstacles;
  MetricsScratch scratch;
  ClearanceBlock block;
  place_obstacles(in, scratch);
  for (auto _ : state) {
    clearances(in, scratch, 0, in.uavs.size(), block);
    benchmark::DoNotOptimize(block.min);
  }
}
BENCHMARK(BM_Clearances)->Unit(benchmark::kMillisecond);

/// One full ray fan (36 x 5) of a UAV 5 m from a cylinder's surface.
void BM_RayFan(benchmark::State& state) {
  ObstacleSpec c;
  c.shape = ShapeType::cylinder;
  c.radius = 10;
  c.z_min = -50;
  c.z_max = 400;
  c.center = {15, 0, 175};
  CollisionWorld world({c}, 1, 0.5, 0.0);
  const std::vector<Vec3> uav{Vec3(0, 0, 20)};
  world.sync(0.0, uav);
  RangeSensor sensor(SensorConfig{});
  std::vector<int> candidates;
  SensorReading reading;
  for (auto _ : state) {
    sensor.scan(world, uav[0], 0.0, 0.0, {}, candidates, reading);
    benchmark::DoNotOptimize(reading.ranges.data());
  }
}
BENCHMARK(BM_RayFan)->Unit(benchmark::kMicrosecond);

void BM_ContactCheck(benchmark::State& state) {
  const Scenario s = paper_scene(static_cast<int>(state.range(0)));
  Simulation sim(s, 1);
  std::vector<Vec3> points;
  for (const UavState& u : sim.uavs()) points.push_back(u.position);
  CollisionWorld world({}, static_cast<int>(points.size()), 0.5, 0.0);
  for (auto _ : state) {
    world.sync(0.0, points);  // as in a step: transforms and broadphase refreshed, then the contact pass
    benchmark::DoNotOptimize(world.check_contacts());
  }
}
BENCHMARK(BM_ContactCheck)->Arg(50)->Arg(1000)->Arg(10000)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace starling

BENCHMARK_MAIN();
