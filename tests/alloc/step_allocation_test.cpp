// A step allocates nothing on the heap once the run is warmed up: the buffers
// of every phase keep their capacity from step to step. This binary replaces
// the global operator new to count allocations (a binary of its own, so no
// other test pays for the counter).

#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <new>

#include "starling/scenario/load_scenario.hpp"
#include "starling/sim/simulation.hpp"
#include "support/test_support.hpp"

namespace {
std::atomic<bool> counting{false};
std::atomic<long> allocations{0};

void* counted(std::size_t n, std::size_t align) {
  if (counting.load(std::memory_order_relaxed)) allocations.fetch_add(1, std::memory_order_relaxed);
  void* p = align > alignof(std::max_align_t) ? std::aligned_alloc(align, (n + align - 1) / align * align)
                                              : std::malloc(n ? n : 1);
  if (!p) throw std::bad_alloc();
  return p;
}
}  // namespace

// These replacements are the program's new and delete, so free() does get what
// counted() allocated; gcc, inlining them (at -O1, the sanitizer build's
// level), pairs a `new` expression with free() and warns.
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"
#endif
void* operator new(std::size_t n) { return counted(n, 0); }
void* operator new[](std::size_t n) { return counted(n, 0); }
void* operator new(std::size_t n, std::align_val_t a) { return counted(n, static_cast<std::size_t>(a)); }
void* operator new[](std::size_t n, std::align_val_t a) { return counted(n, static_cast<std::size_t>(a)); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }
void operator delete(void* p, std::align_val_t) noexcept { std::free(p); }
void operator delete[](void* p, std::align_val_t) noexcept { std::free(p); }
void operator delete(void* p, std::size_t, std::align_val_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t, std::align_val_t) noexcept { std::free(p); }

namespace starling {
namespace {

/// Allocations in steps [from, to) of the scenario with the given overrides.
long allocations_in_steps(const std::string& scenario, const std::vector<std::string>& overrides, int from, int to) {
  std::vector<Override> parsed;
  for (const std::string& o : overrides) parsed.push_back(Override::parse(o));
  const Scenario s = load_scenario(test::source_path("scenarios/" + scenario).string(), parsed);
  Simulation sim(s, 1);
  for (int k = 0; k < from; ++k) sim.step();
  allocations = 0;
  counting = true;
  for (int k = from; k < to; ++k) sim.step();
  counting = false;
  return allocations.load();
}

TEST(StepAllocations, CounterSeesAnAllocation) {
  counting = true;
  auto* p = new int(3);
  counting = false;
  delete p;
  EXPECT_GE(allocations.load(), 1);
}

TEST(StepAllocations, NoneAfterWarmUpWithTheOracle) {
  EXPECT_EQ(allocations_in_steps("obstacle_dense.yaml", {"sensor.type=oracle"}, 400, 800), 0);
}

TEST(StepAllocations, NoneAfterWarmUpWithRayCasts) {
  EXPECT_EQ(allocations_in_steps("obstacle_dense.yaml", {}, 400, 800), 0);
}

// The safe profile: the topological interaction and the safety filter's rollouts.
TEST(StepAllocations, NoneAfterWarmUpWithTheSafeProfile) {
  EXPECT_EQ(allocations_in_steps("obstacle_dense.yaml", {"controller.profile=safe"}, 400, 800), 0);
}

}  // namespace
}  // namespace starling
