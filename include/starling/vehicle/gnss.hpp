#pragma once
// Own-state estimate (docs/MODEL.md, Flight conditions): the position a UAV
// believes is the truth plus a first-order Gauss-Markov error per axis (GNSS
// errors are correlated over tens of seconds: atmosphere, multipath, orbits),
// and its velocity the truth plus white noise drawn every step. The position
// error has two parts: one of each UAV's own (multipath, receiver noise) and
// one shared by every UAV (atmosphere, orbits, clocks: receivers a few hundred
// metres apart see nearly the same), which moves the flock without moving its
// members relative to each other.

#include <cstdint>

#include "starling/common/gauss_markov.hpp"
#include "starling/vehicle/gnss_config.hpp"

namespace starling {

/// The position error state of one UAV: its own part and its copy of the
/// shared part (every UAV advances an identical copy from the same draws, so
/// no UAV's task reads another's state).
struct GnssError {
  Vec3 own = Vec3::Zero();
  Vec3 common = Vec3::Zero();
  Vec3 total() const { return own + common; }
};

class GnssModel {
 public:
  GnssModel(const GnssConfig& config, double dt, std::uint64_t seed);

  bool active() const { return active_; }
  /// Position error of UAV `uav` at step 0 (from its stationary law).
  GnssError initial_error(std::uint64_t uav) const;
  /// The position error at step `step` from the error at step - 1.
  GnssError next_error(const GnssError& error, std::uint64_t uav, std::uint64_t step) const;
  /// The velocity error at step `step` (independent of every other step).
  Vec3 velocity_error(std::uint64_t uav, std::uint64_t step) const;

 private:
  bool active_ = false;
  GaussMarkov3 position_, common_;
  double velocity_sd_ = 0.0;
  std::uint64_t seed_ = 0;
};

}  // namespace starling
