// Rendering a case's `wallbench run` command line (child_command.hpp).
#include "child_command.hpp"

#include "wallbench/driver/report.hpp"

namespace wallbench::driver {

std::vector<std::string> ChildCommand::argv() const {
  std::vector<std::string> args = {"run", scenario.string(), "--boundary", boundary, "--out", out_dir.string(), "--quiet"};
  const auto option = [&](const char* name, const std::string& value) {
    args.push_back(name);
    args.push_back(value);
  };
  if (threads > 0) option("--threads", std::to_string(threads));
  for (const auto& s : sets) option("--set", s);
  for (const auto& p : plugin_paths) option("--plugin-path", p);
  if (max_particle_steps > 0) option("--max-particle-steps", format_number(max_particle_steps, 17));
  if (!write_vtk) args.push_back("--no-vtk");
  if (resume) option("--resume", resume_from.empty() ? out_dir.string() : resume_from.string());
  return args;
}

}  // namespace wallbench::driver
