#pragma once
// The recent past of every UAV, for the fading trails: positions sampled
// every `period` seconds of simulated time, the last `length` seconds kept.

#include <deque>
#include <span>
#include <vector>

#include "starling/render/scene_snapshot.hpp"

namespace starling::render {

class TrailHistory {
 public:
  /// length_s and period_s in seconds of simulated time.
  explicit TrailHistory(double length_s = 3.0, double period_s = 0.1);

  /// Offers the positions at time t (s); kept if at least a period has passed
  /// since the last kept sample (the first is always kept).
  void add(double t, std::span<const UavView> uavs);
  /// Per UAV, the kept positions oldest first.
  void copy_to(std::vector<std::vector<Vec3>>& trails) const;

 private:
  double period_;
  std::size_t capacity_;
  double last_t_ = 0.0;
  bool any_ = false;
  std::deque<std::vector<Vec3>> samples_;  // oldest first; each holds every UAV
};

}  // namespace starling::render
