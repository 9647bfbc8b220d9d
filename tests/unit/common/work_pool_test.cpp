// The threads outside a step (common/work_pool.hpp): every job runs once, one
// thread runs them in order on the caller, a stop flag stops new ones, and
// WorkerThreads join before their owner goes.

#include <gtest/gtest.h>

#include <atomic>
#include <thread>
#include <vector>

#include "starling/common/work_pool.hpp"

namespace starling {
namespace {

TEST(RunJobs, RunsEveryJobOnceWhateverTheThreadCount) {
  for (int threads : {1, 2, 5, 64}) {
    std::vector<std::atomic<int>> runs(37);
    run_jobs(runs.size(), threads, [&](std::size_t k) { ++runs[k]; });
    for (std::size_t k = 0; k < runs.size(); ++k) EXPECT_EQ(runs[k].load(), 1) << "job " << k << ", threads " << threads;
  }
}

TEST(RunJobs, OneThreadRunsOnTheCallingThreadInOrder) {
  const auto caller = std::this_thread::get_id();
  std::vector<std::size_t> order;
  run_jobs(5, 1, [&](std::size_t k) {
    EXPECT_EQ(std::this_thread::get_id(), caller);
    order.push_back(k);
  });
  EXPECT_EQ(order, (std::vector<std::size_t>{0, 1, 2, 3, 4}));
}

TEST(RunJobs, NoJobStartsOnceStopIsSet) {
  std::atomic<bool> stop{false};
  std::atomic<int> ran{0};
  run_jobs(
      100, 1,
      [&](std::size_t k) {
        ++ran;
        if (k == 9) stop = true;
      },
      &stop);
  EXPECT_EQ(ran.load(), 10);
}

TEST(WorkerThreads, RunTheBodyOncePerThreadAndJoinOnDestruction) {
  std::atomic<int> finished{0};
  {
    WorkerThreads threads(4, [&] {
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
      ++finished;
    });
  }  // the destructor waits for all four
  EXPECT_EQ(finished.load(), 4);
}

TEST(WorkerThreads, JoinIsIdempotent) {
  std::atomic<int> finished{0};
  WorkerThreads threads(2, [&] { ++finished; });
  threads.join();
  EXPECT_EQ(finished.load(), 2);
  threads.join();  // and the destructor joins once more
  EXPECT_EQ(finished.load(), 2);
}

}  // namespace
}  // namespace starling
