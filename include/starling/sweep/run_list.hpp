#pragma once
// The runs of a sweep: every (base scenario, controller, grid point, seed), in
// canonical order, each validated against its scenario before any run starts.
//
// Canonical order (the row order of runs.csv): base scenarios in file order,
// then controllers in file order, then grid points with the last grid key
// varying fastest, then seeds in file order. A `controller.*` grid key that a
// controller does not have (e.g. controller.alpha for olfati_saber) is not
// swept for that controller: its runs leave the key out and its cell empty.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "starling/scenario/load_scenario.hpp"
#include "starling/sweep/sweep_file.hpp"

namespace starling::sweep {

struct RunSpec {
  std::size_t index = 0;        ///< position in canonical order
  std::size_t base = 0;         ///< index into SweepSpec::bases
  std::string scenario;         ///< the base scenario's `name`
  std::string controller;       ///< controller.type of the run
  /// One entry per SweepSpec::grid axis: the value's text, or nullopt where the
  /// axis does not apply to this controller.
  std::vector<std::optional<std::string>> grid;
  std::uint64_t seed = 0;
  std::size_t point = 0;        ///< index of (base, controller, grid point): runs differing only by seed share it
  std::vector<Override> overrides;  ///< set, then grid, then controller.type and seed
  /// 16 hex digits naming the run in DIR/runs/: a hash of (base as written,
  /// controller, grid assignments, seed), so it survives adding seeds or values.
  std::string id;
  /// Hash of the fully resolved scenario (every default written out) and the
  /// seed: a stored result is reused only if this still matches.
  std::string fingerprint;
};

struct RunList {
  std::vector<RunSpec> runs;   ///< canonical order
  std::size_t points = 0;      ///< distinct (base, controller, grid point) groups
};

/// Whether `key` (a `controller.` key path) names a parameter of controller `type`.
bool controller_has_key(const std::string& type, const std::string& key);

/// Builds and validates every run: each (base, controller, grid point) is loaded
/// once through the scenario loader (and its initial state built for the first
/// seed), so a path that does not exist or a value of the wrong type is an
/// InputError located at the sweep file entry that caused it.
RunList build_run_list(const SweepSpec& spec);

/// The scenario of one run (loads it again; cheap next to running it).
Scenario load_run_scenario(const SweepSpec& spec, const RunSpec& run);

/// 64-bit FNV-1a as 16 lowercase hex digits.
std::string hash_hex(const std::string& text);

}  // namespace starling::sweep
