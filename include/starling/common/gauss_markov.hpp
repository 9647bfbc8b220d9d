#pragma once
// First-order Gauss-Markov process per axis, discretised exactly:
//   x[k+1] = a x[k] + sigma sqrt(1 - a^2) w[k],  a = exp(-dt / T),  w ~ N(0, 1).
// Started from its stationary law N(0, sigma^2), so its sd is sigma at every
// step and its autocorrelation at lag tau is exp(-tau / T). Draws come from a
// CounterRng, so a state depends only on (seed, stream, UAV, step).

#include <cmath>

#include "starling/common/math.hpp"
#include "starling/common/rng.hpp"

namespace starling {

class GaussMarkov3 {
 public:
  GaussMarkov3() = default;
  GaussMarkov3(double sigma, double correlation_time, double dt)
      : sigma_(sigma), a_(std::exp(-dt / correlation_time)), b_(sigma * std::sqrt(1.0 - a_ * a_)) {}

  Vec3 start(const CounterRng& rng) const { return sigma_ * Vec3(rng.normal(0), rng.normal(1), rng.normal(2)); }
  Vec3 next(const Vec3& x, const CounterRng& rng) const {
    return a_ * x + b_ * Vec3(rng.normal(0), rng.normal(1), rng.normal(2));
  }
  double sigma() const { return sigma_; }

 private:
  double sigma_ = 0.0;
  double a_ = 0.0;
  double b_ = 0.0;
};

}  // namespace starling
