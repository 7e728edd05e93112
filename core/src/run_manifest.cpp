#include "run_manifest.hpp"

#include <Eigen/Core>
#include <boost/version.hpp>

#include "process_facts.hpp"
#include "wallbench/geometry/version.hpp"

// Build facts, defined for this one source (core/CMakeLists.txt): a new commit recompiles it only.
#ifndef WALLBENCH_GIT_SHA
#define WALLBENCH_GIT_SHA "unknown"
#endif
#ifndef WALLBENCH_VERSION
#define WALLBENCH_VERSION "0"
#endif
#ifndef WALLBENCH_CXX_FLAGS
#define WALLBENCH_CXX_FLAGS ""
#endif

namespace wallbench {
namespace fs = std::filesystem;
using nlohmann::json;

const char* wallbench_version() { return WALLBENCH_VERSION; }

namespace {

json libraries() {
  return {{"boost", BOOST_LIB_VERSION},
          {"eigen",
           std::to_string(EIGEN_WORLD_VERSION) + "." + std::to_string(EIGEN_MAJOR_VERSION) + "." + std::to_string(EIGEN_MINOR_VERSION)},
          {"nlohmann_json", std::to_string(NLOHMANN_JSON_VERSION_MAJOR) + "." + std::to_string(NLOHMANN_JSON_VERSION_MINOR) + "." +
                                std::to_string(NLOHMANN_JSON_VERSION_PATCH)},
          {"geometry", geometry::backend_version()},
          {"openmp", _OPENMP}};
}

}  // namespace

json run_manifest(const RunOptions& opt, const RunInputs& in, const Simulation& sim) {
  const auto& plugin = *in.plugin;
  const auto& estimate = in.estimate;
  json manifest = {{"scenario_file", fs::absolute(opt.scenario).string()},
                   {"scenario", in.scenario.resolved},
                   {"overrides", opt.overrides},
                   {"plugin",
                    {{"name", plugin.info().name},
                     {"version", plugin.info().version},
                     {"path", plugin.path().string()},
                     {"hash", file_hash(plugin.path())},
                     {"api_version", plugin.api_version()},
                     {"parameters", in.params.values()},
                     {"reference", plugin.info().reference}}},
                   {"core", {{"version", WALLBENCH_VERSION}, {"git_sha", WALLBENCH_GIT_SHA}}},
                   {"compiler", {{"id", "g++ " __VERSION__}, {"flags", WALLBENCH_CXX_FLAGS}}},
                   {"libraries", libraries()},
                   {"threads", in.threads},
                   {"host", hostname()},
                   {"start_time", now_iso()},
                   {"estimate",
                    {{"fluid_particles", estimate.fluid_particles},
                     {"wall_particles", estimate.wall_particles},
                     {"time_step", estimate.time_step},
                     {"steps", estimate.steps},
                     {"particle_steps", estimate.particle_steps},
                     {"memory_mb", estimate.memory_mb}}},
                   {"status", "running"}};
  if (in.resuming())
    manifest["resumed_from"] = {{"checkpoint", fs::absolute(in.resumed_file).string()}, {"step", sim.steps()}, {"time", sim.time()}};
  return manifest;
}

int close_manifest(json& manifest, const RunOutcome& outcome) {
  const std::string& status = outcome.status;
  manifest["status"] = status;
  manifest["message"] = outcome.message;
  manifest["end_time"] = now_iso();
  manifest["exit_code"] = status == "ok"           ? kExitOk
                          : status == "diverged"   ? kExitDiverged
                          : status == "unbalanced" ? kExitUnbalanced
                                                   : kExitFailed;
  return manifest["exit_code"].get<int>();
}

}  // namespace wallbench
