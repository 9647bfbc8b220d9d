#pragma once
// Deterministic random numbers. std::uniform_real_distribution is
// implementation-defined, so draws are derived from the raw 64-bit engine here:
// the same seed gives the same numbers with any standard library.

#include <cstdint>
#include <random>

namespace starling {

class Rng {
 public:
  /// One stream per purpose: the stream id keeps e.g. initial states and
  /// sensor noise independent even though both derive from the scenario seed.
  Rng(std::uint64_t seed, std::uint64_t stream) : engine_(mix(seed) ^ mix(stream + 0x9E3779B97F4A7C15ull)) {}

  /// Uniform in [0, 1) with 53 random bits.
  double uniform01() { return static_cast<double>(engine_() >> 11) * 0x1.0p-53; }
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform01(); }

 private:
  static std::uint64_t mix(std::uint64_t x) {  // splitmix64 finaliser
    x += 0x9E3779B97F4A7C15ull;
    x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
    x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
    return x ^ (x >> 31);
  }
  std::mt19937_64 engine_;
};

namespace rng_stream {
inline constexpr std::uint64_t kInitialState = 1;
}  // namespace rng_stream

}  // namespace starling
