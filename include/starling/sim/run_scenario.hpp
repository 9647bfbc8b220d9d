#pragma once
// A complete recorded run: output-directory checks, the step loop, recording,
// progress, interruption and fault handling. Used by `starling run`, the
// tests and any tool that runs scenarios.

#include <atomic>
#include <filesystem>
#include <functional>
#include <string>

#include <nlohmann/json.hpp>

#include "starling/scenario/scenario.hpp"

namespace starling {

class Simulation;

struct RunOptions {
  /// Where the files go. Empty: nothing is written (the summary is still returned).
  std::filesystem::path out_dir;
  /// Write the CSV series (trajectory, leader, obstacles, metrics); the
  /// end-of-run files (summary.json, timing.json, scenario.yaml) are always written.
  bool record_series = true;
  bool force = false;              ///< allow writing into a non-empty directory
  bool quiet = false;              ///< no progress line
  int threads = 1;                 ///< <= 0: all cores; results are identical for any value
  /// Set asynchronously (e.g. by a signal handler) to stop the run early.
  const std::atomic<bool>* stop = nullptr;
  /// Keep the full ray fan of this UAV for observers (the renderer's overlay); -1: none.
  int watch_uav = -1;
  /// Called after the initial state and after every step (e.g. the frame writer).
  std::function<void(const Simulation&)> on_step;
};

enum class RunStatus { complete, interrupted, fault };

struct RunResult {
  RunStatus status = RunStatus::complete;
  std::string message;        ///< fault description or interruption note
  double time_reached = 0.0;  ///< s of simulated time in the records
  double wall_seconds = 0.0;
  std::int64_t steps = 0;
  nlohmann::ordered_json summary;  ///< the content of summary.json (docs/FORMATS.md)
};

/// Refuses (InputError) a directory that exists, is not empty and !force;
/// creates it otherwise.
void prepare_output_dir(const std::filesystem::path& dir, bool force);

/// Runs the scenario to its end (or until stopped / a numerical fault),
/// writing every output file into options.out_dir.
RunResult run_scenario(const Scenario& scenario, const RunOptions& options);

}  // namespace starling
