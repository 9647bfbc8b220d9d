#include "starling/sensing/perception.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "starling/sensing/vertical_extent.hpp"
#include "starling/sensing/wall_chain.hpp"

namespace starling {

namespace {

/// PerceptionScratch::sides: a cluster has hits on rays below, on or above level.
constexpr std::uint8_t kBelow = 1, kLevel = 2, kAbove = 4;

/// The reading's ranges, without its ground returns (copied into `out`) when
/// there is ground: the UAV knows the ground's height (docs/MODEL.md,
/// Sensing), so a return there is ground, not an obstacle.
std::span<const double> without_ground(const RayFan& fan, const SensorReading& reading, std::optional<double> ground,
                                       double tolerance, std::vector<double>& out) {
  if (!ground) return reading.ranges;
  const double cp = std::cos(reading.heading), sp = std::sin(reading.heading);
  out.assign(reading.ranges.begin(), reading.ranges.end());
  for (std::size_t r = 0; r < out.size(); ++r)
    if (std::isfinite(out[r]) && (reading.origin + out[r] * fan.direction(r, cp, sp)).z() <= *ground + tolerance)
      out[r] = kNoReturn;
  return out;
}

/// The points of cluster `c` in s.cluster_points.
std::span<const Vec2> points_of(const PerceptionScratch& s, int c) {
  return std::span<const Vec2>(s.cluster_points).subspan(s.offsets[c], s.offsets[c + 1] - s.offsets[c]);
}

/// Per cluster, the ring(s) closest to horizontal among its hits: the cross-section at the
/// UAV's own altitude where the obstacle has one. Their horizontal points go to
/// s.cluster_points, laid out cluster by cluster (s.offsets).
void gather_best_rings(const RayFan& fan, int clusters, PerceptionScratch& s) {
  const std::size_t n = fan.size();
  s.best_tilt.assign(static_cast<std::size_t>(clusters), kPi);
  s.sides.assign(static_cast<std::size_t>(clusters), 0);
  for (std::size_t r = 0; r < n; ++r)
    if (s.labels[r] >= 0) {
      const double e = fan.rays()[r].elevation;
      double& best = s.best_tilt[static_cast<std::size_t>(s.labels[r])];
      best = std::min(best, std::fabs(e));
      s.sides[static_cast<std::size_t>(s.labels[r])] |= e < 0.0 ? kBelow : e > 0.0 ? kAbove : kLevel;
    }
  s.offsets.assign(static_cast<std::size_t>(clusters) + 1, 0);
  for (std::size_t r = 0; r < n; ++r)
    if (s.labels[r] >= 0 && std::fabs(fan.rays()[r].elevation) == s.best_tilt[static_cast<std::size_t>(s.labels[r])])
      ++s.offsets[static_cast<std::size_t>(s.labels[r]) + 1];
  for (int c = 0; c < clusters; ++c) s.offsets[c + 1] += s.offsets[c];
  s.cluster_points.resize(s.offsets.back());
  s.fill = s.offsets;
  for (std::size_t r = 0; r < n; ++r)
    if (s.labels[r] >= 0 && std::fabs(fan.rays()[r].elevation) == s.best_tilt[static_cast<std::size_t>(s.labels[r])])
      s.cluster_points[s.fill[static_cast<std::size_t>(s.labels[r])]++] = horizontal(s.points[r]);
}

/// Fits a circle to each cluster. A rim hit at grazing incidence can fall beyond the
/// breakpoint gap and split off; a cluster whose every point lies on another cluster's
/// fitted circle is part of that obstacle and joins it (s.merged_into), and the host's
/// vertical extent grows to hold the part's.
void fit_and_merge(const RayFan& fan, int clusters, const Vec2& viewpoint, double tolerance, bool with_spread,
                   int min_hits, PerceptionScratch& s) {
  s.clusters.resize(static_cast<std::size_t>(clusters));
  for (int c = 0; c < clusters; ++c) {
    ClusterMeasurement& m = s.clusters[static_cast<std::size_t>(c)];
    m.circle = estimate_circle(points_of(s, c), viewpoint, fan.azimuth_step(), tolerance, with_spread, min_hits);
    m.hits = static_cast<int>(points_of(s, c).size());
  }
  s.merged_into.assign(static_cast<std::size_t>(clusters), -1);
  for (int c = 0; c < clusters; ++c) {
    ClusterMeasurement& host = s.clusters[static_cast<std::size_t>(c)];
    if (!host.circle.fitted || s.merged_into[static_cast<std::size_t>(c)] >= 0) continue;
    bool grew = false;
    for (int d = 0; d < clusters; ++d) {
      if (d == c || s.merged_into[static_cast<std::size_t>(d)] >= 0) continue;
      bool on_circle = true;
      for (const Vec2& q : points_of(s, d))
        on_circle = on_circle && std::fabs((q - host.circle.center).norm() - host.circle.radius) <= tolerance;
      if (!on_circle) continue;
      s.merged_into[static_cast<std::size_t>(d)] = c;
      VerticalExtent& into = s.extents[static_cast<std::size_t>(c)];
      const VerticalExtent& part = s.extents[static_cast<std::size_t>(d)];
      into = {std::min(into.bottom, part.bottom), std::max(into.top, part.top)};
      grew = true;
    }
    if (!grew) continue;
    s.merged_points.assign(points_of(s, c).begin(), points_of(s, c).end());
    for (int d = 0; d < clusters; ++d)
      if (s.merged_into[static_cast<std::size_t>(d)] == c)
        s.merged_points.insert(s.merged_points.end(), points_of(s, d).begin(), points_of(s, d).end());
    host.circle = estimate_circle(s.merged_points, viewpoint, fan.azimuth_step(), tolerance, with_spread, min_hits);
    host.hits = static_cast<int>(s.merged_points.size());
  }
}

/// Whether an unfitted cluster is a horizontal face seen from below or above:
/// every hit on rays above level (`sides`), or every one below, three or
/// more of them on the ring nearest level (`points`, tilted by `tilt` rad),
/// and those all at one height, i.e. at one horizontal distance from the
/// viewpoint. (A column's hits include the level ring's wherever a ring
/// reaches it.)
bool is_horizontal_face(std::span<const Vec2> points, const Vec2& viewpoint, std::uint8_t sides, double tilt,
                        double tolerance) {
  if ((sides != kAbove && sides != kBelow) || points.size() < 3) return false;
  double nearest = std::numeric_limits<double>::infinity(), farthest = 0.0;
  for (const Vec2& p : points) {
    const double d = (p - viewpoint).norm();
    nearest = std::min(nearest, d);
    farthest = std::max(farthest, d);
  }
  return (farthest - nearest) * std::tan(tilt) <= tolerance;
}

/// What the tracker gets (s.measurements): the clusters that were not merged, a wall or a
/// building (an unfitted, huge extent circle on a polyline; with `any_shape`, of any shape
/// spanning a wall's length) as a chain of small circles, a horizontal face
/// as the circle enclosing its hits, each with its cluster's vertical extent.
void collect_measurements(int clusters, const Vec2& viewpoint, double tolerance, bool any_shape, PerceptionScratch& s) {
  s.measurements.clear();
  for (int c = 0; c < clusters; ++c) {
    if (s.merged_into[static_cast<std::size_t>(c)] >= 0) continue;
    ClusterMeasurement& m = s.clusters[static_cast<std::size_t>(c)];
    const VerticalExtent& extent = s.extents[static_cast<std::size_t>(c)];
    m.bottom = extent.bottom;
    m.top = extent.top;
    // An extent circle stands for a vertical surface seen edge-on; for the ring of
    // hits an underside leaves around a UAV beneath it, it is kilometres wide
    // with its near side metres away, beside the UAV instead of over it.
    if (!m.circle.fitted &&
        is_horizontal_face(points_of(s, c), viewpoint, s.sides[static_cast<std::size_t>(c)],
                           s.best_tilt[static_cast<std::size_t>(c)], tolerance)) {
      m.circle = enclosing_circle(points_of(s, c));
      s.measurements.push_back(m);
      continue;
    }
    const std::size_t first = s.measurements.size();
    if (may_be_wall(m.circle)) {
      sort_by_bearing(points_of(s, c), viewpoint, s.merged_points);
      if (polyline_vertices(s.merged_points, tolerance, s.vertices) &&
          (any_shape || is_flat(s.vertices, s.merged_points.size()))) {
        append_chain(s.merged_points, viewpoint, s.vertices, s.measurements);
        for (std::size_t k = first; k < s.measurements.size(); ++k) {
          s.measurements[k].bottom = extent.bottom;
          s.measurements[k].top = extent.top;
        }
        continue;
      }
    }
    s.measurements.push_back(m);
  }
}

}  // namespace

Perception::Perception(const SensorConfig& config, std::optional<double> ground_height)
    : config_(config),
      ground_height_(ground_height),
      // The hits of a fitted circle lie on it to within the range noise and
      // the tessellation; 5 cm of slack covers the fit's own error.
      fit_tolerance_(0.05 + 4.0 * config.range_noise + config.mesh_tolerance),
      tracker_(TrackerParams::from(config)) {
  segmentation_.fixed_gap = config.cluster_gap;
  segmentation_.incidence = config.cluster_incidence_deg * kPi / 180.0;
  segmentation_.range_noise = config.range_noise;
}

void Perception::update(const RayFan& fan, const SensorReading& reading, PerceptionScratch& s) {
  SensorView view;
  view.time = reading.time;
  view.origin = horizontal(reading.origin);
  view.heading = reading.heading;
  view.range = config_.range;
  view.half_fov = 0.5 * config_.fov_deg * kPi / 180.0;
  const std::size_t n = fan.size();
  const std::span<const double> ranges = without_ground(fan, reading, ground_height_, fit_tolerance_, s.ranges);
  const double cp = std::cos(reading.heading), sp = std::sin(reading.heading);
  // Most readings of a swarm in open air return nothing: no segmentation then.
  if (std::none_of(ranges.begin(), ranges.end(), [](double r) { return std::isfinite(r); })) {
    if (tracker_.track_count() > 0) tracker_.update(view, {});
    return;
  }
  s.points.resize(n);
  for (std::size_t r = 0; r < n; ++r)
    if (std::isfinite(ranges[r])) s.points[r] = reading.origin + ranges[r] * fan.direction(r, cp, sp);
  int clusters = segment_scan(fan, ranges, s.points, segmentation_, s.labels);
  if (config_.split_overhangs)
    clusters = split_overhangs(fan, ranges, s.points, reading.origin, segmentation_, clusters, s.labels, s.overhang);
  vertical_extents(fan, ranges, s.points, s.labels, clusters, reading.origin, config_.range, fit_tolerance_,
                   s.extents);

  gather_best_rings(fan, clusters, s);
  fit_and_merge(fan, clusters, view.origin, fit_tolerance_, tracker_.reads_fit_spread(), config_.fit_min_hits, s);
  collect_measurements(clusters, view.origin, fit_tolerance_, config_.chains == ChainShapes::any, s);
  tracker_.update(view, s.measurements);
}

void Perception::update_from_truth(double t, std::span<const ObstacleEstimate> estimates) {
  oracle_ = true;
  truth_time_ = t;
  truth_.assign(estimates.begin(), estimates.end());
}

void Perception::estimates_at(double t, const Vec3& position, std::vector<ObstacleEstimate>& out) const {
  if (oracle_) {
    out.assign(truth_.begin(), truth_.end());
    for (ObstacleEstimate& e : out) e.center += e.velocity * (t - truth_time_);
  } else {
    tracker_.reported_at(t, out);
  }
  const Vec2 here = horizontal(position);
  for (ObstacleEstimate& e : out) {
    const Vec2 d = e.center - here;
    e.distance = d.norm();
    e.bearing = std::atan2(d.y(), d.x());
  }
}

}  // namespace starling
