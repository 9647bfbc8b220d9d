#pragma once
// Helpers shared by the test suites: paths to shipped files, scratch
// directories, running the CLI, reading CSV and JSON outputs.

#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "starling/scenario/scenario.hpp"

namespace starling::test {

/// Absolute path of a file in the source tree, e.g. source_path("scenarios/obstacle_dense.yaml").
std::filesystem::path source_path(const std::string& relative);
/// A fresh, empty directory unique to the running test.
std::filesystem::path scratch_dir(const std::string& tag = "");
/// Names (file stems) of every scenario shipped in scenarios/, sorted.
std::vector<std::string> shipped_scenario_names();
/// Loads a shipped scenario with overrides given as "key=value" strings.
Scenario shipped_scenario(const std::string& name, const std::vector<std::string>& overrides = {});
/// Runs the scenario to its end on `threads` threads and returns an FNV-1a
/// hash of the exact bytes of every UAV state and mode at every step.
std::uint64_t state_hash(const Scenario& s, int threads);
/// A static vertical cylinder of radius r at (x, y), spanning z in [-50, 400] like the paper's.
ObstacleSpec tall_cylinder(double x, double y, double r);
/// A static box of edges `size` centred on `center`.
ObstacleSpec box(const Vec3& center, const Vec3& size);

struct CommandResult {
  int exit_code = -1;
  std::string output;  ///< stdout and stderr together
};
/// The starling executable under test: $STARLING_TEST_EXE if set (scripts/sanitize
/// runs this suite against its ASan build that way), else the one of this build tree.
const char* starling_exe();
/// What the executable under test was built with, from `starling --version`.
bool exe_renders();
bool exe_sanitized();
/// Runs the starling executable with these arguments (shell-quoted here).
CommandResult run_cli(const std::vector<std::string>& args);

/// Fixture of the tests that need the renderer in the executable under test.
class RendererTest : public ::testing::Test {
 protected:
  void SetUp() override;
};

struct Csv {
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;
  int column(const std::string& name) const;  ///< -1 if absent
};
Csv read_csv(const std::filesystem::path& file);
nlohmann::json read_json(const std::filesystem::path& file);
std::string read_text(const std::filesystem::path& file);

}  // namespace starling::test
