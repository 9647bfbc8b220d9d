#pragma once
// The oracle sensor: the same estimate structure as the ray-cast perception,
// built from ground truth. For comparison runs and tests only.

#include <span>
#include <vector>

#include "starling/sensing/obstacle_estimate.hpp"
#include "starling/world/obstacle_spec.hpp"

namespace starling {

/// Every obstacle whose surface is within `range` of `position`, with its true
/// centre, cross-section radius at the UAV's altitude, horizontal velocity and
/// vertical span at time t. Sorted by obstacle index. For a UAV above or
/// below an obstacle the radius is the widest cross-section's (the prism then
/// holds the obstacle). A mesh (not round) is its nearest point at the UAV's
/// altitude (or the altitude within the mesh nearest it): a circle of radius
/// kChainLinkRadius whose near side touches that point, the same size as the
/// chain links ray-cast perception makes of walls. The ground is never
/// an estimate (the UAV knows its height; docs/MODEL.md, Sensing).
void oracle_estimates(std::span<const ObstacleSpec> obstacles, double t, const Vec3& position, double range,
                      std::vector<ObstacleEstimate>& out);

}  // namespace starling
