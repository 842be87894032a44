#pragma once
// The subcommands of the `pendular` program (DESIGN.md, command-line contract).
#include <CLI/CLI.hpp>

namespace pendular::app {

// Each adds its subcommand to `app` and returns the function to run when chosen.
// The function returns the exit code (0 ok, 1 failed run, 2 bad input: InputError).
using Command = std::function<int()>;
Command add_plugins_command(CLI::App& app);
Command add_bridge_command(CLI::App& app);
Command add_verify_command(CLI::App& app);
Command add_run_command(CLI::App& app);
Command add_sff_command(CLI::App& app);
Command add_study_command(CLI::App& app);

}  // namespace pendular::app
