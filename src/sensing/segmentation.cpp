#include "starling/sensing/segmentation.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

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

int split_overhangs(const RayFan& fan, std::span<const double> ranges, std::span<const Vec3> points,
                    const Vec3& origin, const SegmentationParams& params, int clusters, std::vector<int>& labels,
                    OverhangScratch& scratch) {
  const int columns = fan.columns(), rings = fan.rings();
  if (rings < 2 || clusters == 0) return clusters;
  const auto& rays = fan.rays();
  const std::size_t n = fan.size();
  const auto k = static_cast<std::size_t>(clusters);
  std::vector<double>& tilt = scratch.tilt;
  std::vector<double>& reach = scratch.reach;
  tilt.assign(k, kPi);
  reach.assign(n, 0.0);
  const Vec2 here = horizontal(origin);
  for (std::size_t r = 0; r < n; ++r)
    if (labels[r] >= 0) {
      double& best = tilt[static_cast<std::size_t>(labels[r])];
      best = std::min(best, std::fabs(rays[r].elevation));
      reach[r] = (horizontal(points[r]) - here).norm();
    }
  auto level_ring = [&](std::size_t r, int label) {
    return std::fabs(rays[r].elevation) == tilt[static_cast<std::size_t>(label)];
  };
  // The cluster's cross-section nearest level in column c: its nearest such hit (infinite: none).
  auto level = [&](int label, int c) {
    double nearest = std::numeric_limits<double>::infinity();
    for (int ring = 0; ring < rings; ++ring) {
      const auto o = static_cast<std::size_t>(ring * columns + c);
      if (labels[o] == label && level_ring(o, label)) nearest = std::min(nearest, reach[o]);
    }
    return nearest;
  };
  const double in_column = params.fixed_gap + 3.0 * params.range_noise;
  const BreakpointGap across(params, fan.azimuth_step());
  const bool wraps = fan.wraps() && columns > 1;
  // Whether ray r (column c) lies under or over the cluster instead of on its cross-section.
  auto overhangs = [&](std::size_t r, int c, int label) {
    const double d = reach[r];
    const double here_level = level(label, c);
    if (std::isfinite(here_level)) return d < here_level - in_column;
    // No level hit here: a lost return (dropout), or a column that passes
    // beneath. A surface that reaches down to the level ring would be hit on
    // the far side of level in this column at the same distance, or on the
    // level ring of the next columns within the gap that joins neighbouring
    // hits; whichever cluster those hits fell in (a lost return can cut one).
    for (int ring = 0; ring < rings; ++ring) {
      const auto o = static_cast<std::size_t>(ring * columns + c);
      if (std::isfinite(ranges[o]) && rays[o].elevation * rays[r].elevation < 0.0 && std::fabs(reach[o] - d) <= in_column)
        return false;
    }
    const double best = tilt[static_cast<std::size_t>(label)];
    for (int next : {c > 0 ? c - 1 : (wraps ? columns - 1 : -1), c + 1 < columns ? c + 1 : (wraps ? 0 : -1)}) {
      if (next < 0) continue;
      for (int ring = 0; ring < rings; ++ring) {
        const auto o = static_cast<std::size_t>(ring * columns + next);
        if (std::isfinite(ranges[o]) && std::fabs(rays[o].elevation) == best &&
            std::fabs(reach[o] - d) <= across(d, reach[o]))
          return false;
      }
    }
    return true;
  };
  // An overhang spans kMinColumns columns or more: lost level returns leave a
  // column or two without support now and then, three at once almost never
  // (measured under 3 % dropout: docs/MODEL.md, Sensing, "Overhangs").
  constexpr int kMinColumns = 3;
  // Per cluster: the columns with overhang hits, and 1 + the last such column;
  // then, reusing the second half, the label of its overhang.
  std::vector<int>& columns_of = scratch.columns;
  columns_of.assign(2 * k, 0);
  std::vector<std::uint8_t>& marked = scratch.marked;
  marked.assign(n, 0);
  bool any = false;
  for (int c = 0; c < columns; ++c)
    for (int ring = 0; ring < rings; ++ring) {
      const auto r = static_cast<std::size_t>(ring * columns + c);
      const int label = labels[r];
      if (label < 0 || level_ring(r, label) || !overhangs(r, c, label)) continue;
      marked[r] = 1;
      any = true;
      int& last = columns_of[k + static_cast<std::size_t>(label)];
      if (last != c + 1) ++columns_of[static_cast<std::size_t>(label)], last = c + 1;
    }
  if (!any) return clusters;
  const auto split = columns_of.begin() + static_cast<std::ptrdiff_t>(k);
  std::fill(split, columns_of.end(), -1);
  // In column order, so the new labels ascend with each overhang's first column.
  for (int c = 0; c < columns; ++c)
    for (int ring = 0; ring < rings; ++ring) {
      const auto r = static_cast<std::size_t>(ring * columns + c);
      if (!marked[r] || columns_of[static_cast<std::size_t>(labels[r])] < kMinColumns) continue;
      int& into = split[labels[r]];
      if (into < 0) into = clusters++;
      labels[r] = into;
    }
  return clusters;
}

}  // namespace starling
