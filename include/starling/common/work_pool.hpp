#pragma once
// The project's threads outside a step (which runs on oneTBB's arena, see
// docs/ARCHITECTURE.md, Threads): every other thread is a `WorkerThreads`,
// and independent jobs (sweep runs, the paper tests' runs) go through
// `run_jobs`, whose workers take the next index from a shared counter, so jobs
// start in index order and a slow one never holds up the others.

#include <atomic>
#include <cstddef>
#include <functional>
#include <thread>
#include <vector>

namespace starling {

/// `count` threads that each run `body` once; joined by join() or, at the
/// latest, by the destructor, so no thread outlives its owner.
class WorkerThreads {
 public:
  WorkerThreads(int count, const std::function<void()>& body);
  ~WorkerThreads() { join(); }
  WorkerThreads(const WorkerThreads&) = delete;
  WorkerThreads& operator=(const WorkerThreads&) = delete;

  /// Waits for every thread's body to return (idempotent).
  void join();

 private:
  std::vector<std::thread> threads_;
};

/// Calls `job(k)` for every k in [0, count) on min(threads, count) threads, or
/// on the calling thread alone when that is one. Returns when every started
/// job has finished. Once `*stop` is set no further job starts.
void run_jobs(std::size_t count, int threads, const std::function<void(std::size_t)>& job,
              const std::atomic<bool>* stop = nullptr);

}  // namespace starling
