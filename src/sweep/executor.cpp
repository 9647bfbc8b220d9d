#include "starling/sweep/executor.hpp"

#include <algorithm>
#include <mutex>
#include <thread>

namespace starling::sweep {

void execute_threaded(const SweepSpec& spec, const std::vector<const RunSpec*>& todo, const ExecutorOptions& options,
                      const RunDone& done) {
  std::atomic<std::size_t> next{0};
  std::mutex lock;
  auto worker = [&] {
    while (!(options.stop && options.stop->load())) {
      const std::size_t k = next.fetch_add(1);
      if (k >= todo.size()) return;
      const RunSpec& run = *todo[k];
      RunOneOptions one;
      if (options.keep_runs) one.keep_dir = options.keep_dir(run);
      one.stop = options.stop;
      RunRow row = run_one(spec, run, one);
      row.worker = "thread";
      const std::lock_guard<std::mutex> guard(lock);
      done(run, std::move(row));
    }
  };
  const int n = std::max(1, std::min<int>(options.jobs, static_cast<int>(todo.size())));
  if (n == 1) {
    worker();  // no thread for the common --jobs 1 case (and for tiny sweeps)
    return;
  }
  std::vector<std::thread> threads;
  threads.reserve(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) threads.emplace_back(worker);
  for (auto& t : threads) t.join();
}

}  // namespace starling::sweep
