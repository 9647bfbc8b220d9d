// `starling stats RUN_DIR...`: the numbers a comparison judges the claims on
// (docs/REPORTS.md), per run, as JSON on stdout. scripts/paper_results.py reads
// them instead of computing its own statistics.

#include <iostream>

#include "cli/commands.hpp"
#include "starling/report/run_stats.hpp"

namespace starling::cli {

namespace {

std::vector<std::string> g_stats_dirs;

int stats_command() {
  nlohmann::ordered_json runs = nlohmann::ordered_json::array();
  for (const std::string& dir : g_stats_dirs) {
    nlohmann::ordered_json j = report::to_json(report::run_stats(report::load_run(dir)));
    j["dir"] = dir;
    runs.push_back(std::move(j));
  }
  std::cout << nlohmann::ordered_json{{"runs", runs}}.dump(2) << "\n";
  return kExitOk;
}

}  // namespace

void add_stats_command(CLI::App& app) {
  CLI::App* cmd = app.add_subcommand(
      "stats", "Print each run's comparison statistics and avoidance window as JSON (docs/REPORTS.md)");
  cmd->add_option("run_dirs", g_stats_dirs, "Run directories written by `starling run`")->required();
  cmd->callback([] { set_exit_code(stats_command()); });
}

}  // namespace starling::cli
