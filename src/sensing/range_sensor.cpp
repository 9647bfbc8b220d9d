#include "starling/sensing/range_sensor.hpp"

#include <cmath>

namespace starling {

RangeSensor::RangeSensor(const SensorConfig& config) : config_(config) {
  const double spread = config.elevation_spread_deg * kPi / 180.0;
  for (int j = 0; j < config.elevation_rays; ++j) {
    const double e = config.elevation_rays == 1 ? 0.0 : -0.5 * spread + spread * j / (config.elevation_rays - 1);
    for (int k = 0; k < config.azimuth_rays; ++k) {
      const double a = 2.0 * kPi * k / config.azimuth_rays;
      directions_.push_back({a, e, std::cos(a), std::sin(a), std::cos(e), std::sin(e)});
    }
  }
}

void RangeSensor::scan(const CollisionWorld& world, const Vec3& position, double psi, std::vector<int>& candidates,
                       std::vector<RayReading>& out) const {
  out.resize(directions_.size());
  world.obstacles_near(position, config_.range, candidates);
  // Azimuth windows of the candidates' horizontal bounding circles, as
  // (unit bearing, cosine of the half-width): a ray outside every window
  // cannot hit anything and is not cast. Inside a circle every azimuth counts.
  struct Window {
    Vec2 bearing;
    double cos_half;
  };
  thread_local std::vector<Window> windows;
  windows.clear();
  bool everywhere = false;
  const Vec2 here = horizontal(position);
  for (int k : candidates) {
    const HorizontalBound b = world.horizontal_bound(k);
    const Vec2 to = b.center - here;
    const double d = to.norm();
    const double reach = b.radius * (1.0 + 1e-9) + 1e-9;  // slack: a grazing hit is kept
    if (d <= reach) {
      everywhere = true;
      break;
    }
    windows.push_back({to / d, std::sqrt(1.0 - (reach / d) * (reach / d))});
  }
  const double cp = std::cos(psi), sp = std::sin(psi);
  for (std::size_t r = 0; r < directions_.size(); ++r) {
    const Direction& d = directions_[r];
    out[r].azimuth = d.azimuth;
    out[r].elevation = d.elevation;
    out[r].hit = RayHit{};
    if (candidates.empty()) continue;
    const Vec2 h(d.cos_az * cp - d.sin_az * sp, d.sin_az * cp + d.cos_az * sp);  // heading frame -> world
    bool may_hit = everywhere;
    for (std::size_t w = 0; w < windows.size() && !may_hit; ++w) may_hit = h.dot(windows[w].bearing) >= windows[w].cos_half;
    if (!may_hit) continue;
    const Vec3 dir(d.cos_el * h.x(), d.cos_el * h.y(), d.sin_el);
    out[r].hit = world.cast_ray(position, position + config_.range * dir, candidates);
  }
}

}  // namespace starling
