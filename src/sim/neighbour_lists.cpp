#include "starling/sim/neighbour_lists.hpp"

#include <algorithm>
#include <cassert>
#include <limits>

namespace starling {

NeighbourLists::NeighbourLists(double radius, double skin, std::size_t count, std::size_t room)
    : radius_(radius), skin_(skin), grid_(radius + skin), lists_(count) {
  for (std::vector<int>& l : lists_) l.reserve(room);
}

bool NeighbourLists::begin_step(std::span<const Vec3> points) {
  assert(points.size() == lists_.size());
  points_ = points;
  bool stale = built_at_.size() != points.size();
  if (!stale && !points.empty()) {
    // For any common shift c, a pair's distance has changed by at most
    // |d_i - d_j| <= |d_i - c| + |d_j - c| (d: the moves since the build), so
    // the lists hold while every move less the mean move stays below skin / 2:
    // a flock that flies on together keeps its lists.
    Vec3 mean = Vec3::Zero();
    for (std::size_t i = 0; i < points.size(); ++i) mean += points[i] - built_at_[i];
    mean /= static_cast<double>(points.size());
    const double half = 0.5 * skin_ * (1.0 - 1e-9);  // below skin / 2: rounding cannot lose a pair at the edge
    const double limit2 = half * half;
    for (std::size_t i = 0; !stale && i < points.size(); ++i)
      stale = (points[i] - built_at_[i] - mean).squaredNorm() > limit2;
  }
  if (!stale) return false;
  built_at_.assign(points.begin(), points.end());
  grid_.build(built_at_);
  grid_.ids_in_cell_order(order_);
  return true;
}

void NeighbourLists::refill(std::size_t i) { grid_.query(static_cast<int>(i), radius_ + skin_, lists_[i]); }

double NeighbourLists::query(std::size_t i, std::vector<int>& out) const {
  // Branch-free: about a third of a list lies in the skin, at random, so a
  // branch on the distance test is mispredicted often.
  const std::vector<int>& list = lists_[i];
  out.resize(list.size());
  const Vec3 p = points_[i];
  const double r2 = radius_ * radius_;
  constexpr double kNone = std::numeric_limits<double>::infinity();
  double nearest2 = kNone;
  std::size_t kept = 0;
  for (int j : list) {
    const double d2 = (points_[static_cast<std::size_t>(j)] - p).squaredNorm();
    const bool within = d2 <= r2;
    out[kept] = j;
    kept += within ? 1 : 0;
    nearest2 = std::min(nearest2, within ? d2 : kNone);
  }
  out.resize(kept);
  return nearest2;
}

}  // namespace starling
