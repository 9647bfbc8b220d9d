// `starling plot RUN_DIR [--size WxH]`: the figures of a recorded run (docs/REPORTS.md).

#include <iostream>

#include "cli/commands.hpp"
#include "starling/report/plot_run.hpp"

namespace starling::cli {

namespace {

struct PlotArgs {
  std::string run_dir;
  std::string size = "1200x750";
  std::string out;
  bool quiet = false;
} g_plot;

int plot_command() {
  const report::FigureSize size = report::FigureSize::parse(g_plot.size);
  const report::RunData run = report::load_run(g_plot.run_dir);
  const std::filesystem::path out =
      g_plot.out.empty() ? std::filesystem::path(g_plot.run_dir) / "plots" : std::filesystem::path(g_plot.out);
  try {
    const auto files = report::plot_run(run, out, size);
    if (!g_plot.quiet) std::cerr << "plot: " << files.size() << " figures in " << out.string() << "\n";
  } catch (const report::GnuplotError& e) {
    std::cerr << "error: " << e.what() << "\n";
    return kExitInternal;
  }
  return kExitOk;
}

}  // namespace

void add_plot_command(CLI::App& app) {
  CLI::App* cmd =
      app.add_subcommand("plot", "Draw the figures of a recorded run into RUN_DIR/plots/ (docs/REPORTS.md)");
  cmd->add_option("run_dir", g_plot.run_dir, "Run directory written by `starling run`")->required();
  cmd->add_option("--size", g_plot.size, "Figure size in pixels, WIDTHxHEIGHT (default 1200x750)");
  cmd->add_option("--out,-o", g_plot.out, "Write the PNGs here instead of RUN_DIR/plots");
  cmd->add_flag("--quiet,-q", g_plot.quiet, "No progress output");
  cmd->callback([] { set_exit_code(plot_command()); });
}

}  // namespace starling::cli
