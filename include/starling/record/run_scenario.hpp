#pragma once
// A complete recorded run: output-directory checks, the step loop, recording,
// progress, interruption and fault handling. Used by `starling run`, the
// tests and any tool that runs scenarios.

#include <atomic>
#include <chrono>
#include <filesystem>
#include <functional>
#include <memory>
#include <string>

#include <nlohmann/json.hpp>

#include "starling/scenario/scenario.hpp"

namespace starling {

class MetricsSummary;
class RunRecorder;
class Simulation;
struct SessionCheckpoint;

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

/// A run in progress, stepped by its owner: the simulation, the run statistics
/// of summary.json and, once record_to() is called, the recorder. run_scenario()
/// drives one to its end; the Python package steps one from outside.
class RunSession {
 public:
  /// Builds the simulation and takes the initial state into the statistics.
  RunSession(const Scenario& scenario, int threads);
  ~RunSession();

  Simulation& simulation() { return *sim_; }
  const Simulation& simulation() const { return *sim_; }
  /// Records into `dir` from the initial state on (prepare_output_dir first).
  /// Only before the first step: the files hold whole runs.
  void record_to(const std::filesystem::path& dir, bool force, bool record_series = true);
  bool recording() const;
  /// Called now and after every step.
  void on_step(std::function<void(const Simulation&)> fn);
  /// One step, then statistics, recording and on_step. A SimulationFault is
  /// remembered (fault()) and rethrown; the state stays at the last good step.
  void step();
  /// The scenario's end reached, or a fault.
  bool done() const;
  /// The SimulationFault message, "" if none.
  const std::string& fault() const { return fault_; }
  /// The result and summary of the steps so far; writes the end-of-run files
  /// if recording (timing.json: wall time since construction, `threads`). At most once.
  RunResult finish(RunStatus status, std::string message, int threads);
  bool finished() const { return finished_; }
  /// The state and the statistics now (session_checkpoint.hpp).
  SessionCheckpoint checkpoint() const;
  /// Goes back (or forth) to a checkpoint of this scenario. Refused (InputError)
  /// while recording, whose files hold one run from its start, after finish(),
  /// and for a checkpoint of another set-up.
  void restore(const SessionCheckpoint& checkpoint);

 private:
  void observe();

  std::chrono::steady_clock::time_point start_;
  std::unique_ptr<Simulation> sim_;
  std::unique_ptr<MetricsSummary> stats_;
  std::unique_ptr<RunRecorder> recorder_;
  std::function<void(const Simulation&)> on_step_;
  double statistics_seconds_ = 0.0, record_seconds_ = 0.0;  ///< wall time of observe()'s two parts
  std::string fault_;
  bool finished_ = false;
};

/// Steps `run` from where it is to the scenario's end (or until options.stop,
/// or a fault) and finishes it. Of the options it uses stop, quiet and threads
/// (for timing.json); the rest are the session's.
RunResult run_to_end(RunSession& run, const RunOptions& options);

/// Refuses (InputError) a directory that exists, is not empty and !force;
/// creates it otherwise.
void prepare_output_dir(const std::filesystem::path& dir, bool force);

/// Runs the scenario to its end (or until stopped / a numerical fault),
/// writing every output file into options.out_dir.
RunResult run_scenario(const Scenario& scenario, const RunOptions& options);

}  // namespace starling
