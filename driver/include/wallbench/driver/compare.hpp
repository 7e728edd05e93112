#pragma once
// `wallbench compare`: registers the subcommand on the CLI.
#include <CLI/CLI.hpp>

namespace wallbench::driver {

// Adds the "compare" subcommand to `app`. `exit_code` receives the command's exit code
// (0 ok, 1 baseline check failed, 2 bad input) when the subcommand runs.
void register_compare_command(CLI::App& app, int& exit_code);

}  // namespace wallbench::driver
