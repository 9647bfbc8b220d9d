#include "starling/sweep/executor.hpp"

#include <mutex>

#include "starling/common/work_pool.hpp"

namespace starling::sweep {

void execute_threaded(const SweepSpec& spec, const std::vector<const RunSpec*>& todo, const ExecutorOptions& options,
                      const RunDone& done) {
  std::mutex lock;
  run_jobs(
      todo.size(), options.jobs,
      [&](std::size_t k) {
        const RunSpec& run = *todo[k];
        RunOneOptions one;
        if (options.keep_runs) one.keep_dir = options.keep_dir(run);
        one.stop = options.stop;
        RunRow row = run_one(spec, run, one);
        row.worker = "thread";
        const std::lock_guard<std::mutex> guard(lock);
        done(run, std::move(row));
      },
      options.stop);
}

}  // namespace starling::sweep
