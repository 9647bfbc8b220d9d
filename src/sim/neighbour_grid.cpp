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

namespace {
std::int64_t cell_index(double v, double cell) { return static_cast<std::int64_t>(std::floor(v / cell)); }
}  // namespace

void NeighbourGrid::build(std::span<const Vec3> points) {
  points_ = points;
  entries_.resize(points.size());
  for (std::size_t i = 0; i < points.size(); ++i) {
    const Vec3& p = points[i];
    entries_[i] = {pack(cell_index(p.x(), cell_), cell_index(p.y(), cell_), cell_index(p.z(), cell_)), static_cast<int>(i)};
  }
  std::sort(entries_.begin(), entries_.end(),
            [](const Entry& a, const Entry& b) { return a.key != b.key ? a.key < b.key : a.id < b.id; });
  sorted_.resize(entries_.size());
  // At most one cell per point: room for that once, so no later build allocates.
  if (cell_keys_.capacity() < points.size()) cell_keys_.reserve(points.size()), cell_start_.reserve(points.size() + 1);
  cell_keys_.clear();
  cell_start_.clear();
  for (std::size_t e = 0; e < entries_.size(); ++e) {
    sorted_[e] = points[static_cast<std::size_t>(entries_[e].id)];
    if (e == 0 || entries_[e].key != entries_[e - 1].key) {
      cell_keys_.push_back(entries_[e].key);
      cell_start_.push_back(static_cast<std::uint32_t>(e));
    }
  }
  cell_start_.push_back(static_cast<std::uint32_t>(entries_.size()));
}

void NeighbourGrid::ids_in_cell_order(std::vector<int>& out) const {
  out.resize(entries_.size());
  for (std::size_t e = 0; e < entries_.size(); ++e) out[e] = entries_[e].id;
}

namespace {

/// Merges the ascending runs out[bounds[r], bounds[r + 1]) into one ascending
/// sequence, pairwise and bottom-up: ~n log2(runs) moves, cheaper than a sort.
void merge_runs(std::vector<int>& out, std::vector<std::size_t>& bounds, std::vector<int>& buffer) {
  while (bounds.size() > 2) {
    buffer.resize(out.size());
    std::size_t kept = 0;
    for (std::size_t r = 0; r + 1 < bounds.size(); r += 2) {
      const std::size_t lo = bounds[r], mid = bounds[r + 1], hi = r + 2 < bounds.size() ? bounds[r + 2] : mid;
      std::merge(out.begin() + static_cast<std::ptrdiff_t>(lo), out.begin() + static_cast<std::ptrdiff_t>(mid),
                 out.begin() + static_cast<std::ptrdiff_t>(mid), out.begin() + static_cast<std::ptrdiff_t>(hi),
                 buffer.begin() + static_cast<std::ptrdiff_t>(lo));
      bounds[kept++] = lo;
    }
    bounds[kept++] = out.size();
    bounds.resize(kept);
    out.swap(buffer);
  }
}

}  // namespace

void NeighbourGrid::query(int i, double radius, std::vector<int>& out) const {
  out.clear();
  const Vec3& p = points_[static_cast<std::size_t>(i)];
  const std::int64_t cx = cell_index(p.x(), cell_), cy = cell_index(p.y(), cell_), cz = cell_index(p.z(), cell_);
  const double r2 = radius * radius;
  constexpr std::int64_t reach = 2;  // cells of half the maximum radius
  // Per-axis distance from p to the slab of cell index c + d (0 for d = 0).
  auto gap = [&](double v, std::int64_t c, std::int64_t d) {
    if (d < 0) return v - static_cast<double>(c + d + 1) * cell_;
    if (d > 0) return static_cast<double>(c + d) * cell_ - v;
    return 0.0;
  };
  // Each cell's entries are ascending ids: collect them as runs, then merge.
  thread_local std::vector<std::size_t> runs;
  thread_local std::vector<int> buffer;
  if (buffer.capacity() < points_.size()) {  // the most a query can return, and the most cells it can scan
    buffer.reserve(points_.size());
    runs.reserve(std::size_t{(2 * reach + 1) * (2 * reach + 1) * (2 * reach + 1)} + 1);
  }
  runs.assign(1, 0);
  for (std::int64_t dx = -reach; dx <= reach; ++dx) {
    const double gx = gap(p.x(), cx, dx);
    if (gx * gx > r2) continue;
    for (std::int64_t dy = -reach; dy <= reach; ++dy) {
      const double gy = gap(p.y(), cy, dy);
      if (gx * gx + gy * gy > r2) continue;  // the whole column is out of reach
      // The column's cells (z = cz - reach .. cz + reach) have consecutive keys: one search.
      const std::uint64_t lo_key = pack(cx + dx, cy + dy, cz - reach), hi_key = pack(cx + dx, cy + dy, cz + reach);
      auto c = std::lower_bound(cell_keys_.begin(), cell_keys_.end(), lo_key);
      for (; c != cell_keys_.end() && *c <= hi_key; ++c) {
        const auto dz = static_cast<std::int64_t>(*c & 0x1FFFFF) - static_cast<std::int64_t>(pack(0, 0, cz) & 0x1FFFFF);
        const double gz = gap(p.z(), cz, dz);
        if (gx * gx + gy * gy + gz * gz > r2) continue;
        const auto k = static_cast<std::size_t>(c - cell_keys_.begin());
        // Branch-free append: in a dense flock about half the candidates pass,
        // so a branch per candidate would be mispredicted constantly.
        const std::size_t before = out.size();
        out.resize(before + (cell_start_[k + 1] - cell_start_[k]));
        std::size_t n = before;
        for (std::uint32_t e = cell_start_[k]; e < cell_start_[k + 1]; ++e) {
          const int id = entries_[e].id;
          out[n] = id;
          n += static_cast<std::size_t>(((sorted_[e] - p).squaredNorm() <= r2) & (id != i));
        }
        out.resize(n);
        if (n > before) runs.push_back(n);
      }
    }
  }
  merge_runs(out, runs, buffer);
}

}  // namespace starling
