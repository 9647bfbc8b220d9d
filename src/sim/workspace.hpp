#pragma once
// The scratch of a step (docs/ARCHITECTURE.md, "The data of a step"): buffers
// each phase fills and the next reads within one step, the Bullet world (its
// poses are synced from the State) and the thread pool. Nothing here carries
// over from one step to the next, so a Workspace is rebuilt from Model +
// State on restore; the buffers keep their capacity, so steps do not allocate.

#include <oneapi/tbb/blocked_range.h>
#include <oneapi/tbb/enumerable_thread_specific.h>
#include <oneapi/tbb/parallel_for.h>
#include <oneapi/tbb/task_arena.h>
#include <oneapi/tbb/task_group.h>

#include <algorithm>
#include <cstdint>
#include <vector>

#include "starling/common/sanitizers.hpp"
#include "starling/common/work_pool.hpp"
#include "starling/metrics/metrics.hpp"
#include "starling/sensing/perception.hpp"
#include "starling/sim/model.hpp"
#include "starling/sim/neighbour_lists.hpp"
#include "starling/sim/phase_times.hpp"
#include "starling/world/collision_world.hpp"

namespace starling {

/// One worker thread's buffers.
struct Scratch {
  std::vector<int> candidates;
  SensorReading reading;
  PerceptionScratch perception;
  std::vector<ObstacleEstimate> truth;
  std::vector<NeighbourBroadcast> inbox;  ///< the deciding UAV's received broadcasts

  /// Room for a reading of `rays`, every obstacle and `neighbours` broadcasts.
  void reserve(std::size_t rays, std::size_t obstacles, std::size_t neighbours);
};

// Under ThreadSanitizer the phases run on the project's own work pool instead
// of oneTBB: Debian's libtbb is not instrumented, so TSan cannot see the join
// at the end of a parallel_for and would report every read of its results.
// Each thread then takes one contiguous block of UAVs, so what TSan checks is
// the phases' own code: no two UAVs' tasks may touch the same data.
#if defined(STARLING_UNDER_TSAN)
#define STARLING_STEP_ON_WORK_POOL 1
#endif

/// The thread pool of one simulation and its per-thread scratch.
struct Parallel {
  Parallel(int threads, std::size_t rays, std::size_t obstacles, std::size_t neighbours);
#ifdef STARLING_STEP_ON_WORK_POOL
  std::vector<Scratch> blocks;  // one per thread, each thread's block of UAVs

  template <class Fn>
  void for_each(std::size_t n, Fn&& fn, std::size_t serial_below = 2) {
    if (n < serial_below) {
      for (std::size_t i = 0; i < n; ++i) fn(i, blocks[0]);
      return;
    }
    const std::size_t t = blocks.size();
    run_jobs(t, static_cast<int>(t), [&](std::size_t k) {
      for (std::size_t i = n * k / t; i < n * (k + 1) / t; ++i) fn(i, blocks[k]);
    });
  }

  template <class Side, class Main>
  void alongside(Side&& side, Main&& main) {
    WorkerThreads thread(1, side);  // joined before return, also if main throws
    main();
  }
#else
  tbb::task_arena arena;
  tbb::enumerable_thread_specific<Scratch> scratch;  // one per worker thread, made with room to spare

  /// Chunks of up to 16 items, fewer when there are few: about 32 chunks
  /// per thread at least, so uneven items (a UAV casting rays at an
  /// obstacle, another in open air) still share out evenly.
  std::size_t grain(std::size_t n) const {
    const auto threads = static_cast<std::size_t>(arena.max_concurrency());
    return std::clamp<std::size_t>(n / (32 * threads), 1, 16);
  }

  /// fn(i, scratch) for every i in [0, n), in parallel unless n is below
  /// `serial_below`: for a loop of cheap items over a small swarm, handing
  /// out the work costs more than doing it (a fork and join is microseconds,
  /// a UAV's navigation update tens of nanoseconds).
  template <class Fn>
  void for_each(std::size_t n, Fn&& fn, std::size_t serial_below = 2) {
    if (n < serial_below) {
      Scratch& s = scratch.local();
      for (std::size_t i = 0; i < n; ++i) fn(i, s);
      return;
    }
    arena.execute([&] {
      tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n, grain(n)), [&](const tbb::blocked_range<std::size_t>& r) {
        Scratch& s = scratch.local();
        for (std::size_t i = r.begin(); i != r.end(); ++i) fn(i, s);
      });
    });
  }

  /// Runs `side`, serial work that shares no data with `main`, as one task
  /// while `main` (which may call for_each) runs; returns when both are done.
  /// A free thread steals `side` first (the oldest task), so with two threads
  /// it runs beside main's loops instead of after them; with one, in turn.
  template <class Side, class Main>
  void alongside(Side&& side, Main&& main) {
    arena.execute([&] {
      tbb::task_group group;
      group.run([&] { side(); });
      try {
        main();
      } catch (...) {
        group.wait();
        throw;
      }
      group.wait();
    });
  }
#endif
};

struct Workspace {
  Workspace(const Model& model, int threads);

  Parallel parallel;
  CollisionWorld world;
  NeighbourLists neighbours;  ///< who is within radio range of whom (true positions)
  std::vector<Vec3> positions;  ///< m, per UAV: where the world places its body
  std::vector<UavState> next;
  std::vector<Mode> next_modes;
  std::vector<LimitHits> hits;
  std::vector<std::uint8_t> bad_command;  ///< per UAV, this step: its command was not finite
  std::vector<double> nearest;  ///< m, distance to the nearest neighbour within radio range (+inf if none)
  std::vector<UavState> flying_uavs;  ///< metrics input once a UAV stopped
  std::vector<Mode> flying_modes;
  MetricsScratch metrics;
  std::vector<ClearanceBlock> clearance_blocks;  ///< one per block of UAVs (phase evaluate)
  PhaseTimes phase_times;  ///< summed over every step since construction (restore() keeps it)

  // For observers (the renderer, Python): the last scans. Not State: they only
  // show what sensing did, and are refilled at the next reading.
  int watched_uav = -1;
  SensorReading watched_reading;
  std::vector<SensorReading> readings;  ///< per UAV after keep_readings(), else empty
};

}  // namespace starling
