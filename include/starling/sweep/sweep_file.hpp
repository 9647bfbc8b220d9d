#pragma once
// The sweep file of `starling sweep` (docs/SWEEPS.md): which scenarios,
// controllers, seeds and grid of overrides to run. Reading is strict: unknown
// keys are errors with a suggestion, every error is `file:line:col: key.path: ...`.
// This file only checks the sweep file's own shape; whether each grid value
// fits its scenario key is checked by build_run_list() (run_list.hpp).

#include <cstdint>
#include <string>
#include <vector>

#include "starling/scenario/load_scenario.hpp"

namespace starling::sweep {

/// Where a value came from in the sweep file, for error messages.
struct Location {
  int line = -1;    ///< 0-based as yaml-cpp reports it; -1 unknown
  int column = -1;  ///< 0-based
};

/// One base scenario: the path as written and as resolved against the sweep file's folder.
struct BaseScenario {
  std::string written;
  std::string path;
  std::string text;  ///< the file's content, read once
  Location at;
};

/// One full-factorial axis: a scenario key path and its values (YAML scalar text, as written).
struct GridAxis {
  std::string key;
  std::vector<std::string> values;
  Location at;                     ///< of the key
  std::vector<Location> value_at;  ///< of each value
};

/// A fixed override applied to every run (the sweep file's `set:`).
struct FixedOverride {
  Override value;
  Location at;
};

struct SweepSpec {
  std::string file;                        ///< the sweep file as named on the command line
  std::string text;                        ///< its content (copied to DIR/sweep.yaml)
  std::vector<BaseScenario> bases;         ///< at least one
  /// controller.type values; empty = each base scenario's own controller.
  std::vector<std::string> controllers;
  Location controllers_at;
  std::vector<std::uint64_t> seeds;        ///< distinct, in the order given
  std::vector<GridAxis> grid;              ///< in file order; may be empty
  std::vector<FixedOverride> set;          ///< in file order
  /// summary.json metric fields drawn in the figures' panels after the success
  /// rate (`plots:`); empty = the default six panels (plots.hpp).
  std::vector<std::string> plots;
};

/// Largest number of runs one sweep may describe (a typo guard: 10^6).
inline constexpr std::size_t kMaxSweepRuns = 1000000;

/// Reads and checks a sweep file. @throws InputError (`file:line:col: key: ...`).
SweepSpec load_sweep_file(const std::string& path);
/// The same from text in memory; relative base paths resolve against `dir`.
SweepSpec parse_sweep_file(const std::string& text, const std::string& source, const std::string& dir);

/// `file:line:col: key_path: message` for a location in the sweep file.
std::string sweep_message(const SweepSpec& spec, const Location& at, const std::string& key_path,
                          const std::string& message);

}  // namespace starling::sweep
