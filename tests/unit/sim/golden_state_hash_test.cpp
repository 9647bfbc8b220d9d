// The golden state hashes: the State hash at the end of a run of every shipped
// scenario (scenarios/*.yaml), pinned in tests/data/golden_state_hashes.txt. A
// change that moves any number of any run changes one of them; if it is meant,
// update the file on purpose (docs/RELIABILITY.md, "Golden state hashes"):
//
//   STARLING_UPDATE_GOLDEN=1 build/tests/starling_unit_tests --gtest_filter='GoldenStateHash.*'
//
// To keep the suite fast each run is shortened: the 50-UAV scenarios fly
// their first 10 s (duration=10), murmuration.yaml (10,000 UAVs, minutes to
// the end) its first 5 steps. The file records the overrides and steps with
// each hash, and a shipped scenario missing from it fails the test.

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <map>
#include <sstream>

#include "starling/sim/simulation.hpp"
#include "support/test_support.hpp"

namespace starling {
namespace {

const char* const kGoldenFile = "tests/data/golden_state_hashes.txt";

/// How a shipped scenario is shortened for the test: overrides, and a step limit (0: to the end).
struct Shortening {
  std::vector<std::string> overrides;
  std::int64_t steps = 0;
};

Shortening shortening(const std::string& name) {
  if (name == "murmuration") return {{}, 5};
  return {{"duration=10"}, 0};
}

std::string describe(const Shortening& s, std::int64_t steps) {
  std::string text;
  for (const std::string& o : s.overrides) text += o + ",";
  return (text.empty() ? std::string("-") : text.substr(0, text.size() - 1)) + " " + std::to_string(steps);
}

/// "name overrides steps hash" for one scenario.
std::string golden_line(const std::string& name) {
  const Shortening cut = shortening(name);
  const Scenario s = test::shipped_scenario(name, cut.overrides);
  const std::int64_t steps = cut.steps > 0 ? std::min(cut.steps, s.step_count()) : s.step_count();
  Simulation sim(s, 2);
  for (std::int64_t k = 0; k < steps; ++k) sim.step();
  std::ostringstream line;
  line << name << ' ' << describe(cut, steps) << ' ' << std::hex << std::setw(16) << std::setfill('0')
       << sim.state_hash();
  return line.str();
}

/// name -> its line in the golden file.
std::map<std::string, std::string> read_golden() {
  std::map<std::string, std::string> lines;
  std::ifstream in(test::source_path(kGoldenFile));
  for (std::string line; std::getline(in, line);) {
    if (line.empty() || line[0] == '#') continue;
    lines[line.substr(0, line.find(' '))] = line;
  }
  return lines;
}

void write_golden(const std::vector<std::string>& lines) {
  std::ofstream out(test::source_path(kGoldenFile));
  out << "# The State hash at the end of each shipped scenario's (shortened) run:\n"
      << "# name, overrides (- for none), steps, XXH3 hash. Written by\n"
      << "#   STARLING_UPDATE_GOLDEN=1 build/tests/starling_unit_tests --gtest_filter='GoldenStateHash.*'\n"
      << "# (tests/unit/sim/golden_state_hash_test.cpp; docs/RELIABILITY.md).\n";
  for (const std::string& l : lines) out << l << '\n';
}

TEST(GoldenStateHash, EveryShippedScenarioEndsInItsPinnedState) {
  const std::vector<std::string> names = test::shipped_scenario_names();
  ASSERT_FALSE(names.empty());
  std::vector<std::string> lines;
  for (const std::string& name : names) lines.push_back(golden_line(name));
  const char* update = std::getenv("STARLING_UPDATE_GOLDEN");
  if (update && std::string(update) == "1") {
    write_golden(lines);
    GTEST_SKIP() << "wrote " << kGoldenFile;
  }
  const auto golden = read_golden();
  for (std::size_t k = 0; k < names.size(); ++k) {
    const auto it = golden.find(names[k]);
    if (it == golden.end()) {
      ADD_FAILURE() << names[k] << " has no golden hash in " << kGoldenFile
                    << "; run with STARLING_UPDATE_GOLDEN=1 to add it";
      continue;
    }
    EXPECT_EQ(lines[k], it->second) << "the final state of " << names[k]
                                    << " changed; if that is meant, update with STARLING_UPDATE_GOLDEN=1";
  }
}

}  // namespace
}  // namespace starling
