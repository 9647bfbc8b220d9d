#pragma once
// The one pool of worker threads for independent jobs (sweep runs, the paper
// tests' runs): workers take the next index from a shared counter, so jobs
// start in index order and a slow one never holds up the others.

#include <atomic>
#include <cstddef>
#include <functional>

namespace starling {

/// Calls `job(k)` for every k in [0, count) on min(threads, count) threads, or
/// on the calling thread alone when that is one. Returns when every started
/// job has finished. Once `*stop` is set no further job starts.
void run_jobs(std::size_t count, int threads, const std::function<void(std::size_t)>& job,
              const std::atomic<bool>* stop = nullptr);

}  // namespace starling
