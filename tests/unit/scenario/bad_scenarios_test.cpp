// The corpus tests/data/bad_scenarios/: every NAME.yaml must be refused with
// exactly the message in NAME.expected. Set STARLING_UPDATE_EXPECTED=1 to
// (re)write the .expected files after a deliberate change of wording; review
// the diff before committing it.

#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>

#include "starling/common/errors.hpp"
#include "starling/scenario/load_scenario.hpp"
#include "starling/sim/initial_state.hpp"
#include "support/test_support.hpp"

namespace starling {
namespace {

std::string refusal_of(const std::filesystem::path& file) {
  const std::string source = "bad_scenarios/" + file.filename().string();
  try {
    const Scenario s = parse_scenario(test::read_text(file), source);
    draw_initial_states(s);  // part of validation: the swarm must fit its initial box
  } catch (const InputError& e) {
    return e.what();
  }
  return "(accepted)";
}

TEST(BadScenarios, EachIsRefusedWithItsExactMessage) {
  const auto dir = test::source_path("tests/data/bad_scenarios");
  const bool update = std::getenv("STARLING_UPDATE_EXPECTED") != nullptr;
  std::vector<std::filesystem::path> files;
  for (const auto& e : std::filesystem::directory_iterator(dir))
    if (e.path().extension() == ".yaml") files.push_back(e.path());
  std::sort(files.begin(), files.end());
  ASSERT_GE(files.size(), 30u);
  for (const auto& f : files) {
    const std::string got = refusal_of(f);
    auto expected_file = f;
    expected_file.replace_extension(".expected");
    if (update) {
      std::ofstream(expected_file) << got << "\n";
      continue;
    }
    ASSERT_TRUE(std::filesystem::exists(expected_file)) << expected_file;
    std::string want = test::read_text(expected_file);
    while (!want.empty() && want.back() == '\n') want.pop_back();
    EXPECT_EQ(got, want) << f.filename();
    EXPECT_NE(got, "(accepted)") << f.filename();
  }
}

}  // namespace
}  // namespace starling
