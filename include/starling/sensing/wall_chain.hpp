#pragma once
// Obstacles that are not round (docs/MODEL.md, Sensing, "Walls and
// buildings"): a cluster that no circle fits, whose angular-extent circle
// would be huge, and whose hits lie on a few straight pieces (a long wall, a
// building seen edge-on) is described by a chain of small circles that cover
// its hits instead. Each link contains the
// hits it stands for, so its near side is never farther from the UAV than the
// real surface there, and by at most two link radii nearer.

#include <span>
#include <vector>

#include "starling/sensing/tracker.hpp"

namespace starling {

/// m: an extent circle wider than this is replaced by a chain. Larger than any
/// round obstacle's extent circle in the paper's scenarios (cylinders of at
/// most 10 m), whose outputs stay as they were.
inline constexpr double kMaxExtentRadius = 25.0;
/// m: a chain needs hits at least this far apart: a short run of nearly
/// collinear hits is as likely a small arc of a round obstacle.
inline constexpr double kMinWallSpan = 6.0;
/// m: hits within twice this of a link's first hit join the link.
inline constexpr double kChainLinkRadius = 1.0;

/// Whether a cluster's circle may be a wall's: unfitted and huge.
inline bool may_be_wall(const CircleEstimate& c) { return !c.fitted && c.radius > kMaxExtentRadius; }

/// `points` sorted by bearing from `viewpoint` into `sorted`.
void sort_by_bearing(std::span<const Vec2> points, const Vec2& viewpoint, std::vector<Vec2>& sorted);

/// Whether the hits (sorted by bearing) are enough for a chain: three or
/// more, spanning at least kMinWallSpan. If so, `vertices` gets the
/// Douglas-Peucker polyline within `tolerance` of them (indices into sorted).
bool polyline_vertices(std::span<const Vec2> sorted, double tolerance, std::vector<std::size_t>& vertices);

/// Whether that polyline is made of straight pieces, at most one per three
/// of its `hits`: flat faces are; arcs of round obstacles are not.
inline bool is_flat(std::span<const std::size_t> vertices, std::size_t hits) { return 3 * (vertices.size() - 1) <= hits; }

/// Appends to `out` the links of the chain over the hits (sorted by bearing):
/// runs spanning at most 2 kChainLinkRadius, each an (unfitted) circle at its
/// centroid through its farthest hit, with the normal of the polyline piece
/// it lies on (toward `viewpoint`; `vertices` from polyline_vertices): the
/// direction in which the tracker can see the face move.
void append_chain(std::span<const Vec2> sorted, const Vec2& viewpoint, std::span<const std::size_t> vertices,
                  std::vector<ClusterMeasurement>& out);

}  // namespace starling
