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

/// The point of sorted(lo..hi) farthest from the chord sorted[lo]-sorted[hi], and its distance.
std::pair<std::size_t, double> farthest_from_chord(std::span<const Vec2> sorted, std::size_t lo, std::size_t hi) {
  const Vec2 a = sorted[lo], ab = sorted[hi] - a;
  const double len = ab.norm();
  double worst = 0.0;
  std::size_t split = lo;
  for (std::size_t i = lo + 1; i < hi; ++i) {
    const Vec2 ap = sorted[i] - a;
    const double d = len > 0.0 ? std::fabs(ab.x() * ap.y() - ab.y() * ap.x()) / len : ap.norm();
    if (d > worst) worst = d, split = i;
  }
  return {split, worst};
}

/// Appends, in order, the inner vertices of the Douglas-Peucker polyline over
/// sorted[lo..hi] that stays within tolerance.
void inner_vertices(std::span<const Vec2> sorted, std::size_t lo, std::size_t hi, double tolerance,
                    std::vector<std::size_t>& out) {
  const auto [split, worst] = farthest_from_chord(sorted, lo, hi);
  if (worst <= tolerance) return;
  inner_vertices(sorted, lo, split, tolerance, out);
  out.push_back(split);
  inner_vertices(sorted, split, hi, tolerance, out);
}

/// Unit normal of the piece a-b, on the viewpoint's side (toward the sensor).
Vec2 face_normal(const Vec2& a, const Vec2& b, const Vec2& centre, const Vec2& viewpoint) {
  const Vec2 along = b - a;
  const Vec2 toward = viewpoint - centre;
  if (along.norm() <= 1e-9) return toward.normalized();
  const Vec2 n = Vec2(-along.y(), along.x()).normalized();
  return n.dot(toward) >= 0.0 ? n : Vec2(-n);
}

}  // namespace

bool polyline_vertices(std::span<const Vec2> sorted, double tolerance, std::vector<std::size_t>& vertices) {
  if (sorted.size() < 3 || (sorted.back() - sorted.front()).norm() < kMinWallSpan) return false;
  vertices.assign(1, 0);
  inner_vertices(sorted, 0, sorted.size() - 1, tolerance, vertices);
  vertices.push_back(sorted.size() - 1);
  return true;
}

void append_chain(std::span<const Vec2> sorted, const Vec2& viewpoint, std::span<const std::size_t> vertices,
                  std::vector<ClusterMeasurement>& out) {
  std::size_t first = 0, piece = 0;
  while (first < sorted.size()) {
    std::size_t end = first + 1;
    while (end < sorted.size() && (sorted[end] - sorted[first]).norm() <= 2.0 * kChainLinkRadius) ++end;
    Vec2 centre = Vec2::Zero();
    for (std::size_t i = first; i < end; ++i) centre += sorted[i];
    centre /= static_cast<double>(end - first);
    double radius = 0.0;
    for (std::size_t i = first; i < end; ++i) radius = std::max(radius, (sorted[i] - centre).norm());
    // The face a link lies on: the polyline piece that holds its middle hit.
    const std::size_t middle = (first + end - 1) / 2;
    while (piece + 2 < vertices.size() && vertices[piece + 1] < middle) ++piece;
    ClusterMeasurement link;
    link.circle = {centre, radius, false};
    link.hits = static_cast<int>(end - first);
    link.face_normal = face_normal(sorted[vertices[piece]], sorted[vertices[piece + 1]], centre, viewpoint);
    out.push_back(link);
    first = end;
  }
}

}  // namespace starling
