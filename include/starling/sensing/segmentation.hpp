#pragma once
// Segmentation of one scan into clusters (docs/MODEL.md, Sensing): returned
// rays that are neighbours in the fan (next column in the same ring, or the
// same column in the next ring) join when their hit points are closer than an
// adaptive breakpoint gap. Nothing but ranges and the fan's geometry is used.

#include <algorithm>
#include <cstdint>
#include <span>
#include <vector>

#include "starling/common/math.hpp"
#include "starling/sensing/ray_fan.hpp"

namespace starling {

struct SegmentationParams {
  double fixed_gap = 0.5;       ///< m
  double incidence = kPi / 6;   ///< rad, shallowest surface incidence that stays connected
  double range_noise = 0.0;     ///< m, sigma; 3 sigma is added to the gap
};

/// Gap (m) below which two neighbouring hits at ranges ra, rb, `step` rad
/// apart, join: the adaptive breakpoint detector (Borges and Aldon 2004),
/// fixed_gap + r_min sin(step) / sin(incidence - step) + 3 sigma; one object
/// per fixed step, so its sines are computed once per scan.
class BreakpointGap {
 public:
  BreakpointGap(const SegmentationParams& p, double step);
  double operator()(double ra, double rb) const { return fixed_ + std::min(ra, rb) * sin_step_ / sin_spare_ + noise_; }

 private:
  double fixed_, noise_, sin_step_, sin_spare_ = 1.0;
};

/// Labels each ray with its cluster (0, 1, ... in order of each cluster's
/// first ray) or -1 for no return; returns the number of clusters.
/// `points` are the world-frame hit points (unused where ranges[r] is not finite).
int segment_scan(const RayFan& fan, std::span<const double> ranges, std::span<const Vec3> points,
                 const SegmentationParams& params, std::vector<int>& labels);

/// Scratch of split_overhangs, kept so that a step does not allocate.
struct OverhangScratch {
  std::vector<double> tilt;         ///< per cluster, the |elevation| of its ring nearest level
  std::vector<int> columns;         ///< per cluster, its overhang's columns, then 1 + the last one, then its label
  std::vector<double> reach;        ///< per ray, the hit's horizontal distance
  std::vector<std::uint8_t> marked; ///< per ray, an overhang hit
  void reserve(std::size_t rays) {
    tilt.reserve(rays), columns.reserve(2 * rays), reach.reserve(rays), marked.reserve(rays);
  }
};

/// Splits each cluster's overhang into a cluster of its own, numbered from
/// `clusters` on; returns the new count. Perception reads a cluster's shape
/// from its ring nearest level, so an obstacle above or below the UAV that
/// touches one at its altitude (a box over a wall's edge, an eave) would
/// vanish into it. Its hits are those nearer the sensor, horizontally, than
/// the cluster's nearest-level hit in their column by more than fixed_gap +
/// 3 range_noise; in a column with none (a lost return, or a column that
/// passes beneath), those with no hit of any cluster within that gap of their
/// distance on the far side of level in the column, nor a nearest-level hit
/// of the next columns within the gap that joins neighbouring hits. Only an
/// overhang that spans three columns or more is split off.
int split_overhangs(const RayFan& fan, std::span<const double> ranges, std::span<const Vec3> points,
                    const Vec3& origin, const SegmentationParams& params, int clusters, std::vector<int>& labels,
                    OverhangScratch& scratch);

}  // namespace starling
