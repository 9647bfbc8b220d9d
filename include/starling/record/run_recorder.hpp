#pragma once
// Writes a run's recorded files (docs/FORMATS.md, columns in metrics/run_schema.hpp): trajectory.csv, leader.csv,
// obstacles.csv and metrics.csv sample by sample; summary.json, timing.json
// and scenario.yaml at the end. Every file is written atomically.

#include <filesystem>
#include <memory>
#include <optional>

#include <nlohmann/json.hpp>

#include "starling/record/atomic_file.hpp"
#include "starling/sim/simulation.hpp"

namespace starling {

/// One obstacle's obstacles.csv row at the simulation's time (shared with the Python package).
struct ObstacleRow {
  Vec3 center;           ///< m
  double radius;         ///< m; a box's circumscribed horizontal radius
  double min_clearance;  ///< m, closest UAV centre to the surface (negative inside)
};
ObstacleRow obstacle_row(const Simulation& sim, std::size_t k);

class RunRecorder {
 public:
  /// Opens the partial files in `dir` (which must exist). Without
  /// `record_series` only the end-of-run files are written (no CSV series).
  RunRecorder(const std::filesystem::path& dir, const Scenario& scenario, bool record_series = true);
  /// Appends one sample of the simulation's current state.
  void record(const Simulation& sim);
  /// Writes summary.json, timing.json and scenario.yaml and moves every file into place.
  void finish(const nlohmann::ordered_json& summary, const nlohmann::ordered_json& timing);

  /// Appends the trajectory rows of the simulation's current state to `out`.
  static void append_trajectory_rows(const Simulation& sim, std::string& out);

 private:
  std::filesystem::path dir_;
  const Scenario& scenario_;
  std::optional<AtomicFile> trajectory_, leader_, obstacles_, metrics_;
  std::string line_;  // reused: its capacity stays, so a sample does not reallocate
};

}  // namespace starling
