// `starling`: the command-line front end. Exit codes: 0 success, 1 internal
// error, 2 bad input (scenario, flags, output directory), 3 numerical fault,
// 130 interrupted (SIGINT/SIGTERM).

#include <CLI/CLI.hpp>

#include <iostream>

#include "cli/commands.hpp"
#include "starling/common/errors.hpp"

int main(int argc, char** argv) {
  CLI::App app{"Starling: fixed-wing UAV swarm flocking simulator (starling-inspired and Olfati-Saber controllers)"};
  app.set_version_flag("--version", std::string(STARLING_VERSION));
  app.require_subcommand(1);
  starling::cli::add_run_command(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : 2;
  }
  try {
    return starling::cli::dispatch(app);
  } catch (const starling::InputError& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "internal error: " << e.what() << "\n";
    return 1;
  }
}
