#include "starling/render/snapshot_from_simulation.hpp"

#include <cmath>

namespace starling::render {

std::vector<ObstacleView> obstacle_views(const std::vector<ObstacleSpec>& obstacles, double t) {
  std::vector<ObstacleView> out;
  out.reserve(obstacles.size());
  for (const ObstacleSpec& o : obstacles)
    out.push_back({o.shape, o.center_at(t), o.radius, o.z_min, o.z_max, o.size, o.motion.type != MotionType::fixed, o.mesh});
  return out;
}

SceneSnapshot snapshot_from_simulation(const Simulation& sim, int watched_uav) {
  const Scenario& sc = sim.scenario();
  SceneSnapshot s;
  s.t = sim.time();
  s.scenario = sc.name;
  s.controller = std::string(sc.controller.type());
  s.order = sim.metrics().order;
  s.safety = sim.metrics().safety;
  s.obstacles = obstacle_views(sc.obstacles, s.t);
  s.ground = sc.ground_height;
  const auto uavs = sim.uavs();
  const auto modes = sim.modes();
  s.uavs.reserve(uavs.size());
  for (std::size_t i = 0; i < uavs.size(); ++i)
    s.uavs.push_back({uavs[i].position, uavs[i].psi, uavs[i].V, uavs[i].hdot, modes[i]});
  s.leader = sim.leader().q;

  if (watched_uav >= 0 && static_cast<std::size_t>(watched_uav) < uavs.size()) {
    s.watched_uav = watched_uav;
    const UavState& u = uavs[static_cast<std::size_t>(watched_uav)];
    // The last scan drawn from the UAV's current pose: free rays at full
    // length, returned rays to their range.
    const SensorReading& reading = sim.watched_reading();
    const RayFan& fan = sim.ray_fan();
    for (std::size_t r = 0; r < reading.ranges.size() && r < fan.size(); ++r) {
      const bool hit = std::isfinite(reading.ranges[r]);
      const Vec3 dir = fan.direction(r, u.psi);
      s.rays.push_back({Vec3(u.position + (hit ? reading.ranges[r] : sc.sensor.range) * dir), hit});
    }
  }
  return s;
}

}  // namespace starling::render
