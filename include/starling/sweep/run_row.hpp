#pragma once
// The result of one sweep run as a table row, and running one run.

#include <atomic>
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "starling/sweep/run_list.hpp"

namespace starling::sweep {

/// What became of a run. complete/fault/error are results (deterministic, kept
/// for resume); interrupted and lost are not (the run is done again on resume).
enum class RowStatus { complete, fault, error, interrupted, lost };
std::string_view row_status_name(RowStatus s);
/// True for statuses that are the run's deterministic outcome.
bool is_result(RowStatus s);

struct RunRow {
  RowStatus status = RowStatus::lost;
  /// Every number of summary.json, flattened to `section.field` names in the
  /// summary's order, as CSV cells (shortest round-trip text; "" for null).
  std::vector<std::pair<std::string, std::string>> figures;
  std::string message;        ///< why a run is not complete (no commas or line breaks)
  double wall_seconds = 0.0;  ///< s; kept out of the byte-identical files (timing.csv only)
  std::string worker;         ///< who ran it ("thread", or "rank N" under MPI); timing.csv only

  /// The cell of a figure, or nullptr if absent.
  const std::string* figure(const std::string& name) const;
  /// complete, safety.min == 1 and no UAV-UAV contact at any step.
  bool success() const;
};

/// The row of a finished run_scenario() call.
RunRow row_from_summary(const nlohmann::ordered_json& summary, RowStatus status, const std::string& message,
                        double wall_seconds);

/// Serialisation for DIR/runs/<id>.json and for MPI messages.
nlohmann::ordered_json row_to_json(const RunRow& row);
/// @throws std::exception (nlohmann) on a malformed object.
RunRow row_from_json(const nlohmann::ordered_json& j);

struct RunOneOptions {
  /// Non-empty: keep the run's full outputs (trajectories, ...) in this directory.
  std::filesystem::path keep_dir;
  const std::atomic<bool>* stop = nullptr;
};

/// Runs one sweep run single-threaded. Never throws: a scenario that cannot be
/// set up is status error, a numerical fault status fault, anything else lost.
RunRow run_one(const SweepSpec& spec, const RunSpec& run, const RunOneOptions& options);

}  // namespace starling::sweep
