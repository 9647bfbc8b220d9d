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
  explicit NeighbourGrid(double cell_size) : cell_(cell_size) {}

  /// Rebuilds the grid over these points (index = id).
  void build(std::span<const Vec3> points);
  /// Ids j != i with |p_j - p_i| <= radius (radius <= cell size), ascending.
  void query(int i, double radius, std::vector<int>& out) const;

 private:
  struct Entry {
    std::uint64_t key;
    int id;
  };
  std::uint64_t key_of(const Vec3& p) const;
  static std::uint64_t pack(std::int64_t x, std::int64_t y, std::int64_t z);
  std::pair<std::size_t, std::size_t> cell_range(std::uint64_t key) const;

  double cell_;
  std::span<const Vec3> points_;
  std::vector<Entry> entries_;  // sorted by (key, id)
};

}  // namespace starling
