#include "starling/common/work_pool.hpp"

#include <algorithm>

namespace starling {

WorkerThreads::WorkerThreads(int count, const std::function<void()>& body) {
  threads_.reserve(static_cast<std::size_t>(std::max(0, count)));
  for (int i = 0; i < count; ++i) threads_.emplace_back(body);
}

void WorkerThreads::join() {
  for (auto& t : threads_)
    if (t.joinable()) t.join();
}

void run_jobs(std::size_t count, int threads, const std::function<void(std::size_t)>& job,
              const std::atomic<bool>* stop) {
  std::atomic<std::size_t> next{0};
  auto worker = [&] {
    while (!(stop && stop->load())) {
      const std::size_t k = next.fetch_add(1);
      if (k >= count) return;
      job(k);
    }
  };
  const std::size_t n = std::min(count, static_cast<std::size_t>(std::max(1, threads)));
  if (n <= 1) {
    worker();  // no thread for one worker (the common --jobs 1, and tiny lists)
    return;
  }
  WorkerThreads pool(static_cast<int>(n), worker);
}

}  // namespace starling
