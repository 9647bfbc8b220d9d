#include "starling/common/work_pool.hpp"

#include <algorithm>
#include <thread>
#include <vector>

namespace starling {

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
  std::vector<std::thread> pool;
  pool.reserve(n);
  for (std::size_t i = 0; i < n; ++i) pool.emplace_back(worker);
  for (auto& t : pool) t.join();
}

}  // namespace starling
