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

namespace {

/// The candidates of one scan, split into vertical prisms (served by one
/// footprint ray per column) and the rest, with the azimuth windows of their
/// horizontal bounding circles as (unit bearing, cosine of the half-width): a
/// ray outside every window cannot hit anything and is not cast. Inside a
/// circle every azimuth counts (`everywhere`). Thread-local storage, reused.
struct CandidateWindows {
  struct Window {
    Vec2 bearing;
    double cos_half;
    bool prism;
  };
  std::vector<Window> windows;
  std::vector<int> prisms, others;
  bool everywhere = false;
};

CandidateWindows& candidate_windows(const CollisionWorld& world, const Vec2& here, const std::vector<int>& candidates) {
  thread_local CandidateWindows w;
  const auto obstacles = static_cast<std::size_t>(world.obstacle_count());
  if (w.windows.capacity() < obstacles)
    w.windows.reserve(obstacles), w.prisms.reserve(obstacles), w.others.reserve(obstacles);
  w.windows.clear();
  w.prisms.clear();
  w.others.clear();
  w.everywhere = false;
  for (int k : candidates) {
    const bool prism = world.is_vertical_prism(k);
    (prism ? w.prisms : w.others).push_back(k);
    const HorizontalBound b = world.horizontal_bound(k);
    const Vec2 to = b.center - here;
    const double d = to.norm();
    const double reach = b.radius * (1.0 + 1e-9) + 1e-9;  // slack: a grazing hit is kept
    if (d <= reach) w.everywhere = true;
    if (!w.everywhere) w.windows.push_back({to / d, std::sqrt(1.0 - (reach / d) * (reach / d)), prism});
  }
  return w;
}

/// Turns struck surfaces into returns: dropout first, then noise, and a
/// return beyond the maximum range is none.
struct ReturnSink {
  const SensorConfig& config;
  SensorReading& out;
  std::vector<int>* struck;
  CounterRng noise, loss;
  ScanCounts counts;

  ReturnSink(const SensorConfig& c, const ScanKey& key, SensorReading& o, std::vector<int>* s)
      : config(c), out(o), struck(s), noise(key.seed, rng_stream::kRangeNoise, key.uav, key.step),
        loss(key.seed, rng_stream::kRayDropout, key.uav, key.step) {}

  void deliver(std::size_t r, const RayHit& hit) {
    if (!hit.hit) return;
    if (config.dropout > 0.0 && loss.uniform01(r) < config.dropout) {
      ++counts.dropped;
      return;
    }
    double range = hit.distance;
    if (config.range_noise > 0.0) range = std::max(0.0, range + config.range_noise * noise.normal(r));
    if (range > config.range) return;
    out.ranges[r] = range;
    if (struck) (*struck)[r] = hit.obstacle;
    ++counts.returns;
  }
};

}  // namespace

ScanCounts RangeSensor::scan_labelled(const CollisionWorld& world, const Vec3& position, double psi, double t,
                                      const ScanKey& key, std::vector<int>& candidates, SensorReading& out,
                                      std::vector<int>* struck) const {
  const auto& rays = fan_.rays();
  out.time = t;
  out.origin = position;
  out.heading = psi;
  out.ranges.assign(rays.size(), kNoReturn);
  if (struck) struck->assign(rays.size(), -1);
  world.obstacles_near(position, config_.range, candidates);
  const bool ground = world.ground_height().has_value();
  if (candidates.empty() && !ground) return {};
  const Vec2 here = horizontal(position);
  const CandidateWindows& w = candidate_windows(world, here, candidates);
  ReturnSink sink(config_, key, out, struck);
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
    bool near_prism = w.everywhere, near_other = w.everywhere;
    for (const auto& window : w.windows)
      if (h.dot(window.bearing) >= window.cos_half) (window.prism ? near_prism : near_other) = true;
    const bool near_any = near_prism || near_other;
    if (!near_any && !ground) continue;
    // Outside every obstacle's footprint, the column's rays first meet a prism
    // side where its horizontal ray first crosses a footprint, unless they
    // pass above or below it there: one Bullet ray serves the whole column.
    const RayHit side = near_prism && !w.everywhere ? world.cast_footprint(here, h, config_.range, w.prisms) : RayHit{};
    for (int ring = 0; ring < fan_.rings(); ++ring) {
      const std::size_t r = static_cast<std::size_t>(ring * columns + c);
      const RayFan::Ray& d = rays[r];
      const Vec3 end = position + config_.range * Vec3(d.cos_el * h.x(), d.cos_el * h.y(), d.sin_el);
      if (!near_any) {
        sink.deliver(r, world.cast_ground(position, end));
        continue;
      }
      if (w.everywhere) {
        sink.deliver(r, with_ground(world.cast_ray(position, end, candidates), end));
        continue;
      }
      RayHit hit;
      if (side.hit && side.distance <= config_.range * d.cos_el) {
        const VerticalExtent e = world.vertical_extent(side.obstacle);
        const double z = position.z() + side.distance * d.sin_el / d.cos_el;
        if (z >= e.bottom && z <= e.top)
          hit = {true, side.distance / d.cos_el, Vec3::Zero(), side.obstacle};
        else
          hit = world.cast_ray(position, end, w.prisms);  // over or under it: a top, a bottom or beyond
      }
      if (near_other) {
        const RayHit o = world.cast_ray(position, end, w.others);
        if (o.hit && (!hit.hit || o.distance < hit.distance)) hit = o;
      }
      sink.deliver(r, with_ground(hit, end));
    }
  }
  return sink.counts;
}

}  // namespace starling
