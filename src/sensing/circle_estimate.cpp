#include "starling/sensing/circle_estimate.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>

namespace starling {

namespace {

/// The widest half-angle an extent circle may subtend: near pi/2 the circle
/// degenerates to a half-plane and its centre runs off to infinity.
constexpr double kMaxHalfExtent = 85.0 * kPi / 180.0;

/// Circle of half-angle delta around the unit bearing u whose nearest point is
/// at range rho: US = rho / (1 - sin delta), r = US sin delta.
CircleEstimate extent_circle(const Vec2& viewpoint, double bearing, double rho, double delta) {
  delta = std::min(delta, kMaxHalfExtent);
  const double us = rho / (1.0 - std::sin(delta));
  return {viewpoint + us * Vec2(std::cos(bearing), std::sin(bearing)), us * std::sin(delta), false};
}

CircleEstimate from_extent(std::span<const Vec2> points, const Vec2& viewpoint, double ray_spacing) {
  // Bearings relative to the first hit, unwrapped, so spans are correct across +-pi.
  const Vec2 d0 = points[0] - viewpoint;
  const double ref = std::atan2(d0.y(), d0.x());
  double lo = 0.0, hi = 0.0, rho = d0.norm(), nearest = 0.0;
  for (const Vec2& p : points) {
    const Vec2 d = p - viewpoint;
    const double a = wrap_angle(std::atan2(d.y(), d.x()) - ref);
    lo = std::min(lo, a);
    hi = std::max(hi, a);
    if (d.norm() < rho) {
      rho = d.norm();
      nearest = a;
    }
  }
  if (points.size() <= 2) return extent_circle(viewpoint, ref + 0.5 * (lo + hi), rho, 0.5 * (hi - lo) + 0.5 * ray_spacing);
  const double delta = std::max(nearest - lo, hi - nearest) + 0.5 * ray_spacing;
  return extent_circle(viewpoint, ref + nearest, rho, delta);
}

}  // namespace

CircleEstimate estimate_circle(std::span<const Vec2> points, const Vec2& viewpoint, double ray_spacing,
                               double fit_tolerance, bool with_spread, int min_hits) {
  if (points.size() >= static_cast<std::size_t>(std::max(3, min_hits))) {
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
    const Eigen::LDLT<Eigen::Matrix3d> ldlt = A.ldlt();
    const Eigen::Vector3d x = ldlt.solve(b);
    const Vec2 c = mean - 0.5 * x.head<2>();
    const double r2 = 0.25 * x.head<2>().squaredNorm() - x.z();
    const double r = r2 > 0.0 ? std::sqrt(r2) : 0.0;
    // Accept only a fit that is well conditioned (finite, the circle not
    // absurdly larger than the arc, as on collinear hits, the viewpoint
    // outside it) and that the hits lie on: two merged obstacles or a corner
    // fit some circle, but not well.
    bool accept = std::isfinite(r) && r > 0.0 && r < 20.0 * std::max(spread, 1e-9) && (viewpoint - c).norm() > r;
    for (std::size_t i = 0; accept && i < points.size(); ++i)
      accept = std::fabs((points[i] - c).norm() - r) <= fit_tolerance;
    if (accept) {
      if (!with_spread) return {c, r, true};
      // A hit moved by e along the radius moves its residual by 2 r e, so the
      // (D, E, F) of the fit spread as (2 r)^2 A^-1 per unit variance, and the
      // centre, mean - (D, E) / 2, as r^2 times A^-1's upper-left block.
      const Eigen::Matrix3d inverse = ldlt.solve(Eigen::Matrix3d::Identity());
      return {c, r, true, r2 * inverse.topLeftCorner<2, 2>()};
    }
  }
  return from_extent(points, viewpoint, ray_spacing);
}

CircleEstimate enclosing_circle(std::span<const Vec2> points) {
  Vec2 lo = points[0], hi = points[0];
  for (const Vec2& p : points) lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
  const Vec2 centre = 0.5 * (lo + hi);
  double radius = 0.0;
  for (const Vec2& p : points) radius = std::max(radius, (p - centre).norm());
  return {centre, radius, false};
}

}  // namespace starling
