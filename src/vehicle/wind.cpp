#include "starling/vehicle/wind.hpp"

namespace starling {

WindModel::WindModel(const WindConfig& config, double dt, std::uint64_t seed)
    : active_(config.active()),
      gusty_(config.turbulence > 0.0),
      mean_(config.mean),
      gust_(config.turbulence, config.gust_time, dt),
      seed_(seed) {}

Vec3 WindModel::initial_gust(std::uint64_t uav) const {
  if (!gusty_) return Vec3::Zero();
  return gust_.start(CounterRng(seed_, rng_stream::kWindGust, uav, 0));
}

Vec3 WindModel::next_gust(const Vec3& gust, std::uint64_t uav, std::uint64_t step) const {
  if (!gusty_) return Vec3::Zero();
  return gust_.next(gust, CounterRng(seed_, rng_stream::kWindGust, uav, step));
}

}  // namespace starling
