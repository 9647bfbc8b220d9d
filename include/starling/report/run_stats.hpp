#pragma once
// The numbers a comparison reports per run, and their mean and spread over
// seeds. Most come straight from summary.json (statistics over every step);
// the order parameter over the avoidance window is computed from metrics.csv.

#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "starling/report/run_data.hpp"

namespace starling::report {

/// One row of the metrics table.
struct MetricDef {
  std::string_view key;    ///< stable id: a summary.json metric path (run-format schema) where from_summary
  std::string_view label;  ///< e.g. "min safety Φ_s"
  int decimals;            ///< digits after the point in the tables
  bool from_summary;       ///< true: summary.json at `key`; false: computed from metrics.csv
  /// The unit of the schema field, "" for dimensionless.
  std::string_view unit() const;
};

/// The table's rows, in order.
std::span<const MetricDef> metric_defs();

/// The avoidance window of a run: from the first to the last recorded sample
/// in which some UAV is within sensor range of an obstacle surface
/// (metrics.csv `min_obstacle_clearance <= sensor.range`), i.e. the phase of
/// the flight in which obstacles are being avoided. Empty (found = false) if
/// that never happens. The one definition behind claim 3 (docs/REPORTS.md).
struct AvoidanceWindow {
  bool found = false;
  double t0 = 0, t1 = 0;  ///< s
  double order_min = 0;   ///< lowest order parameter in the window
  double order_mean = 0;  ///< time-mean (mean over the window's samples)
};
AvoidanceWindow avoidance_window(const std::vector<Metrics>& samples, double sensor_range);

/// A run's value for every metric_defs() entry, NaN where undefined
/// (summary.json null, or no avoidance window).
struct RunStats {
  std::string controller;
  std::uint64_t seed = 0;
  bool complete = false;
  std::string status;  ///< summary "status"
  AvoidanceWindow window;
  std::vector<double> values;  ///< parallel to metric_defs()
  double value(std::string_view key) const;
};
RunStats run_stats(const RunData& run);

/// {"controller", "seed", "complete", "status", "avoidance_window": {"found", "t0", "t1"},
///  "metrics": {key: value or null}}: what `starling stats` prints and the paper tests cache.
nlohmann::ordered_json to_json(const RunStats& stats);
/// The inverse of to_json. @throws nlohmann::json::exception on a malformed object.
RunStats run_stats_from_json(const nlohmann::ordered_json& j);

/// Mean, min and max over seeds of one metric, over the finite values only (NaN if none).
struct Spread {
  int count = 0;  ///< finite values
  double mean = 0, min = 0, max = 0;
};
Spread spread(const std::vector<RunStats>& runs, std::string_view key);

/// "1.235", "n/a" for NaN; `decimals` digits after the point, "-0" printed as "0".
std::string format_fixed(double v, int decimals);

}  // namespace starling::report
