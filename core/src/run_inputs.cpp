#include "run_inputs.hpp"

#include <omp.h>

#include <cstdio>

#include "run_checkpoint.hpp"

namespace wallbench {
namespace fs = std::filesystem;

namespace {

void read_checkpoint(const RunOptions& opt, RunInputs& in) {
  in.resumed = read_run_checkpoint(opt.resume, in.resumed_file);
  check_checkpoint_matches(in.resumed, in.scenario, in.params, in.plugin->info().name, in.resumed_file);
  if (in.resumed.at("threads").get<int>() != in.threads)
    std::fprintf(stderr,
                 "wallbench: warning: the checkpoint was written with %d thread(s), this run has %d: the particle "
                 "state continues exactly, sums over particles may differ in their last bits (docs/core.md)\n",
                 in.resumed.at("threads").get<int>(), in.threads);
}

}  // namespace

RunInputs read_run_inputs(const RunOptions& opt) {
  RunInputs in;
  in.scenario = load_scenario(opt.scenario, opt.overrides, opt.boundary);
  const Scenario& scenario = in.scenario;
  if (scenario.boundary_name.empty())
    throw InputError(opt.scenario.string() + ": /boundary/name", "no wall treatment chosen",
                     "set boundary.name in the scenario or pass --boundary NAME (`wallbench plugins` lists them)");
  // Before any particle is allocated: would it fit, and within the budget?
  in.estimate = estimate_run(scenario);
  check_run_budget(in.estimate, opt.max_particle_steps, opt.scenario.string());
  in.host.discover(opt.plugin_paths, scenario.plugin_files);
  in.plugin = in.host.find(scenario.boundary_name, opt.boundary.empty() ? opt.scenario.string() + ": /boundary/name" : "--boundary");
  in.params = ParameterSet::resolve(in.plugin->info().parameters, scenario.boundary_params, opt.scenario.string() + ": /boundary/params");
  if (opt.threads > 0) omp_set_num_threads(opt.threads);
  in.threads = omp_get_max_threads();
  if (!opt.resume.empty()) read_checkpoint(opt, in);
  // A resumed run continues in the folder of its checkpoint unless told otherwise.
  in.out = !opt.out.empty()           ? opt.out
           : !in.resumed_file.empty() ? run_folder_of(in.resumed_file)
                                      : fs::path("results") / scenario.name / scenario.boundary_name;
  if (in.resuming() && opt.write_vtk != !in.resumed.at("run").at("vtk").is_null())
    throw InputError(in.resumed_file.string(),
                     std::string("was written by a run ") + (opt.write_vtk ? "without" : "with") + " particle files",
                     opt.write_vtk ? "add --no-vtk, as the run was started" : "drop --no-vtk, as the run was started");
  return in;
}

}  // namespace wallbench
