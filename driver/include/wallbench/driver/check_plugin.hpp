#pragma once
// `wallbench check-plugin LIB` (the conformance checks of conformance.hpp on any plugin library,
// from an install) and `wallbench new-plugin NAME` (a ready-to-build out-of-tree plugin project):
// the plugin SDK's two commands (docs/writing-a-plugin.md).
#include <CLI/CLI.hpp>

namespace wallbench::driver {

// exit_code: 0 every check passed, 1 a check failed, 2 bad input (no such library, not a plugin).
void register_check_plugin_command(CLI::App& app, int& exit_code);
// exit_code: 0 written, 2 bad input (a name that is not an identifier, a folder that exists).
void register_new_plugin_command(CLI::App& app, int& exit_code);

}  // namespace wallbench::driver
