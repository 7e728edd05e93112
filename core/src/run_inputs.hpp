#pragma once
// Everything `wallbench run` reads before it writes anything (run_case.hpp: bad input throws
// InputError before any output exists): the scenario, its estimate within budget, the plugin and
// its parameters, the checkpoint to resume from, and where the outputs go.
#include <filesystem>
#include <memory>

#include <nlohmann/json.hpp>

#include "wallbench/host/plugin_host.hpp"
#include "wallbench/run_case.hpp"
#include "wallbench/run_estimate.hpp"
#include "wallbench/scenario.hpp"

namespace wallbench {

struct RunInputs {
  Scenario scenario;
  RunEstimate estimate;
  PluginHost host;  // holds the libraries loaded while the run lasts
  std::shared_ptr<LoadedPlugin> plugin;
  ParameterSet params;
  int threads = 0;
  nlohmann::json resumed;  // the checkpoint a resumed run continues from; null for a new run
  std::filesystem::path resumed_file;
  std::filesystem::path out;
  bool resuming() const { return !resumed.is_null(); }
};

RunInputs read_run_inputs(const RunOptions& options);

}  // namespace wallbench
