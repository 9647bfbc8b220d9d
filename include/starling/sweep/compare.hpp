#pragma once
// `starling compare`: one scenario run with two controllers over the same
// seeds, then the side-by-side and overlaid figures and the report
// (docs/REPORTS.md). The runs are a sweep (one base, two controllers, the
// seeds, `--set` as its fixed overrides) executed by the sweep's executor,
// `jobs` runs at a time, each single-threaded and kept whole. Layout of the
// output directory:
//   DIR/report.md, DIR/report.html      the report
//   DIR/figures/<figure>.png            comparison figures
//   DIR/runs/<controller>/seed_<s>/     each run's files (docs/FORMATS.md)

#include <atomic>
#include <cstdint>
#include <filesystem>
#include <iosfwd>
#include <string>
#include <vector>

#include "starling/report/gnuplot.hpp"

namespace starling::sweep {

struct CompareOptions {
  std::string scenario_path;
  std::vector<std::string> sets;                                        ///< `key.path=value` overrides
  std::vector<std::string> controllers = {"starling", "olfati_saber"};  ///< proposed, baseline
  int seeds = 3;                                                        ///< seeds first_seed .. first_seed + seeds - 1
  std::uint64_t first_seed = 1;
  std::string out_dir;                      ///< "": out/compare_<scenario name>
  int jobs = 0;                             ///< runs at once, each on one thread; <= 0: all cores
  bool force = false;                       ///< write into a non-empty DIR
  bool quiet = false;                       ///< no progress on the stream
  bool plot_runs = false;                   ///< also draw every run's own figures
  report::FigureSize size;                          ///< of each comparison figure
  const std::atomic<bool>* stop = nullptr;  ///< set asynchronously to stop early
};

enum class CompareStatus {
  complete,         ///< every run completed; report written
  runs_incomplete,  ///< some run faulted; report written, claims not judged
  interrupted,      ///< stopped by `stop`; no report
};

struct CompareResult {
  CompareStatus status = CompareStatus::complete;
  std::filesystem::path out_dir;
  int incomplete_runs = 0;
  double wall_seconds = 0;
};

/// Runs the comparison, writing progress lines to `progress`.
/// @throws InputError for bad options or scenario (before any run starts),
///         GnuplotError if gnuplot is missing (checked first) or fails.
CompareResult run_compare(const CompareOptions& options, std::ostream& progress);

}  // namespace starling::sweep
