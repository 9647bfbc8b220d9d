#pragma once
// Verlet neighbour lists: who is within `radius` of whom, step after step,
// without searching the grid at every step. Each point keeps the ids within
// radius + skin found at the last build; while no point's move since then
// differs from the mean move by more than skin / 2, no pair's distance has
// changed by more than the skin, so every pair within `radius` is still there,
// so a query only filters its list by the exact distance. The result is the
// same as NeighbourGrid::query's (same ids, ascending, same distance test),
// so outputs do not depend on when the lists were rebuilt.

#include <cstddef>
#include <span>
#include <vector>

#include "starling/common/math.hpp"
#include "starling/sim/neighbour_grid.hpp"

namespace starling {

class NeighbourLists {
 public:
  /// `room`: ids reserved per list up front, so steady steps do not allocate.
  NeighbourLists(double radius, double skin, std::size_t count, std::size_t room);

  /// Starts a step at these positions (index = id, the same count every step).
  /// Returns true if the lists must be rebuilt: then refill(i) for every i,
  /// in any order or in parallel, before any query.
  bool begin_step(std::span<const Vec3> points);
  /// Rebuilds point i's list (after begin_step returned true).
  void refill(std::size_t i);
  /// Ids j != i with |p_j - p_i| <= radius, ascending; returns the least
  /// |p_j - p_i|^2 of them (+inf if none).
  double query(std::size_t i, std::vector<int>& out) const;
  /// Every id in the grid's cell order at the last build: nearby points
  /// together (less so as they move on), for work that groups points by place.
  std::span<const int> build_order() const { return order_; }

 private:
  double radius_, skin_;
  NeighbourGrid grid_;
  std::span<const Vec3> points_;
  std::vector<Vec3> built_at_;  // positions at the last build; empty before the first
  std::vector<std::vector<int>> lists_;
  std::vector<int> order_;
};

}  // namespace starling
