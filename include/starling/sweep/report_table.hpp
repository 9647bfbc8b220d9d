#pragma once
// `starling report SWEEP_DIR`: a sweep's aggregate.csv (docs/SWEEPS.md) as a
// Markdown table, one row per (scenario, controller, grid point): the success
// rate with its Wilson 95 % interval and, per figure asked for, the mean with
// its 95 % t-interval. The tables of docs/RESULTS*.md and ROBUSTNESS.md are made
// by it.

#include <filesystem>
#include <string>
#include <vector>

namespace starling::sweep {

/// The figures a table shows when none are named.
std::vector<std::string> default_report_figures();

/// The table of `aggregate` (a sweep's aggregate.csv), `digits` significant digits.
/// @throws InputError `file:line: ...` for a malformed file or a figure it does not hold.
std::string aggregate_table(const std::filesystem::path& aggregate, const std::vector<std::string>& figures,
                            int digits);

}  // namespace starling::sweep
