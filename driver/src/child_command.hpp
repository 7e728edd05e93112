#pragma once
// The command line of one case's child, `wallbench run SCENARIO --boundary B --out DIR ...`. The
// plan fills in what the scenario and the options decide; compare adds the threads once it knows
// how many cases share the machine, and --resume for a case that continues from its checkpoints.
// check-plugin's conformance runs are children of the same kind. argv() is the one place that turns
// it into arguments.
#include <filesystem>
#include <string>
#include <vector>

namespace wallbench::driver {

struct ChildCommand {
  std::filesystem::path scenario;
  std::string boundary;
  std::filesystem::path out_dir;
  std::vector<std::string> sets;          // key.path=value overrides, in the order they apply
  std::vector<std::string> plugin_paths;  // --plugin-path folders
  double max_particle_steps = 0;          // <= 0: no budget
  int threads = 0;                        // <= 0: the run's default
  bool resume = false;                    // continue from the newest checkpoint in out_dir
  std::filesystem::path resume_from;      // with resume: this checkpoint file instead
  bool write_vtk = true;                  // false: --no-vtk

  // The arguments after the executable's name, starting with "run".
  std::vector<std::string> argv() const;
};

}  // namespace wallbench::driver
