// `starling sweep SWEEP.yaml --out DIR [--jobs N] [--keep-runs] [--no-plots] [--quiet]`
// (docs/SWEEPS.md). Under `mpirun`/`srun` of an MPI build, rank 0 hands runs
// out to the other ranks (src/sweep/mpi_sweep.cpp).

#include <atomic>
#include <csignal>
#include <iostream>

#include "cli/commands.hpp"
#include "starling/sweep/mpi_sweep.hpp"
#include "starling/sweep/sweep.hpp"

namespace starling::cli {

namespace {

std::atomic<bool> g_stop{false};
extern "C" void on_sweep_signal(int) { g_stop.store(true); }

struct SweepArgs {
  std::string file;
  std::string out;
  int jobs = 0;
  bool keep_runs = false;
  bool no_plots = false;
  bool quiet = false;
  double mpi_timeout = 60.0;
} g_sweep;

int sweep_command() {
  sweep::SweepOptions options;
  options.sweep_file = g_sweep.file;
  options.out_dir = g_sweep.out;
  options.jobs = g_sweep.jobs;
  options.keep_runs = g_sweep.keep_runs;
  options.plots = !g_sweep.no_plots;
  options.quiet = g_sweep.quiet;
  options.stop = &g_stop;
  options.mpi_timeout_seconds = g_sweep.mpi_timeout;
  std::signal(SIGINT, on_sweep_signal);
  std::signal(SIGTERM, on_sweep_signal);

  sweep::SweepOutcome r;
  if (sweep::mpi_launched()) {
    const auto m = sweep::run_sweep_mpi(options);
    if (!m.writer) return m.exit_code;  // ranks other than 0: rank 0 reports
    r = m.outcome;
  } else {
    r = sweep::run_sweep(options);
  }
  const std::string dir = options.out_dir.string();
  if (r.interrupted) {
    std::cerr << "interrupted: " << r.done << " of " << r.runs << " runs done and kept in " << dir
              << "/runs/; run the same command again to resume\n";
    return kExitInterrupted;
  }
  if (!r.plot_warning.empty()) std::cerr << "warning: no plots: " << r.plot_warning << "\n";
  if (!g_sweep.quiet)
    std::cerr << "sweep: " << r.runs << " runs (" << r.resumed << " resumed), " << r.failed << " failed, " << r.lost
              << " lost; tables in " << dir << "/runs.csv and " << dir << "/aggregate.csv"
              << (r.plots.empty() ? "" : ", plots in " + dir + "/plots/") << "\n";
  if (r.lost > 0) {
    std::cerr << "error: " << r.lost << " runs lost (status lost in runs.csv"
              << (r.lost_message.empty() ? "" : "; the first: " + r.lost_message)
              << "); run the same command again to retry them\n";
    return kExitInternal;
  }
  return kExitOk;
}

}  // namespace

void add_sweep_command(CLI::App& app) {
  CLI::App* cmd = app.add_subcommand("sweep", "Monte Carlo and parameter studies over seeds, controllers and a grid "
                                              "of scenario values (docs/SWEEPS.md)");
  cmd->add_option("sweep", g_sweep.file, "Sweep YAML file (docs/SWEEPS.md)")->required();
  cmd->add_option("--out,-o", g_sweep.out, "Output directory (resumed if it holds this sweep)")->required();
  cmd->add_option("--jobs,-j", g_sweep.jobs,
                  "Runs in parallel, each single-threaded (default 0: all cores; under MPI: per rank, default 1)")
      ->check(CLI::Range(0, 4096));
  cmd->add_flag("--keep-runs", g_sweep.keep_runs, "Keep every run's full outputs (trajectories) in DIR/runs/<run_id>/");
  cmd->add_flag("--no-plots", g_sweep.no_plots, "Do not draw the figures (gnuplot)");
  cmd->add_flag("--quiet,-q", g_sweep.quiet, "No progress bar");
  cmd->add_option("--mpi-timeout", g_sweep.mpi_timeout,
                  "MPI: seconds without a word from a worker rank before its runs in flight are reported lost "
                  "(default 60; matters only with mpirun --enable-recovery)")
      ->check(CLI::Range(5.0, 1e6));
  cmd->callback([] { set_exit_code(sweep_command()); });
}

}  // namespace starling::cli
