#pragma once
// The sweep's result tables (docs/SWEEPS.md, "Output files"):
//   runs.csv       one row per run in canonical order (byte-identical for any
//                  --jobs, MPI layout or interruption/resume);
//   aggregate.csv  one row per (scenario, controller, grid point): count, mean,
//                  standard deviation and 95% t-interval of every figure, and
//                  the success rate with its Wilson 95% interval (also identical);
//   timing.csv     wall time per run (differs between identical sweeps).

#include <filesystem>
#include <string>
#include <vector>

#include "starling/sweep/run_row.hpp"
#include "starling/sweep/statistics.hpp"

namespace starling::sweep {

/// Figure columns: every figure name of `rows` in order of first appearance
/// (rows in canonical order, so the order is fixed by the results alone).
std::vector<std::string> figure_columns(const std::vector<RunRow>& rows);

/// Statistics of one group of runs: the runs whose status is complete, and of
/// each figure the non-empty values among those (in canonical order).
struct GroupStats {
  std::size_t runs = 0;
  std::size_t complete = 0;
  std::size_t successes = 0;
  std::vector<SampleStats> figures;  ///< aligned with the figure columns
};
GroupStats group_stats(const std::vector<const RunRow*>& rows, const std::vector<std::string>& figures);

/// rows[i] belongs to list.runs[i]. Each writes atomically.
void write_runs_csv(const std::filesystem::path& file, const SweepSpec& spec, const RunList& list,
                    const std::vector<RunRow>& rows);
void write_aggregate_csv(const std::filesystem::path& file, const SweepSpec& spec, const RunList& list,
                         const std::vector<RunRow>& rows);
void write_timing_csv(const std::filesystem::path& file, const RunList& list, const std::vector<RunRow>& rows);

/// The aggregate cells of a group after its identity columns:
/// runs,complete,successes,success_rate,success_ci_low,success_ci_high, then per figure n,mean,std,ci_low,ci_high.
std::string aggregate_header_tail(const std::vector<std::string>& figures);
std::string aggregate_cells(const GroupStats& g);

}  // namespace starling::sweep
