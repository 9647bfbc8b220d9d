#pragma once
// Sub-commands of the `starling` executable. Each command file registers its
// sub-command with a callback that does the work and reports its exit code
// through set_exit_code(); main() adds them all and maps exceptions to codes.

#include <CLI/CLI.hpp>

namespace starling::cli {

/// Exit codes shared by every command.
inline constexpr int kExitOk = 0;
inline constexpr int kExitInternal = 1;
inline constexpr int kExitBadInput = 2;
inline constexpr int kExitFault = 3;
inline constexpr int kExitOutput = 4;  ///< an output could not be written (disk full, permissions)
inline constexpr int kExitInterrupted = 130;

void set_exit_code(int code);
int exit_code();

void add_run_command(CLI::App& app);
void add_render_command(CLI::App& app);
void add_plot_command(CLI::App& app);
void add_compare_command(CLI::App& app);
void add_sweep_command(CLI::App& app);
void add_view_command(CLI::App& app);
void add_stats_command(CLI::App& app);
void add_report_command(CLI::App& app);

}  // namespace starling::cli
