#include "starling/sim/neighbour_grid.hpp"

#include <algorithm>
#include <cmath>

namespace starling {

std::uint64_t NeighbourGrid::pack(std::int64_t x, std::int64_t y, std::int64_t z) {
  // 21 bits per axis, offset to be non-negative: +-1e6 cells covers any scenario.
  constexpr std::int64_t off = 1 << 20;
  auto c = [](std::int64_t v) { return static_cast<std::uint64_t>(std::clamp<std::int64_t>(v + off, 0, (1 << 21) - 1)); };
  return (c(x) << 42) | (c(y) << 21) | c(z);
}

std::uint64_t NeighbourGrid::key_of(const Vec3& p) const {
  return pack(static_cast<std::int64_t>(std::floor(p.x() / cell_)), static_cast<std::int64_t>(std::floor(p.y() / cell_)),
              static_cast<std::int64_t>(std::floor(p.z() / cell_)));
}

void NeighbourGrid::build(std::span<const Vec3> points) {
  points_ = points;
  entries_.resize(points.size());
  for (std::size_t i = 0; i < points.size(); ++i) entries_[i] = {key_of(points[i]), static_cast<int>(i)};
  std::sort(entries_.begin(), entries_.end(),
            [](const Entry& a, const Entry& b) { return a.key != b.key ? a.key < b.key : a.id < b.id; });
}

std::pair<std::size_t, std::size_t> NeighbourGrid::cell_range(std::uint64_t key) const {
  auto lo = std::lower_bound(entries_.begin(), entries_.end(), key, [](const Entry& e, std::uint64_t k) { return e.key < k; });
  auto hi = lo;
  while (hi != entries_.end() && hi->key == key) ++hi;
  return {static_cast<std::size_t>(lo - entries_.begin()), static_cast<std::size_t>(hi - entries_.begin())};
}

void NeighbourGrid::query(int i, double radius, std::vector<int>& out) const {
  out.clear();
  const Vec3& p = points_[static_cast<std::size_t>(i)];
  const std::int64_t cx = static_cast<std::int64_t>(std::floor(p.x() / cell_));
  const std::int64_t cy = static_cast<std::int64_t>(std::floor(p.y() / cell_));
  const std::int64_t cz = static_cast<std::int64_t>(std::floor(p.z() / cell_));
  const double r2 = radius * radius;
  for (std::int64_t dx = -1; dx <= 1; ++dx)
    for (std::int64_t dy = -1; dy <= 1; ++dy)
      for (std::int64_t dz = -1; dz <= 1; ++dz) {
        auto [lo, hi] = cell_range(pack(cx + dx, cy + dy, cz + dz));
        for (std::size_t e = lo; e < hi; ++e) {
          const int j = entries_[e].id;
          if (j != i && (points_[static_cast<std::size_t>(j)] - p).squaredNorm() <= r2) out.push_back(j);
        }
      }
  std::sort(out.begin(), out.end());
}


}  // namespace starling
