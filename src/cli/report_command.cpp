// `starling report SWEEP_DIR [--figures F ...] [--digits N]`: a sweep's
// aggregate.csv as a Markdown table on stdout (docs/SWEEPS.md).

#include <iostream>

#include "cli/commands.hpp"
#include "starling/sweep/report_table.hpp"

namespace starling::cli {

namespace {

std::string g_report_dir;
std::vector<std::string> g_report_figures = sweep::default_report_figures();
int g_report_digits = 3;

int report_command() {
  std::cout << sweep::aggregate_table(std::filesystem::path(g_report_dir) / "aggregate.csv", g_report_figures,
                                      g_report_digits);
  return kExitOk;
}

}  // namespace

void add_report_command(CLI::App& app) {
  CLI::App* cmd =
      app.add_subcommand("report", "Print a sweep's aggregate.csv as a Markdown table (docs/SWEEPS.md)");
  cmd->add_option("sweep_dir", g_report_dir, "Output directory of `starling sweep`")->required();
  cmd->add_option("--figures", g_report_figures,
                  "Figures to show, as named in aggregate.csv without .mean (default: safety.min order.mean "
                  "min_obstacle_clearance.min tracking_error.mean final.tracking_error contacts.uav_contact_steps)");
  cmd->add_option("--digits", g_report_digits, "Significant digits (default 3)")->check(CLI::Range(1, 17));
  cmd->callback([] { set_exit_code(report_command()); });
}

}  // namespace starling::cli
