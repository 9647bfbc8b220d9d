#pragma once
// Segmentation of one scan into clusters (docs/MODEL.md, Sensing): returned
// rays that are neighbours in the fan (next column in the same ring, or the
// same column in the next ring) join when their hit points are closer than an
// adaptive breakpoint gap. Nothing but ranges and the fan's geometry is used.

#include <algorithm>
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

}  // namespace starling
