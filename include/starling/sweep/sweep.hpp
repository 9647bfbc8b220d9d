#pragma once
// `starling sweep`: one sweep from its file to its output directory
// (docs/SWEEPS.md). SweepSession holds what the threaded driver (run_sweep)
// and the MPI driver (mpi_sweep.hpp) share: validation, the output
// directory, resume, recording finished runs and writing the result files.

#include <atomic>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "starling/sweep/progress.hpp"
#include "starling/sweep/result_store.hpp"
#include "starling/sweep/run_list.hpp"

namespace starling::sweep {

struct SweepOptions {
  std::string sweep_file;
  std::filesystem::path out_dir;
  int jobs = 0;                             ///< worker threads; <= 0: all cores
  bool keep_runs = false;                   ///< keep each run's full outputs in DIR/runs/<id>/
  bool plots = true;
  bool quiet = false;                       ///< no progress bar
  const std::atomic<bool>* stop = nullptr;  ///< SIGINT/SIGTERM: finish nothing new, keep what is done
  /// MPI only: s without a message (workers send one every 2 s) after which
  /// rank 0 takes a worker for dead and reports its runs in flight as lost.
  double mpi_timeout_seconds = 60.0;
};

struct SweepOutcome {
  std::size_t runs = 0;       ///< in the sweep
  std::size_t done = 0;       ///< with a row now (resumed ones included)
  std::size_t resumed = 0;    ///< taken from DIR/runs/ instead of run
  std::size_t failed = 0;     ///< status fault or error (results; not run again on resume)
  std::size_t lost = 0;       ///< no result (internal error or a dead MPI rank); run again on resume
  std::string lost_message;   ///< why the first lost run was lost (e.g. a full disk), for the error message
  bool interrupted = false;   ///< stopped before every run finished: no result tables written
  std::vector<std::filesystem::path> plots;
  std::string plot_warning;   ///< why plots are missing, if they are
};

class SweepSession {
 public:
  /// Reads and validates the sweep file and every run. @throws InputError.
  explicit SweepSession(const SweepOptions& options);

  const SweepSpec& spec() const { return spec_; }
  const RunList& list() const { return list_; }
  const SweepOptions& options() const { return options_; }
  const ResultStore& store() const { return store_; }

  /// Writer side (the only process that writes DIR): checks and creates DIR,
  /// removes result tables of an earlier attempt, loads the stored rows.
  /// @throws InputError for a directory that is not a sweep's.
  void open_output();
  /// Runs still to do, in execution order: seed by seed (so an interrupted
  /// sweep has whole seeds done first), canonical order within a seed.
  std::vector<const RunSpec*> todo() const;
  std::size_t resumed() const { return resumed_; }

  /// A finished run: stores result rows in DIR/runs/ and updates the progress bar.
  void record(const RunSpec& run, RunRow&& row);
  /// Writes runs.csv, aggregate.csv, timing.csv, sweep.yaml and plots if every
  /// run has a row and no stop was requested.
  SweepOutcome finish();

 private:
  SweepOptions options_;
  SweepSpec spec_;
  RunList list_;
  ResultStore store_;
  std::vector<std::optional<RunRow>> rows_;
  std::size_t resumed_ = 0, done_ = 0, failed_ = 0, lost_ = 0;
  std::string lost_message_;
  std::optional<SweepProgress> progress_;
};

/// Runs a whole sweep on this machine's threads.
SweepOutcome run_sweep(const SweepOptions& options);

/// Worker threads for a `jobs` value (<= 0: hardware concurrency).
int resolve_jobs(int jobs);

}  // namespace starling::sweep
