#pragma once
// Own-state estimate (docs/MODEL.md, Flight conditions): the position a UAV
// believes is the truth plus a first-order Gauss-Markov error per axis (GNSS
// errors are correlated over tens of seconds: atmosphere, multipath, orbits),
// and its velocity the truth plus white noise drawn every step.

#include <cstdint>

#include "starling/common/gauss_markov.hpp"
#include "starling/scenario/conditions.hpp"

namespace starling {

class GnssModel {
 public:
  GnssModel(const GnssConfig& config, double dt, std::uint64_t seed);

  bool active() const { return active_; }
  /// Position error of UAV `uav` at step 0 (from its stationary law).
  Vec3 initial_error(std::uint64_t uav) const;
  /// The position error at step `step` from the error at step - 1.
  Vec3 next_error(const Vec3& error, std::uint64_t uav, std::uint64_t step) const;
  /// The velocity error at step `step` (independent of every other step).
  Vec3 velocity_error(std::uint64_t uav, std::uint64_t step) const;

 private:
  bool active_ = false;
  GaussMarkov3 position_;
  double velocity_sd_ = 0.0;
  std::uint64_t seed_ = 0;
};

}  // namespace starling
