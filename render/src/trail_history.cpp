#include "starling/render/trail_history.hpp"

#include <algorithm>
#include <cmath>

namespace starling::render {

TrailHistory::TrailHistory(double length_s, double period_s)
    : period_(period_s), capacity_(static_cast<std::size_t>(std::max(1.0, std::round(length_s / period_s)))) {}

void TrailHistory::add(double t, std::span<const UavView> uavs) {
  // The tolerance absorbs rounding in step * dt so every 4th step of 0.025 s counts as 0.1 s.
  if (any_ && t - last_t_ < period_ - 1e-9) return;
  any_ = true;
  last_t_ = t;
  std::vector<Vec3> positions;
  if (samples_.size() == capacity_) {
    positions = std::move(samples_.front());  // reuse the oldest sample's storage
    samples_.pop_front();
  }
  positions.resize(uavs.size());
  for (std::size_t i = 0; i < uavs.size(); ++i) positions[i] = uavs[i].position;
  samples_.push_back(std::move(positions));
}

void TrailHistory::copy_to(std::vector<std::vector<Vec3>>& trails) const {
  const std::size_t n = samples_.empty() ? 0 : samples_.back().size();
  trails.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    trails[i].clear();
    for (const auto& s : samples_)
      if (i < s.size()) trails[i].push_back(s[i]);
  }
}

}  // namespace starling::render
