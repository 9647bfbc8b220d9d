#include "starling/sensing/wall_chain.hpp"

#include <algorithm>
#include <cmath>

namespace starling {

void sort_by_bearing(std::span<const Vec2> points, const Vec2& viewpoint, std::vector<Vec2>& sorted) {
  sorted.assign(points.begin(), points.end());
  if (points.empty()) return;
  // Bearings relative to the first hit, unwrapped: a cluster may straddle +-pi.
  const Vec2 d0 = points[0] - viewpoint;
  const double ref = std::atan2(d0.y(), d0.x());
  auto bearing = [&](const Vec2& p) {
    const Vec2 d = p - viewpoint;
    return wrap_angle(std::atan2(d.y(), d.x()) - ref);
  };
  // std::sort, not stable_sort: no buffer to allocate in a step; ties (same
  // bearing) broken by position, so the order is still deterministic.
  std::sort(sorted.begin(), sorted.end(), [&](const Vec2& a, const Vec2& b) {
    const double ba = bearing(a), bb = bearing(b);
    if (ba != bb) return ba < bb;
    return a.x() != b.x() ? a.x() < b.x() : a.y() < b.y();
  });
}

namespace {

/// Straight pieces Douglas-Peucker needs over sorted[lo..hi] to stay within tolerance.
int pieces(std::span<const Vec2> sorted, std::size_t lo, std::size_t hi, double tolerance) {
  const Vec2 a = sorted[lo], ab = sorted[hi] - a;
  const double len = ab.norm();
  double worst = 0.0;
  std::size_t split = lo;
  for (std::size_t i = lo + 1; i < hi; ++i) {
    const Vec2 ap = sorted[i] - a;
    const double d = len > 0.0 ? std::fabs(ab.x() * ap.y() - ab.y() * ap.x()) / len : ap.norm();
    if (d > worst) worst = d, split = i;
  }
  if (worst <= tolerance) return 1;
  return pieces(sorted, lo, split, tolerance) + pieces(sorted, split, hi, tolerance);
}

}  // namespace

bool is_polygonal(std::span<const Vec2> sorted, double tolerance) {
  if (sorted.size() < 3 || (sorted.back() - sorted.front()).norm() < kMinWallSpan) return false;
  return 3 * pieces(sorted, 0, sorted.size() - 1, tolerance) <= static_cast<int>(sorted.size());
}

void append_chain(std::span<const Vec2> sorted, std::vector<ClusterMeasurement>& out) {
  std::size_t first = 0;
  while (first < sorted.size()) {
    std::size_t end = first + 1;
    while (end < sorted.size() && (sorted[end] - sorted[first]).norm() <= 2.0 * kChainLinkRadius) ++end;
    Vec2 centre = Vec2::Zero();
    for (std::size_t i = first; i < end; ++i) centre += sorted[i];
    centre /= static_cast<double>(end - first);
    double radius = 0.0;
    for (std::size_t i = first; i < end; ++i) radius = std::max(radius, (sorted[i] - centre).norm());
    ClusterMeasurement link;
    link.circle = {centre, radius, false};
    link.hits = static_cast<int>(end - first);
    out.push_back(link);
    first = end;
  }
}

}  // namespace starling
