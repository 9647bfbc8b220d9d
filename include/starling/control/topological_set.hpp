#pragma once
// Starlings' own interaction rule (Ballerini et al. 2008, PNAS): a bird
// coordinates with its k nearest neighbours, whatever their distance, not
// with every bird within a radius. docs/MODEL.md, "Topological interaction".

#include <array>
#include <span>

#include "starling/control/controller.hpp"

namespace starling {

/// The largest `controller.topological_neighbours`: the chosen set lives on the stack.
inline constexpr int kMaxTopologicalNeighbours = 64;

/// Room for one decision's topological neighbour set.
using TopologicalBuffer = std::array<NeighbourBroadcast, kMaxTopologicalNeighbours>;

/// The k nearest of `neighbours` within 3-D distance R of qi (k at most
/// kMaxTopologicalNeighbours), copied into `buffer` in the input's order (by
/// id). Of two at the same distance, the smaller id is kept. No allocation.
std::span<const NeighbourBroadcast> nearest_neighbours(const Vec3& qi, std::span<const NeighbourBroadcast> neighbours,
                                                       double R, int k, TopologicalBuffer& buffer);

}  // namespace starling
