// Bit-for-bit reproducibility on every shipped scenario (short horizons):
// same seed -> identical states across runs and thread counts, another seed
// -> different ones. (File-level identity is in run_command_test.cpp.)

#include <gtest/gtest.h>

#include <functional>

#include "starling/scenario/load_scenario.hpp"
#include "starling/sim/simulation.hpp"
#include "support/test_support.hpp"

namespace starling {
namespace {

using test::state_hash;

TEST(Determinism, EveryShippedScenarioIsIndependentOfTheThreadCount) {
  const auto names = test::shipped_scenario_names();
  ASSERT_GE(names.size(), 3u);
  for (const auto& name : names) {
    // A short horizon that still reaches the first obstacles of the paper scenarios.
    const Scenario s = test::shipped_scenario(name, {"duration=4", "swarm.count=24"});
    const std::uint64_t one = state_hash(s, 1);
    EXPECT_EQ(one, state_hash(s, 2)) << name;
    EXPECT_EQ(one, state_hash(s, 1)) << name << " (rerun)";
    const Scenario other_seed = test::shipped_scenario(name, {"duration=4", "swarm.count=24", "seed=77"});
    EXPECT_NE(one, state_hash(other_seed, 1)) << name;
  }
}

const std::vector<std::string> kImperfections = {"sensor.range_noise=0.05", "sensor.dropout=0.1",
                                                  "sensor.latency=0.1", "sensor.fov_deg=180"};

TEST(Determinism, SensorImperfectionsAreIndependentOfTheThreadCount) {
  std::vector<std::string> all = {"duration=10", "swarm.count=24"};
  all.insert(all.end(), kImperfections.begin(), kImperfections.end());
  const Scenario s = test::shipped_scenario("obstacle_dense", all);
  EXPECT_EQ(state_hash(s, 1), state_hash(s, 2));
}

TEST(Determinism, EachSensorImperfectionAloneChangesARun) {
  // 10 s reaches the first cylinders of obstacle_dense.
  const std::uint64_t ideal = state_hash(test::shipped_scenario("obstacle_dense", {"duration=10", "swarm.count=24"}), 1);
  for (const std::string& key : kImperfections)
    EXPECT_NE(state_hash(test::shipped_scenario("obstacle_dense", {"duration=10", "swarm.count=24", key}), 1), ideal) << key;
}

}  // namespace
}  // namespace starling
