#include "starling/sim/initial_state.hpp"

#include <algorithm>
#include <cmath>
#include <unordered_map>

#include "starling/common/errors.hpp"
#include "starling/common/number_format.hpp"
#include "starling/common/rng.hpp"

namespace starling {

std::vector<UavState> draw_initial_states(const Scenario& s) {
  const SwarmInit& in = s.swarm.init;
  Rng rng(s.seed, rng_stream::kInitialState);
  const int n = s.swarm.count;
  const double sep = in.min_separation;
  // Hash grid of accepted positions (cell = separation), looked up only, never iterated. Not
  // NeighbourGrid: that one is built whole from a fixed set of points, and rejection sampling
  // adds one point at a time (a rebuild per accepted UAV would be quadratic).
  std::unordered_map<std::uint64_t, std::vector<int>> cells;
  auto cell_of = [&](const Vec3& p, int dx, int dy, int dz) {
    auto c = [&](double v, int d) { return static_cast<std::uint64_t>(static_cast<std::int64_t>(std::floor(v / sep)) + d + (1 << 20)) & 0x1FFFFF; };
    return (c(p.x(), dx) << 42) | (c(p.y(), dy) << 21) | c(p.z(), dz);
  };
  std::vector<UavState> out;
  out.reserve(static_cast<std::size_t>(n));
  const long max_attempts = 1000L * n + 10000;
  long attempts = 0;
  while (static_cast<int>(out.size()) < n) {
    if (++attempts > max_attempts)
      throw InputError(s.source + ": swarm.init: cannot place " + std::to_string(n) + " UAVs at least " +
                       format_double(sep) + " m apart in the initial box (placed " + std::to_string(out.size()) +
                       "); enlarge swarm.init.x/y/h or lower swarm.init.min_separation");
    // Draw order per UAV is fixed: x, y, h, then (once accepted) speed, climb, heading.
    const Vec3 p(rng.uniform(in.x.lo, in.x.hi), rng.uniform(in.y.lo, in.y.hi), rng.uniform(in.h.lo, in.h.hi));
    bool clear = true;
    if (sep > 0.0) {
      for (int dx = -1; dx <= 1 && clear; ++dx)
        for (int dy = -1; dy <= 1 && clear; ++dy)
          for (int dz = -1; dz <= 1 && clear; ++dz) {
            auto it = cells.find(cell_of(p, dx, dy, dz));
            if (it == cells.end()) continue;
            for (int j : it->second)
              if ((out[static_cast<std::size_t>(j)].position - p).norm() < sep) {
                clear = false;
                break;
              }
          }
    }
    if (!clear) continue;
    UavState u;
    u.position = p;
    u.V = std::clamp(rng.uniform(in.speed.lo, in.speed.hi), s.vehicle.v_min, s.vehicle.v_max);
    u.hdot = std::clamp(rng.uniform(in.climb_rate.lo, in.climb_rate.hi), s.vehicle.glide_min, s.vehicle.climb_max);
    u.psi = rng.uniform(in.heading.lo, in.heading.hi);
    if (sep > 0.0) cells[cell_of(p, 0, 0, 0)].push_back(static_cast<int>(out.size()));
    out.push_back(u);
  }
  return out;
}

}  // namespace starling
