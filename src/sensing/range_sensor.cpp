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
  const bool ground = world.ground_height().has_value();
  if (candidates.empty() && !ground) return counts;
  // Azimuth windows of the candidates' horizontal bounding circles, as
  // (unit bearing, cosine of the half-width): a ray outside every window
  // cannot hit anything and is not cast. Inside a circle every azimuth counts.
  struct Window {
    Vec2 bearing;
    double cos_half;
    bool prism;
  };
  thread_local std::vector<Window> windows;
  thread_local std::vector<int> prisms, others;
  const auto obstacles = static_cast<std::size_t>(world.obstacle_count());
  if (windows.capacity() < obstacles) windows.reserve(obstacles), prisms.reserve(obstacles), others.reserve(obstacles);
  windows.clear();
  prisms.clear();
  others.clear();
  bool everywhere = false;
  const Vec2 here = horizontal(position);
  for (int k : candidates) {
    const bool prism = world.is_vertical_prism(k);
    (prism ? prisms : others).push_back(k);
    const HorizontalBound b = world.horizontal_bound(k);
    const Vec2 to = b.center - here;
    const double d = to.norm();
    const double reach = b.radius * (1.0 + 1e-9) + 1e-9;  // slack: a grazing hit is kept
    if (d <= reach) everywhere = true;
    if (!everywhere) windows.push_back({to / d, std::sqrt(1.0 - (reach / d) * (reach / d)), prism});
  }
  const bool noisy = config_.range_noise > 0.0, lossy = config_.dropout > 0.0;
  const CounterRng noise(key.seed, rng_stream::kRangeNoise, key.uav, key.step);
  const CounterRng loss(key.seed, rng_stream::kRayDropout, key.uav, key.step);
  // A struck surface becomes a return, or is lost to dropout or to noise
  // beyond the maximum range. Dropout first, then noise.
  const auto deliver = [&](std::size_t r, const RayHit& hit) {
    if (!hit.hit) return;
    if (lossy && loss.uniform01(r) < config_.dropout) {
      ++counts.dropped;
      return;
    }
    double range = hit.distance;
    if (noisy) range = std::max(0.0, range + config_.range_noise * noise.normal(r));
    if (range > config_.range) return;
    out.ranges[r] = range;
    if (struck) (*struck)[r] = hit.obstacle;
    ++counts.returns;
  };
  // The ground plane, analytic, where it is nearer than the obstacle hit.
  const auto with_ground = [&](RayHit hit, const Vec3& end) {
    if (!ground) return hit;
    const RayHit g = world.cast_ground(position, end);
    return g.hit && (!hit.hit || g.distance < hit.distance) ? g : hit;
  };
  const double cp = std::cos(psi), sp = std::sin(psi);
  const int columns = fan_.columns();
  for (int c = 0; c < columns; ++c) {
    const Vec2 h = fan_.horizontal_direction(static_cast<std::size_t>(c), cp, sp);
    bool near_prism = everywhere, near_other = everywhere;
    for (const Window& w : windows)
      if (h.dot(w.bearing) >= w.cos_half) (w.prism ? near_prism : near_other) = true;
    const bool near_any = near_prism || near_other;
    if (!near_any && !ground) continue;
    // Outside every obstacle's footprint, the column's rays first meet a prism
    // side where its horizontal ray first crosses a footprint, unless they
    // pass above or below it there: one Bullet ray serves the whole column.
    const RayHit side = near_prism && !everywhere ? world.cast_footprint(here, h, config_.range, prisms) : RayHit{};
    for (int ring = 0; ring < fan_.rings(); ++ring) {
      const std::size_t r = static_cast<std::size_t>(ring * columns + c);
      const RayFan::Ray& d = rays[r];
      const Vec3 end = position + config_.range * Vec3(d.cos_el * h.x(), d.cos_el * h.y(), d.sin_el);
      if (!near_any) {
        deliver(r, world.cast_ground(position, end));
        continue;
      }
      if (everywhere) {
        deliver(r, with_ground(world.cast_ray(position, end, candidates), end));
        continue;
      }
      RayHit hit;
      if (side.hit && side.distance <= config_.range * d.cos_el) {
        const VerticalExtent e = world.vertical_extent(side.obstacle);
        const double z = position.z() + side.distance * d.sin_el / d.cos_el;
        if (z >= e.bottom && z <= e.top)
          hit = {true, side.distance / d.cos_el, Vec3::Zero(), side.obstacle};
        else
          hit = world.cast_ray(position, end, prisms);  // over or under it: a top, a bottom or beyond
      }
      if (near_other) {
        const RayHit o = world.cast_ray(position, end, others);
        if (o.hit && (!hit.hit || o.distance < hit.distance)) hit = o;
      }
      deliver(r, with_ground(hit, end));
    }
  }
  return counts;
}

}  // namespace starling
