#pragma once
// The heights between which each cluster's obstacle may lie (docs/MODEL.md,
// Sensing, "Vertical extent"), from the ranges alone: the highest and lowest
// hits, widened to where a level or downward ray above a hit passed over the
// obstacle (a level or upward ray below one, under it), and open where no
// ray can tell: a hit on the outermost ring, a ray beside it that points the
// other way, or that stopped short of the hit (out of range, or on something
// nearer). So an obstacle below the
// UAV gets a top, one above it a bottom, and one level with it stays a tall
// column (A13), as before.

#include <span>
#include <vector>

#include "starling/common/math.hpp"
#include "starling/sensing/ray_fan.hpp"

namespace starling {

/// out[c] for each of `clusters` clusters of `labels` (segment_scan's). The
/// scan was taken from `origin` with rays of length `range`; a ray that
/// returned less than `tolerance` (m, the range noise's slack) nearer than a
/// hit beside it counts as having reached it.
void vertical_extents(const RayFan& fan, std::span<const double> ranges, std::span<const Vec3> points,
                      std::span<const int> labels, int clusters, const Vec3& origin, double range, double tolerance,
                      std::vector<VerticalExtent>& out);

}  // namespace starling
