#pragma once
// Runs a list of sweep runs on a pool of worker threads, each run
// single-threaded (so results never depend on the pool). Runs are taken in
// the order given; results are reported one at a time as they finish.

#include <atomic>
#include <functional>
#include <vector>

#include "starling/sweep/run_row.hpp"

namespace starling::sweep {

struct ExecutorOptions {
  int jobs = 1;                             ///< worker threads, >= 1
  bool keep_runs = false;                   ///< keep each run's outputs in `keep_dir(run)`
  std::function<std::filesystem::path(const RunSpec&)> keep_dir;
  const std::atomic<bool>* stop = nullptr;  ///< once set, no new run starts and runs in flight stop early
};

/// Called once per run, never concurrently (under the executor's lock).
using RunDone = std::function<void(const RunSpec&, RunRow&&)>;

/// Runs every entry of `todo` (pointers into the run list). Returns when all
/// have finished or, after a stop, when the runs in flight have returned.
void execute_threaded(const SweepSpec& spec, const std::vector<const RunSpec*>& todo, const ExecutorOptions& options,
                      const RunDone& done);

}  // namespace starling::sweep
