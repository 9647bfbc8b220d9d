#include "starling/sensing/perception.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <map>

namespace starling {

namespace {

/// Angular-extent estimate: nearest range rho along the central ray and
/// half-extent delta give US = rho / (1 - sin delta), r = US sin delta.
CircleEstimate from_extent(std::span<const Vec2> points, const Vec2& viewpoint, double ray_spacing) {
  // Bearings relative to the first hit, unwrapped, so the span is correct across +-pi.
  const Vec2 d0 = points[0] - viewpoint;
  const double ref = std::atan2(d0.y(), d0.x());
  double lo = 0.0, hi = 0.0, rho = d0.norm();
  for (const Vec2& p : points) {
    const Vec2 d = p - viewpoint;
    const double a = wrap_angle(std::atan2(d.y(), d.x()) - ref);
    lo = std::min(lo, a);
    hi = std::max(hi, a);
    rho = std::min(rho, d.norm());
  }
  const double delta = std::min(0.5 * (hi - lo) + 0.5 * ray_spacing, 0.5 * kPi - 1e-6);
  const double centre_bearing = ref + 0.5 * (lo + hi);
  const double us = rho / (1.0 - std::sin(delta));
  CircleEstimate c;
  c.center = viewpoint + us * Vec2(std::cos(centre_bearing), std::sin(centre_bearing));
  c.radius = us * std::sin(delta);
  return c;
}

}  // namespace

CircleEstimate estimate_circle(std::span<const Vec2> points, const Vec2& viewpoint, double ray_spacing) {
  if (points.size() >= 3) {
    // Kasa fit: x^2 + y^2 + D x + E y + F = 0 in least squares, centred on the
    // mean for conditioning.
    Vec2 mean = Vec2::Zero();
    for (const Vec2& p : points) mean += p;
    mean /= static_cast<double>(points.size());
    Eigen::Matrix3d A = Eigen::Matrix3d::Zero();
    Eigen::Vector3d b = Eigen::Vector3d::Zero();
    double spread = 0.0;
    for (const Vec2& p : points) {
      const Vec2 q = p - mean;
      const Eigen::Vector3d row(q.x(), q.y(), 1.0);
      A += row * row.transpose();
      b -= row * q.squaredNorm();
      spread = std::max(spread, q.norm());
    }
    const Eigen::Vector3d x = A.ldlt().solve(b);
    const Vec2 c = mean - 0.5 * x.head<2>();
    const double r2 = 0.25 * x.head<2>().squaredNorm() - x.z();
    const double r = r2 > 0.0 ? std::sqrt(r2) : 0.0;
    // Accept only a fit that is well conditioned: finite, the circle not
    // absurdly larger than the arc (collinear hits on a box face), and the
    // viewpoint outside the circle.
    if (std::isfinite(r) && r > 0.0 && r < 20.0 * std::max(spread, 1e-9) && (viewpoint - c).norm() > r) {
      return {c, r, true};
    }
  }
  return from_extent(points, viewpoint, ray_spacing);
}

void Perception::update_from_rays(double t, const Vec3& position, std::span<const RayReading> rays) {
  // Group hits by object; per object keep the ring(s) closest to horizontal,
  // i.e. the cross-section at the UAV's own altitude where it exists.
  std::map<int, double> best_elevation;
  for (const RayReading& r : rays) {
    if (!r.hit.hit) continue;
    auto [it, inserted] = best_elevation.emplace(r.hit.obstacle, std::fabs(r.elevation));
    if (!inserted) it->second = std::min(it->second, std::fabs(r.elevation));
  }
  const double ray_spacing = 2.0 * kPi / std::max(1, config_.azimuth_rays);
  const Vec2 viewpoint = horizontal(position);
  std::vector<Track> next;
  std::vector<Vec2> points;
  for (const auto& [object, elevation] : best_elevation) {
    points.clear();
    for (const RayReading& r : rays)
      if (r.hit.hit && r.hit.obstacle == object && std::fabs(r.elevation) == elevation)
        points.push_back(horizontal(r.hit.point));
    const CircleEstimate circle = estimate_circle(points, viewpoint, ray_spacing);
    Track track;
    track.time = t;
    track.estimate.track_id = object;
    track.estimate.center = circle.center;
    track.estimate.radius = circle.radius;
    track.estimate.hits = static_cast<int>(points.size());
    // Velocity: finite difference of fitted centres only, exponentially
    // smoothed; the first difference is taken as is (no bias toward zero).
    // Angular-extent centres (1-2 hits, or a rejected fit) are metres off, and
    // differencing one against a fit makes a static obstacle look fast.
    // Between fits the velocity is held.
    auto prev = std::lower_bound(tracks_.begin(), tracks_.end(), object,
                                 [](const Track& tr, int id) { return tr.estimate.track_id < id; });
    const bool seen_before = prev != tracks_.end() && prev->estimate.track_id == object;
    if (seen_before) {
      track.estimate.velocity = prev->estimate.velocity;
      track.fits = prev->fits;
      track.fit_center = prev->fit_center;
      track.fit_time = prev->fit_time;
    }
    if (circle.fitted) {
      if (track.fits > 0 && t > track.fit_time) {
        const double dt = t - track.fit_time;
        const Vec2 raw = (circle.center - track.fit_center) / dt;
        const double alpha = track.fits >= 2 ? dt / (config_.velocity_smoothing_s + dt) : 1.0;
        track.estimate.velocity += alpha * (raw - track.estimate.velocity);
      }
      ++track.fits;
      track.fit_center = circle.center;
      track.fit_time = t;
    }
    next.push_back(track);
  }
  tracks_ = std::move(next);  // objects not seen in this reading are dropped
}

void Perception::update_from_truth(double t, std::vector<ObstacleEstimate> estimates) {
  tracks_.clear();
  for (auto& e : estimates) {
    Track track;
    track.estimate = e;
    track.time = t;
    tracks_.push_back(track);
  }
  std::sort(tracks_.begin(), tracks_.end(),
            [](const Track& a, const Track& b) { return a.estimate.track_id < b.estimate.track_id; });
}

void Perception::estimates_at(double t, const Vec3& position, std::vector<ObstacleEstimate>& out) const {
  out.clear();
  const Vec2 here = horizontal(position);
  for (const Track& track : tracks_) {
    ObstacleEstimate e = track.estimate;
    e.center += e.velocity * (t - track.time);
    const Vec2 d = e.center - here;
    e.distance = d.norm();
    e.bearing = std::atan2(d.y(), d.x());
    out.push_back(e);
  }
}

}  // namespace starling
