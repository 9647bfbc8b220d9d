#pragma once
// Deterministic random numbers. std::uniform_real_distribution is
// implementation-defined, so draws are derived from the raw 64-bit engine here:
// the same seed gives the same numbers with any standard library.

#include <cmath>
#include <cstdint>
#include <random>

namespace starling {

namespace detail {
inline constexpr std::uint64_t kGolden = 0x9E3779B97F4A7C15ull;
inline std::uint64_t mix64(std::uint64_t x) {  // splitmix64 finaliser
  x += kGolden;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
  return x ^ (x >> 31);
}
inline double to_unit(std::uint64_t x) { return static_cast<double>(x >> 11) * 0x1.0p-53; }
}  // namespace detail

class Rng {
 public:
  /// One stream per purpose: the stream id keeps e.g. initial states and
  /// sensor noise independent even though both derive from the scenario seed.
  Rng(std::uint64_t seed, std::uint64_t stream)
      : engine_(detail::mix64(seed) ^ detail::mix64(stream + detail::kGolden)) {}

  /// Uniform in [0, 1) with 53 random bits.
  double uniform01() { return detail::to_unit(engine_()); }
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform01(); }

 private:
  std::mt19937_64 engine_;
};

/// Counter-based draws for the per-step imperfection models: a draw is a pure
/// function of (seed, stream, uav, step, index), so it does not depend on how
/// many draws came before it, on the thread that makes it, or on whether other
/// outputs (frames, a watched UAV) are switched on.
class CounterRng {
 public:
  CounterRng(std::uint64_t seed, std::uint64_t stream, std::uint64_t uav, std::uint64_t step)
      : key_(detail::mix64(detail::mix64(detail::mix64(detail::mix64(seed) ^ stream) ^ uav) ^ step)) {}

  /// Uniform in [0, 1), the index-th draw of this key.
  double uniform01(std::uint64_t index) const { return detail::to_unit(bits(index, 0)); }
  /// Standard normal (Box-Muller), the index-th draw of this key.
  double normal(std::uint64_t index) const {
    const double u1 = 1.0 - detail::to_unit(bits(index, 1));  // (0, 1]: log is finite
    const double u2 = detail::to_unit(bits(index, 2));
    return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * 3.14159265358979323846 * u2);
  }

 private:
  std::uint64_t bits(std::uint64_t index, std::uint64_t lane) const {
    return detail::mix64(key_ ^ detail::mix64(index * 4 + lane));
  }
  std::uint64_t key_;
};

namespace rng_stream {
inline constexpr std::uint64_t kInitialState = 1;
inline constexpr std::uint64_t kRangeNoise = 2;
inline constexpr std::uint64_t kRayDropout = 3;
inline constexpr std::uint64_t kGnssPosition = 4;
inline constexpr std::uint64_t kGnssVelocity = 5;
inline constexpr std::uint64_t kRadioLoss = 6;
inline constexpr std::uint64_t kWindGust = 7;
}  // namespace rng_stream

}  // namespace starling
