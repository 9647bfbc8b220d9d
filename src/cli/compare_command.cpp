// `starling compare SCENARIO [--seeds N] [--out DIR] [--jobs N] [--controllers A,B] [--set k=v ...]`:
// both controllers over the same seeds, figures and a report (docs/REPORTS.md).

#include <atomic>
#include <csignal>
#include <iostream>

#include "cli/commands.hpp"
#include "starling/sweep/compare.hpp"

namespace starling::cli {

namespace {

std::atomic<bool> g_stop{false};
extern "C" void on_compare_signal(int) { g_stop.store(true); }

sweep::CompareOptions g_compare;
std::string g_size = "1200x750";

int compare_command() {
  g_compare.size = report::FigureSize::parse(g_size);
  g_compare.stop = &g_stop;
  std::signal(SIGINT, on_compare_signal);
  std::signal(SIGTERM, on_compare_signal);
  try {
    const sweep::CompareResult r = sweep::run_compare(g_compare, std::cerr);
    switch (r.status) {
      case sweep::CompareStatus::complete:
        return kExitOk;
      case sweep::CompareStatus::runs_incomplete:
        std::cerr << "error: " << r.incomplete_runs << " run(s) stopped on a numerical fault; the report marks them\n";
        return kExitFault;
      case sweep::CompareStatus::interrupted:
        std::cerr << "interrupted: no report written; finished runs are kept in " << r.out_dir.string() << "/runs\n";
        return kExitInterrupted;
    }
  } catch (const report::GnuplotError& e) {
    std::cerr << "error: " << e.what() << "\n";
    return kExitInternal;
  }
  return kExitInternal;
}

}  // namespace

void add_compare_command(CLI::App& app) {
  CLI::App* cmd = app.add_subcommand(
      "compare", "Run a scenario with two controllers over the same seeds and write a report (docs/REPORTS.md)");
  cmd->add_option("scenario", g_compare.scenario_path, "Scenario YAML file (docs/SCENARIOS.md)")->required();
  cmd->add_option("--seeds", g_compare.seeds, "Number of seeds per controller (default 3)")->check(CLI::Range(1, 1000));
  cmd->add_option("--first-seed", g_compare.first_seed, "First seed (default 1): seeds S .. S+N-1");
  cmd->add_option("--out,-o", g_compare.out_dir, "Output directory (default: out/compare_<scenario name>)");
  cmd->add_option("--jobs,-j,--threads", g_compare.jobs,
                  "Runs at once, each on one thread (default 0: one per core; --threads is its old name)")
      ->check(CLI::Range(0, 1024));
  cmd->add_option("--controllers", g_compare.controllers,
                  "Proposed and baseline controller types (default starling,olfati_saber)")
      ->delimiter(',')
      ->expected(2);
  cmd->add_option("--set", g_compare.sets, "Override a scenario value for every run: key.path=value (repeatable)");
  cmd->add_option("--size", g_size, "Size of each comparison figure, WIDTHxHEIGHT pixels (default 1200x750)");
  cmd->add_flag("--plot-runs", g_compare.plot_runs, "Also draw every run's own figures into runs/.../plots");
  cmd->add_flag("--force,-f", g_compare.force, "Write into a non-empty output directory");
  cmd->add_flag("--quiet,-q", g_compare.quiet, "No progress output");
  cmd->callback([] { set_exit_code(compare_command()); });
}

}  // namespace starling::cli
