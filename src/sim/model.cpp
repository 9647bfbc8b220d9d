#include "starling/sim/model.hpp"

#include <algorithm>
#include <cmath>

namespace starling {

namespace {

std::unique_ptr<Controller> make_controller(const Scenario& s) {
  ControllerContext context;
  context.uav_count = s.swarm.count;
  context.dt = s.dt;
  context.vehicle = s.vehicle;
  context.sensor_range = s.sensor.range;
  if (s.sensor.type == SensorType::raycast)
    context.sensor_elevation = s.sensor.elevation_rays > 1 ? 0.5 * s.sensor.elevation_spread_deg * kPi / 180.0 : 0.0;
  context.ground_height = s.ground_height;
  return s.controller.params->make(context);
}

}  // namespace

Model::Model(const Scenario& s)
    : scenario(s),
      leader(s.leader),
      sensor(s.sensor),
      radio(s.radio, s.dt, s.seed),
      gnss(s.gnss, s.dt, s.seed),
      wind(s.wind, s.dt, s.seed),
      controller(make_controller(s)),
      faults(s.faults) {
  std::stable_sort(faults.begin(), faults.end(), [](const FaultSpec& a, const FaultSpec& b) { return a.at < b.at; });
  uav_count = static_cast<std::size_t>(std::max(s.swarm.count, 0));
  oracle = s.sensor.type == SensorType::oracle;
  delayed = s.sensor.latency > 0.0 && s.sensor.type == SensorType::raycast;
  perceived = std::min<std::size_t>(s.obstacles.size(), 8) + 4;
  inbox_room = std::min<std::size_t>(uav_count, 256);
  parking_spacing = 4.0 * s.vehicle.body_radius + 1.0;
}

bool Model::sensor_due(std::int64_t k) const {
  if (k == 0) return true;
  const double r = scenario.sensor.rate_hz * scenario.dt;
  return std::floor(static_cast<double>(k) * r + 1e-9) > std::floor(static_cast<double>(k - 1) * r + 1e-9);
}

}  // namespace starling
