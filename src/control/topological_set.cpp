#include "starling/control/topological_set.hpp"

#include <algorithm>
#include <cassert>
#include <utility>

namespace starling {

std::span<const NeighbourBroadcast> nearest_neighbours(const Vec3& qi, std::span<const NeighbourBroadcast> neighbours,
                                                       double R, int k, TopologicalBuffer& buffer) {
  assert(k >= 1 && k <= kMaxTopologicalNeighbours);
  // The best k so far as (squared distance, input index), nearest first; an
  // insertion sort, as k is small and the input is not.
  std::array<std::pair<double, std::size_t>, kMaxTopologicalNeighbours> best;
  std::size_t count = 0;
  const auto cap = static_cast<std::size_t>(k);
  const double R2 = R * R;
  for (std::size_t j = 0; j < neighbours.size(); ++j) {
    const double r2 = (neighbours[j].q - qi).squaredNorm();
    if (r2 > R2) continue;
    if (count == cap && r2 >= best[count - 1].first) continue;  // not nearer than the k-th: ties keep the smaller id
    std::size_t slot = count < cap ? count++ : count - 1;
    while (slot > 0 && best[slot - 1].first > r2) {
      best[slot] = best[slot - 1];
      --slot;
    }
    best[slot] = {r2, j};
  }
  std::sort(best.begin(), best.begin() + static_cast<std::ptrdiff_t>(count),
            [](const auto& a, const auto& b) { return a.second < b.second; });
  for (std::size_t m = 0; m < count; ++m) buffer[m] = neighbours[best[m].second];
  return {buffer.data(), count};
}

}  // namespace starling
