#include "workspace.hpp"

#include <oneapi/tbb/info.h>

#include <algorithm>

namespace starling {

namespace {
// Skin of the Verlet lists, as a fraction of the radio range: lists are
// rebuilt once some UAV has flown half of it (about every 4 steps at 10 m/s,
// dt = 0.025 s), and hold (1.15)^3 = 1.5 times the ids a query keeps.
constexpr double kNeighbourSkin = 0.15;
}  // namespace

void Scratch::reserve(std::size_t rays, std::size_t obstacles, std::size_t neighbours) {
  candidates.reserve(obstacles);
  reading.ranges.reserve(rays);
  perception.reserve(rays);
  truth.reserve(obstacles);
  inbox.reserve(neighbours);
}

#ifdef STARLING_STEP_ON_WORK_POOL
Parallel::Parallel(int threads, std::size_t rays, std::size_t obstacles, std::size_t neighbours)
    : blocks(static_cast<std::size_t>(threads > 0 ? threads : tbb::info::default_concurrency())) {
  for (Scratch& s : blocks) s.reserve(rays, obstacles, neighbours);
}
#else
Parallel::Parallel(int threads, std::size_t rays, std::size_t obstacles, std::size_t neighbours)
    : arena(threads > 0 ? threads : tbb::info::default_concurrency()), scratch([=] {
        Scratch s;
        s.reserve(rays, obstacles, neighbours);
        return s;
      }) {}
#endif

Workspace::Workspace(const Model& m, int threads)
    : parallel(threads, m.sensor.fan().size(), m.scenario.obstacles.size(), m.inbox_room),
      world(m.scenario.obstacles, m.scenario.swarm.count, m.scenario.vehicle.body_radius, m.scenario.safety_margin,
            m.scenario.sensor.mesh_tolerance, m.scenario.ground_height),
      neighbours(m.scenario.radio.range, kNeighbourSkin * m.scenario.radio.range, m.uav_count, m.inbox_room) {
  const std::size_t n = m.uav_count;
  positions.resize(n);
  next.resize(n);
  next_modes.resize(n);
  hits.resize(n);
  bad_command.resize(n);
  nearest.resize(n);
}

}  // namespace starling
