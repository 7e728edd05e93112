#pragma once
// run.json (README.md "Outputs"): what ran, with what, where and when; written when the run starts
// ("status": "running") and again with its outcome and exit code when it ends.
#include <string>

#include <nlohmann/json.hpp>

#include "run_inputs.hpp"
#include "run_observer.hpp"

namespace wallbench {

// This build's version, as run.json gives it.
const char* wallbench_version();

nlohmann::json run_manifest(const RunOptions& options, const RunInputs& inputs, const Simulation& sim);

// The run's end into `manifest`; returns its exit code (run_case.hpp).
int close_manifest(nlohmann::json& manifest, const RunOutcome& outcome);

}  // namespace wallbench
