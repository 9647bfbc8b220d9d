// `starling`: the command-line front end. Exit codes: 0 success, 1 internal
// error, 2 bad input (scenario, flags, output directory), 3 numerical fault,
// 4 an output could not be written (disk full), 130 interrupted (SIGINT/SIGTERM).

#include <CLI/CLI.hpp>

#include <iostream>
#include <string>

#include "cli/commands.hpp"
#include "starling/common/sanitizers.hpp"
#include "starling/sweep/mpi_sweep.hpp"
#include "starling/common/errors.hpp"

namespace starling::cli {
namespace {
int g_exit_code = kExitOk;
}
void set_exit_code(int code) { g_exit_code = code; }
int exit_code() { return g_exit_code; }
}  // namespace starling::cli

namespace {

/// `starling --version`: the version and what this build can do, e.g.
/// "0.1.0 (renderer: yes, mpi: no, sanitizer: none)". Tests read it to skip
/// what the executable under test was built without.
std::string build_description() {
#if defined(STARLING_HAVE_RENDER)
  const char* renderer = "yes";
#else
  const char* renderer = "no";
#endif
  const char* mpi = starling::sweep::mpi_available() ? "yes" : "no";
#if defined(STARLING_UNDER_ASAN)
  const char* sanitizer = "address";
#elif defined(STARLING_UNDER_TSAN)
  const char* sanitizer = "thread";
#else
  const char* sanitizer = "none";
#endif
  return std::string(STARLING_VERSION) + " (renderer: " + renderer + ", mpi: " + mpi + ", sanitizer: " + sanitizer +
         ")";
}

}  // namespace

int main(int argc, char** argv) {
  using namespace starling::cli;
  CLI::App app{"Starling: fixed-wing UAV swarm flocking simulator (starling-inspired and Olfati-Saber controllers)"};
  app.set_version_flag("--version", build_description());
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
