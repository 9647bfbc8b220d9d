#pragma once
// A range sensor and one UAV's perception in a Bullet world of given
// obstacles: scan, perceive and read the estimates back, as a step does.

#include <cstdint>
#include <optional>
#include <vector>

#include "starling/sensing/perception.hpp"
#include "starling/sensing/range_sensor.hpp"
#include "starling/world/collision_world.hpp"

namespace starling::test {

struct SensingRig {
  SensingRig(const std::vector<ObstacleSpec>& obstacles, const SensorConfig& config,
             std::optional<double> ground = std::nullopt)
      : cfg(config),
        world(obstacles, 1, 0.5, 0.0, config.mesh_tolerance, ground),
        sensor(config),
        perception(config, ground) {}

  /// Scans at time t (obstacles placed for t) from p at heading psi, feeds
  /// perception and returns its estimates at t.
  const std::vector<ObstacleEstimate>& sense(const Vec3& p, double psi, double t, std::uint64_t step = 0) {
    world.sync(t, std::vector<Vec3>{p});
    sensor.scan(world, p, psi, t, {1, 0, step}, candidates, reading);
    perception.update(sensor.fan(), reading, scratch);
    perception.estimates_at(t, p, estimates);
    return estimates;
  }

  SensorConfig cfg;
  CollisionWorld world;
  RangeSensor sensor;
  Perception perception;
  PerceptionScratch scratch;
  std::vector<int> candidates;
  SensorReading reading;
  std::vector<ObstacleEstimate> estimates;
};

}  // namespace starling::test
