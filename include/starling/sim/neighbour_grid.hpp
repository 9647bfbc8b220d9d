#pragma once
// Uniform-grid neighbour search: all pairs within `radius` without testing
// all pairs. Shared by the radio model, the metrics and anything else that
// needs "who is near whom". Results are sorted by id, so they never depend
// on the grid's internal order.

#include <cstdint>
#include <span>
#include <vector>

#include "starling/common/math.hpp"

namespace starling {

class NeighbourGrid {
 public:
  /// Queries may use any radius up to `max_radius` (m). Cells are half of it:
  /// a query scans 5 x 5 columns of 5 cells and skips those out of reach, about
  /// 2.5x the sphere's volume instead of 6.4x with cells of the full radius.
  explicit NeighbourGrid(double max_radius) : cell_(0.5 * max_radius) {}

  /// Rebuilds the grid over these points (index = id).
  void build(std::span<const Vec3> points);
  /// Ids j != i with |p_j - p_i| <= radius (radius <= max_radius), ascending.
  void query(int i, double radius, std::vector<int>& out) const;
  /// Every id, cell by cell (points of one cell, and of neighbouring cells
  /// along the last axis, next to each other).
  void ids_in_cell_order(std::vector<int>& out) const;

 private:
  struct Entry {
    std::uint64_t key;
    int id;
  };
  static std::uint64_t pack(std::int64_t x, std::int64_t y, std::int64_t z);

  double cell_;
  std::span<const Vec3> points_;
  std::vector<Entry> entries_;     // sorted by (key, id)
  std::vector<Vec3> sorted_;       // points in entry order: the query's scans are contiguous
  std::vector<std::uint64_t> cell_keys_;   // distinct keys, ascending
  std::vector<std::uint32_t> cell_start_;  // entries of cell_keys_[c]: [cell_start_[c], cell_start_[c + 1])
};

}  // namespace starling
