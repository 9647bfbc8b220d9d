#include "starling/vehicle/gnss.hpp"

namespace starling {

GnssModel::GnssModel(const GnssConfig& config, double dt, std::uint64_t seed)
    : active_(config.active()),
      position_(config.position_noise, config.position_correlation_time, dt),
      velocity_sd_(config.velocity_noise),
      seed_(seed) {}

Vec3 GnssModel::initial_error(std::uint64_t uav) const {
  if (position_.sigma() == 0.0) return Vec3::Zero();
  return position_.start(CounterRng(seed_, rng_stream::kGnssPosition, uav, 0));
}

Vec3 GnssModel::next_error(const Vec3& error, std::uint64_t uav, std::uint64_t step) const {
  if (position_.sigma() == 0.0) return Vec3::Zero();
  return position_.next(error, CounterRng(seed_, rng_stream::kGnssPosition, uav, step));
}

Vec3 GnssModel::velocity_error(std::uint64_t uav, std::uint64_t step) const {
  if (velocity_sd_ == 0.0) return Vec3::Zero();
  const CounterRng rng(seed_, rng_stream::kGnssVelocity, uav, step);
  return velocity_sd_ * Vec3(rng.normal(0), rng.normal(1), rng.normal(2));
}

}  // namespace starling
