#pragma once
// Wind (docs/MODEL.md, Flight conditions): a mean wind plus one gust process
// per UAV, first-order Gauss-Markov per axis. Gusts are independent between
// UAVs (no spatial field), the harsher case for a flock: neighbours are pushed
// apart as well as along. Ground velocity = air velocity + wind; controllers
// are not told the wind.

#include <cstdint>

#include "starling/common/gauss_markov.hpp"
#include "starling/vehicle/wind_config.hpp"

namespace starling {

class WindModel {
 public:
  WindModel(const WindConfig& config, double dt, std::uint64_t seed);

  bool active() const { return active_; }
  /// The gust of UAV `uav` at step 0 (drawn from its stationary law).
  Vec3 initial_gust(std::uint64_t uav) const;
  /// The gust at step `step` from the gust at step - 1.
  Vec3 next_gust(const Vec3& gust, std::uint64_t uav, std::uint64_t step) const;
  /// m/s, the wind a UAV with this gust feels.
  Vec3 wind(const Vec3& gust) const { return mean_ + gust; }

 private:
  bool active_ = false;
  bool gusty_ = false;
  Vec3 mean_ = Vec3::Zero();
  GaussMarkov3 gust_;
  std::uint64_t seed_ = 0;
};

}  // namespace starling
