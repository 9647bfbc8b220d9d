#pragma once
// Sub-command registration and dispatch for the `starling` executable.

#include <CLI/CLI.hpp>

namespace starling::cli {

void add_run_command(CLI::App& app);
/// Runs whichever sub-command was parsed; returns the process exit code.
int dispatch(CLI::App& app);

}  // namespace starling::cli
