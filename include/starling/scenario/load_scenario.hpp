#pragma once
// Reading, validating and writing scenario files (docs/SCENARIOS.md).

#include <string>
#include <vector>

#include "starling/scenario/scenario.hpp"

namespace starling {

/// Largest scenario file accepted, bytes.
inline constexpr std::size_t kMaxScenarioBytes = 1 << 20;
/// Deepest nesting of YAML collections accepted.
inline constexpr int kMaxScenarioDepth = 32;

/// One `--set key.path=value` override; value is parsed as YAML (so `[1, 2]` is a list).
struct Override {
  std::string path;
  std::string value;
  /// How messages name it when its value is refused; empty: `--set path=value`
  /// (e.g. `--controller nope` for the flag that set controller.type).
  std::string origin = {};
  static Override parse(const std::string& assignment);  // throws InputError
};

/// Loads and validates a scenario. Throws InputError with
/// `file:line:col: key.path: what was expected` on any problem.
Scenario load_scenario(const std::string& path, const std::vector<Override>& overrides = {});
/// The same from text already in memory (`source` names it in messages).
Scenario parse_scenario(const std::string& text, const std::string& source,
                        const std::vector<Override>& overrides = {});

/// The fully resolved scenario (every default written out), as YAML that
/// load_scenario() reads back to an identical Scenario.
std::string scenario_to_yaml(const Scenario& scenario);

}  // namespace starling
