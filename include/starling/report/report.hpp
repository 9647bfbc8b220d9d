#pragma once
// The comparison report (docs/REPORTS.md, "Report layout"): scenario summary,
// claim verdicts, metrics table (mean / min / max over seeds), figures and the
// per-run numbers, as a Document rendered to report.md and report.html.

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "starling/report/claims.hpp"
#include "starling/report/document.hpp"
#include "starling/report/figures.hpp"
#include "starling/report/run_stats.hpp"
#include "starling/scenario/scenario.hpp"

namespace starling::report {

struct ComparisonData {
  std::string command;                   ///< command line that regenerates the report
  const Scenario* scenario = nullptr;    ///< the scenario as the first run resolved it
  std::vector<std::string> overrides;    ///< `--set` assignments as given
  std::vector<std::string> controllers;  ///< proposed first, baseline second
  std::vector<std::string> labels;       ///< controller with profile, e.g. "starling (calibrated)"
  std::vector<std::uint64_t> seeds;
  std::vector<std::vector<RunStats>> stats;        ///< [controller][seed index]
  std::vector<std::vector<std::string>> run_dirs;  ///< relative to the report directory
  std::vector<Claim> claims;
  std::vector<std::pair<FigureId, std::string>> figures;  ///< figure and its path relative to the report
};

/// Builds the report; depends only on `data`, so equal inputs give identical text.
Document comparison_report(const ComparisonData& data);

/// Writes `dir/report.md` and `dir/report.html` (figures embedded), each atomically.
void write_report(const Document& doc, const std::filesystem::path& dir);

}  // namespace starling::report
