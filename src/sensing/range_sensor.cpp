#include "starling/sensing/range_sensor.hpp"

#include <algorithm>
#include <cmath>

#include "starling/common/rng.hpp"

namespace starling {

RangeSensor::RangeSensor(const SensorConfig& config) : config_(config), fan_(config) {}

ScanCounts RangeSensor::scan(const CollisionWorld& world, const Vec3& position, double psi, double t,
                             const ScanKey& key, std::vector<int>& candidates, SensorReading& out) const {
  return scan_labelled(world, position, psi, t, key, candidates, out, nullptr);
}

ScanCounts RangeSensor::scan_labelled(const CollisionWorld& world, const Vec3& position, double psi, double t,
                                      const ScanKey& key, std::vector<int>& candidates, SensorReading& out,
                                      std::vector<int>* struck) const {
  const auto& rays = fan_.rays();
  out.time = t;
  out.origin = position;
  out.heading = psi;
  out.ranges.assign(rays.size(), kNoReturn);
  if (struck) struck->assign(rays.size(), -1);
  ScanCounts counts;
  world.obstacles_near(position, config_.range, candidates);
  if (candidates.empty()) return counts;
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
  const bool noisy = config_.range_noise > 0.0, lossy = config_.dropout > 0.0;
  const CounterRng noise(key.seed, rng_stream::kRangeNoise, key.uav, key.step);
  const CounterRng loss(key.seed, rng_stream::kRayDropout, key.uav, key.step);
  const double cp = std::cos(psi), sp = std::sin(psi);
  for (std::size_t r = 0; r < rays.size(); ++r) {
    const RayFan::Ray& d = rays[r];
    const Vec2 h(d.cos_az * cp - d.sin_az * sp, d.sin_az * cp + d.cos_az * sp);  // heading frame -> world
    bool may_hit = everywhere;
    for (std::size_t w = 0; w < windows.size() && !may_hit; ++w) may_hit = h.dot(windows[w].bearing) >= windows[w].cos_half;
    if (!may_hit) continue;
    const Vec3 dir(d.cos_el * h.x(), d.cos_el * h.y(), d.sin_el);
    const RayHit hit = world.cast_ray(position, position + config_.range * dir, candidates);
    if (!hit.hit) continue;
    // Dropout first, then noise; a noisy range beyond the maximum is no return.
    if (lossy && loss.uniform01(r) < config_.dropout) {
      ++counts.dropped;
      continue;
    }
    double range = hit.distance;
    if (noisy) range = std::max(0.0, range + config_.range_noise * noise.normal(r));
    if (range > config_.range) continue;
    out.ranges[r] = range;
    if (struck) (*struck)[r] = hit.obstacle;
    ++counts.returns;
  }
  return counts;
}

}  // namespace starling
