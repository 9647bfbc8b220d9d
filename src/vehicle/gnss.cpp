#include "starling/vehicle/gnss.hpp"

namespace starling {

GnssModel::GnssModel(const GnssConfig& config, double dt, std::uint64_t seed)
    : active_(config.active()),
      position_(config.position_noise, config.position_correlation_time, dt),
      common_(config.common_noise, config.position_correlation_time, dt),
      velocity_sd_(config.velocity_noise),
      seed_(seed) {}

namespace {
// The shared part's draws are keyed by an id no UAV has.
constexpr std::uint64_t kEveryUav = ~std::uint64_t{0};
}  // namespace

GnssError GnssModel::initial_error(std::uint64_t uav) const {
  GnssError e;
  if (position_.sigma() > 0.0) e.own = position_.start(CounterRng(seed_, rng_stream::kGnssPosition, uav, 0));
  if (common_.sigma() > 0.0) e.common = common_.start(CounterRng(seed_, rng_stream::kGnssPosition, kEveryUav, 0));
  return e;
}

GnssError GnssModel::next_error(const GnssError& error, std::uint64_t uav, std::uint64_t step) const {
  GnssError e;
  if (position_.sigma() > 0.0) e.own = position_.next(error.own, CounterRng(seed_, rng_stream::kGnssPosition, uav, step));
  if (common_.sigma() > 0.0)
    e.common = common_.next(error.common, CounterRng(seed_, rng_stream::kGnssPosition, kEveryUav, step));
  return e;
}

Vec3 GnssModel::velocity_error(std::uint64_t uav, std::uint64_t step) const {
  if (velocity_sd_ == 0.0) return Vec3::Zero();
  const CounterRng rng(seed_, rng_stream::kGnssVelocity, uav, step);
  return velocity_sd_ * Vec3(rng.normal(0), rng.normal(1), rng.normal(2));
}

}  // namespace starling
