// The starling controller's safe profile (docs/MODEL.md, "The safe profile")
// on the paper's three experiments, seeds 1-5, ray-cast sensing: no UAV ever
// enters an obstacle zone, the swarm keeps its order (mean >= 0.95), and it is
// at least as safe as the Olfati-Saber baseline on the same seeds. The 100-seed
// statistics, with the seeds where it is not safe, are in docs/RESULTS.md; these
// five seeds pin the behaviour, they do not prove it.

#include <gtest/gtest.h>

#include "paper/paper_runs.hpp"

namespace starling::paper {
namespace {

class SafeProfile : public ::testing::TestWithParam<std::string> {};

TEST_P(SafeProfile, NoUavEverInAZoneAndTheOrderHolds) {
  const Comparison runs = comparison(GetParam(), "safe", "raycast");
  ASSERT_EQ(runs.starling.size(), kSeeds.size());
  ASSERT_EQ(runs.baseline.size(), kSeeds.size());
  for (std::size_t k = 0; k < kSeeds.size(); ++k) {
    const report::RunStats& safe = runs.starling[k];
    const report::RunStats& baseline = runs.baseline[k];
    SCOPED_TRACE("seed " + std::to_string(safe.seed));
    ASSERT_TRUE(safe.complete) << safe.status;
    EXPECT_EQ(safe.value("contacts.uavs_ever_in_obstacle_zone"), 0.0);
    EXPECT_EQ(safe.value("safety.min"), 1.0);
    EXPECT_GE(safe.value("order.mean"), 0.95);
    EXPECT_GE(safe.value("safety.min"), baseline.value("safety.min"));
  }
}

INSTANTIATE_TEST_SUITE_P(PaperScenarios, SafeProfile,
                         ::testing::Values("obstacle_dense", "dynamic_threat", "static_and_dynamic"));

}  // namespace
}  // namespace starling::paper
