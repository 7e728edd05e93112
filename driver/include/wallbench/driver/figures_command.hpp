#pragma once
// `wallbench figures [--json]`: the figure catalogue (figure_catalogue.hpp) as the markdown of
// docs/metrics.md "Every figure", or as the JSON written beside every comparison.
#include <CLI/CLI.hpp>

namespace wallbench::driver {

// exit_code: 0.
void register_figures_command(CLI::App& app, int& exit_code);

}  // namespace wallbench::driver
