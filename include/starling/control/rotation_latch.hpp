#pragma once
// Per-UAV memory of the rotation direction c_r per obstacle track (docs/MODEL.md,
// Controllers): entries live while their obstacle stays predicted. It is part of
// the simulation's State (one slot per UAV), not of a controller, so a
// controller stays a function of its parameters, its input and this slot.

#include <cstddef>
#include <utility>
#include <vector>

namespace starling {

class RotationLatch {
 public:
  /// The latched c_r of `track_id` if it was predicted at the previous
  /// decision and `keep` allows it, else `fresh`; either way the result is
  /// kept for the next decision.
  int resolve(int track_id, int fresh, bool keep = true);
  /// Ends a decision: obstacles not resolved in it are forgotten.
  void commit();
  void clear() { current_.clear(), next_.clear(); }
  /// Capacity is kept, so steady use does not allocate.
  void reserve(std::size_t obstacles) { current_.reserve(obstacles), next_.reserve(obstacles); }
  /// (track id, c_r) latched at the last decision, ascending track id.
  const std::vector<std::pair<int, int>>& entries() const { return current_; }

 private:
  std::vector<std::pair<int, int>> current_, next_;  // next_ is empty between decisions
};

}  // namespace starling
