#include "starling/sensing/range_sensor.hpp"

#include <cmath>

namespace starling {

RangeSensor::RangeSensor(const SensorConfig& config) : config_(config) {
  const double spread = config.elevation_spread_deg * kPi / 180.0;
  for (int j = 0; j < config.elevation_rays; ++j) {
    const double e = config.elevation_rays == 1 ? 0.0 : -0.5 * spread + spread * j / (config.elevation_rays - 1);
    for (int k = 0; k < config.azimuth_rays; ++k)
      directions_.push_back({2.0 * kPi * k / config.azimuth_rays, e});
  }
}

void RangeSensor::scan(const CollisionWorld& world, const Vec3& position, double psi, std::vector<int>& candidates,
                       std::vector<RayReading>& out) const {
  out.resize(directions_.size());
  world.obstacles_near(position, config_.range, candidates);
  for (std::size_t r = 0; r < directions_.size(); ++r) {
    const Direction& d = directions_[r];
    out[r].azimuth = d.azimuth;
    out[r].elevation = d.elevation;
    out[r].hit = RayHit{};
    if (candidates.empty()) continue;
    const double a = psi + d.azimuth;
    const Vec3 dir(std::cos(d.elevation) * std::cos(a), std::cos(d.elevation) * std::sin(a), std::sin(d.elevation));
    out[r].hit = world.cast_ray(position, position + config_.range * dir, candidates);
  }
}

}  // namespace starling
