#include "starling/sensing/vertical_extent.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace starling {

namespace {

constexpr double kOpen = std::numeric_limits<double>::infinity();

/// Height at horizontal distance s below which (up = +1; above which, up =
/// -1) the obstacle hit at s by a ray of the same column must lie, judged by
/// its neighbour ray `beside`: that ray did not meet the obstacle at s, so it
/// passed over (under) it there, and, pointing level or down (up), it stays
/// below (above) that height beyond s, up to where it returned a hit or
/// reached its range (a hit of the same cluster is bounded in its turn; an
/// obstacle that continues behind another one is taken to end there).
/// Open when `beside` says nothing of beyond s: it points up (down), so a top
/// (bottom) farther back could rise (sink) past it; or it could not reach s.
double bound_from(const RayFan& fan, std::span<const double> ranges, std::size_t beside, double s, double z0,
                  double range, double tolerance, int up) {
  const RayFan::Ray& ray = fan.rays()[beside];
  if (up * ray.elevation > 0.0) return up * kOpen;
  const double reach = (std::isfinite(ranges[beside]) ? ranges[beside] + tolerance : range) * ray.cos_el;
  if (s > reach) return up * kOpen;
  return z0 + s * ray.tan_el;
}

}  // namespace

void vertical_extents(const RayFan& fan, std::span<const double> ranges, std::span<const Vec3> points,
                      std::span<const int> labels, int clusters, const Vec3& origin, double range,
                      double tolerance, std::vector<VerticalExtent>& out) {
  out.assign(static_cast<std::size_t>(clusters), {kOpen, -kOpen});
  const std::size_t columns = static_cast<std::size_t>(fan.columns());
  const int top_ring = fan.rings() - 1;
  for (std::size_t r = 0; r < fan.size(); ++r) {
    if (labels[r] < 0) continue;
    VerticalExtent& x = out[static_cast<std::size_t>(labels[r])];
    const Vec3& p = points[r];
    const double s = (p.head<2>() - origin.head<2>()).norm();
    const int ring = fan.rays()[r].ring;
    const double above =
        ring == top_ring ? kOpen : bound_from(fan, ranges, r + columns, s, origin.z(), range, tolerance, 1);
    const double below =
        ring == 0 ? -kOpen : bound_from(fan, ranges, r - columns, s, origin.z(), range, tolerance, -1);
    x.top = std::max({x.top, p.z(), above});
    x.bottom = std::min({x.bottom, p.z(), below});
  }
}

}  // namespace starling
