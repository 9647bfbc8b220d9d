#include "starling/sensing/segmentation.hpp"

#include <algorithm>
#include <cmath>

namespace starling {

BreakpointGap::BreakpointGap(const SegmentationParams& p, double step)
    : fixed_(p.fixed_gap), noise_(3.0 * p.range_noise), sin_step_(std::sin(step)) {
  // A fan coarser than the incidence would make the denominator vanish; 5 deg keeps it finite.
  sin_spare_ = std::sin(std::max(p.incidence - step, 5.0 * kPi / 180.0));
}

namespace {

int find_root(std::vector<int>& parent, int i) {
  while (parent[static_cast<std::size_t>(i)] != i) {
    parent[static_cast<std::size_t>(i)] = parent[static_cast<std::size_t>(parent[static_cast<std::size_t>(i)])];
    i = parent[static_cast<std::size_t>(i)];
  }
  return i;
}

void join(std::vector<int>& parent, int a, int b) {
  a = find_root(parent, a);
  b = find_root(parent, b);
  if (a != b) parent[static_cast<std::size_t>(std::max(a, b))] = std::min(a, b);  // root = lowest ray
}

}  // namespace

int segment_scan(const RayFan& fan, std::span<const double> ranges, std::span<const Vec3> points,
                 const SegmentationParams& params, std::vector<int>& labels) {
  const int n = static_cast<int>(fan.size());
  const int columns = fan.columns(), rings = fan.rings();
  // Union-find over ray indices; the labels vector doubles as the parent array.
  labels.resize(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) labels[static_cast<std::size_t>(i)] = i;
  auto returned = [&](int i) { return std::isfinite(ranges[static_cast<std::size_t>(i)]); };
  const BreakpointGap across(params, fan.azimuth_step()), along(params, fan.elevation_step());
  auto link = [&](int a, int b, const BreakpointGap& gap) {
    if (!returned(a) || !returned(b)) return;
    const double ra = ranges[static_cast<std::size_t>(a)], rb = ranges[static_cast<std::size_t>(b)];
    if ((points[static_cast<std::size_t>(a)] - points[static_cast<std::size_t>(b)]).norm() <= gap(ra, rb))
      join(labels, a, b);
  };
  for (int ring = 0; ring < rings; ++ring) {
    for (int c = 0; c < columns; ++c) {
      const int i = ring * columns + c;
      if (!returned(i)) continue;
      if (c + 1 < columns) link(i, i + 1, across);
      else if (fan.wraps() && columns > 1) link(i, ring * columns, across);
      if (ring + 1 < rings) link(i, i + columns, along);
    }
  }
  // Roots are the lowest ray of each cluster: resolve every ray to its root,
  // then number roots in ray order; a ray's root precedes it, so its number
  // is known by the time the ray is reached.
  for (int i = 0; i < n; ++i)
    if (returned(i)) labels[static_cast<std::size_t>(i)] = find_root(labels, i);
  int clusters = 0;
  for (int i = 0; i < n; ++i) {
    auto& label = labels[static_cast<std::size_t>(i)];
    if (!returned(i)) label = -1;
    else if (label == i) label = clusters++;
    else label = labels[static_cast<std::size_t>(label)];
  }
  return clusters;
}

}  // namespace starling
