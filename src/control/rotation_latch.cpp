#include "starling/control/rotation_latch.hpp"

#include <algorithm>

namespace starling {

int RotationLatch::resolve(int track_id, int fresh, bool keep) {
  auto it = std::lower_bound(current_.begin(), current_.end(), track_id,
                             [](const std::pair<int, int>& e, int id) { return e.first < id; });
  const int c_r = keep && it != current_.end() && it->first == track_id ? it->second : fresh;
  // Obstacles arrive sorted by track id, so appending keeps next_ sorted.
  next_.emplace_back(track_id, c_r);
  return c_r;
}

void RotationLatch::commit() {
  current_.swap(next_);
  next_.clear();
}

}  // namespace starling
