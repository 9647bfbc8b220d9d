// `starling`: the command-line front end. Exit codes: 0 success, 1 internal
// error, 2 bad input (scenario, flags, output directory), 3 numerical fault,
// 4 an output could not be written (disk full), 130 interrupted (SIGINT/SIGTERM).

#include <CLI/CLI.hpp>

#include <iostream>

#include "cli/commands.hpp"
#include "starling/common/errors.hpp"

namespace starling::cli {
namespace {
int g_exit_code = kExitOk;
}
void set_exit_code(int code) { g_exit_code = code; }
int exit_code() { return g_exit_code; }
}  // namespace starling::cli

int main(int argc, char** argv) {
  using namespace starling::cli;
  CLI::App app{"Starling: fixed-wing UAV swarm flocking simulator (starling-inspired and Olfati-Saber controllers)"};
  app.set_version_flag("--version", std::string(STARLING_VERSION));
  app.require_subcommand(1);
  add_run_command(app);
  add_render_command(app);
  add_plot_command(app);
  add_compare_command(app);
  add_sweep_command(app);
  add_view_command(app);
  add_stats_command(app);
  add_report_command(app);
  try {
    app.parse(argc, argv);  // runs the chosen sub-command's callback
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? kExitOk : kExitBadInput;
  } catch (const starling::InputError& e) {
    std::cerr << "error: " << e.what() << "\n";
    return kExitBadInput;
  } catch (const starling::OutputError& e) {
    std::cerr << "error: cannot write output: " << e.what() << "\n";
    return kExitOutput;
  } catch (const std::exception& e) {
    std::cerr << "internal error: " << e.what() << "\n";
    return kExitInternal;
  }
  return exit_code();
}
