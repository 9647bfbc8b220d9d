#pragma once
// Wall time spent in each phase of the step, summed over a run: where a run's
// time goes (timing.json, docs/FORMATS.md), without a profiler. Not State: it
// differs between identical runs, so it never enters the outputs that must not.

#include <array>
#include <chrono>
#include <cstddef>
#include <string_view>

namespace starling {

enum class StepPhase : std::size_t { sense, decide_and_integrate, leader, world_sync, communicate, evaluate, count };

inline constexpr std::array<std::string_view, static_cast<std::size_t>(StepPhase::count)> kStepPhaseNames = {
    "sense", "decide_and_integrate", "leader", "world_sync", "communicate", "evaluate"};

struct PhaseTimes {
  using Clock = std::chrono::steady_clock;
  std::array<double, static_cast<std::size_t>(StepPhase::count)> seconds{};  ///< s per phase

  /// Adds the time since `since` to `phase` and returns now, the next phase's start.
  Clock::time_point add(StepPhase phase, Clock::time_point since) {
    const Clock::time_point now = Clock::now();
    seconds[static_cast<std::size_t>(phase)] += std::chrono::duration<double>(now - since).count();
    return now;
  }
};

}  // namespace starling
