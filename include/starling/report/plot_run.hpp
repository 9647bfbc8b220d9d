#pragma once
// `starling plot RUN_DIR`: every figure of one recorded run as PNG files in
// RUN_DIR/plots/ (docs/REPORTS.md).

#include <filesystem>
#include <vector>

#include "starling/report/gnuplot.hpp"
#include "starling/report/run_data.hpp"

namespace starling::report {

/// Draws every figure of figure_list() for `run` into `out_dir` (created if
/// missing) as <name>.png at `size`. Returns the files written, in list order.
/// @throws InputError for a bad run directory, GnuplotError if gnuplot is missing or fails.
std::vector<std::filesystem::path> plot_run(const RunData& run, const std::filesystem::path& out_dir,
                                            const FigureSize& size);

}  // namespace starling::report
