// wallbench: the one CLI (README.md "Command line").
//   wallbench plugins [--json]
//   wallbench run SCENARIO.json --boundary NAME [--out DIR] [--set key.path=value ...] [--threads N]
//   wallbench compare SCENARIO.json [...]           (driver/)
//   wallbench check-plugin LIB [--checks ...]       (driver/: the conformance checks on one library)
//   wallbench new-plugin NAME [--dir D]             (driver/: an out-of-tree plugin project)
// Exit codes: 0 ok, 1 baseline check failed, 2 bad input, 3 run diverged, 4 run failed.
#include <signal.h>
#include <sys/prctl.h>
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <cstdlib>
#include <cstdio>
#include <iostream>

#include "wallbench/driver/check_plugin.hpp"
#include "wallbench/driver/compare.hpp"
#include "wallbench/driver/figures_command.hpp"
#include "wallbench/driver/scheduler.hpp"
#include "wallbench/errors.hpp"
#include "wallbench/host/plugin_host.hpp"
#include "wallbench/host/plugin_usage.hpp"
#include "wallbench/run_case.hpp"

namespace {

int list_plugins(bool as_json, bool as_markdown, const std::vector<std::string>& paths) {
  wallbench::PluginHost host;
  std::vector<std::filesystem::path> folders(paths.begin(), paths.end());
  host.discover(folders, {});
  if (as_markdown) {  // each plugin's Usage table, as its header carries it
    for (const auto& p : host.plugins()) std::cout << "### " << p->info().name << "\n\n" << wallbench::usage_table(p->info()) << '\n';
  } else if (as_json) {
    nlohmann::json all = nlohmann::json::array();
    for (const auto& p : host.plugins()) all.push_back(p->describe());
    std::cout << all.dump(2) << '\n';
  } else {
    for (const auto& p : host.plugins()) {
      std::cout << p->info().name << "  " << p->info().version << "  (API " << p->api_version() << ")  " << p->path().string() << "\n    "
                << p->info().summary << "\n    " << p->info().reference << '\n';
      const auto& c = p->info().containers;
      std::cout << "    containers: corners of " << c.min_corner_angle_deg << "° or wider, "
                << (c.reentrant_corners ? "re-entrant corners" : "no re-entrant corner")
                << (c.limitation.empty() ? "" : " (" + c.limitation + ")") << '\n';
      const auto& m = p->info().moving_walls;
      std::cout << "    moving walls: " << (m.supported ? m.form : "not supported")
                << (m.limitation.empty() ? "" : " (" + m.limitation + ")") << '\n';
      for (const auto& s : p->info().parameters)
        std::cout << "      " << s.name << " = " << s.default_value.dump() << (s.unit.empty() ? "" : " [" + s.unit + "]") << "  "
                  << s.description << '\n';
    }
  }
  for (const auto& s : host.shadowed()) std::cerr << "wallbench: note: " << s << '\n';
  for (const auto& s : host.problems()) std::cerr << "wallbench: warning: skipped " << s << '\n';
  return 0;
}

}  // namespace

// A run started by `compare` ends when the driver does, however the driver ended.
static void die_with_the_driver() {
  const char* driver = std::getenv(wallbench::driver::kDriverPidVariable);
  if (!driver) return;
  ::prctl(PR_SET_PDEATHSIG, SIGKILL);
  if (std::to_string(::getppid()) != driver) std::_Exit(wallbench::kExitFailed);  // it died before the prctl
}

int main(int argc, char** argv) {
  CLI::App app{"wallbench — a testbed for SPH wall boundary treatments"};
  app.require_subcommand(1);
  int exit_code = 0;

  auto* plugins = app.add_subcommand("plugins", "list discovered boundary plugins");
  bool as_json = false;
  std::vector<std::string> plugin_paths;
  bool as_markdown = false;
  plugins->add_flag("--json", as_json, "print a JSON array");
  plugins->add_flag("--markdown", as_markdown, "print each plugin's Usage table (parameter, meaning, unit, default)");
  plugins->add_option("--plugin-path", plugin_paths, "extra folder to search for plugins")->take_all();
  plugins->callback([&] { exit_code = list_plugins(as_json, as_markdown, plugin_paths); });

  auto* run = app.add_subcommand("run", "run one scenario under one boundary plugin");
  wallbench::RunOptions opt;
  std::string scenario, out, resume;
  std::vector<std::string> run_plugin_paths;
  bool no_vtk = false;
  run->add_option("scenario", scenario, "scenario JSON file")->required();
  run->add_option("--boundary,-b", opt.boundary, "boundary plugin name (default: the scenario's boundary.name)");
  run->add_option("--out,-o", out, "output folder (default results/<scenario>/<boundary>)");
  run->add_option("--set", opt.overrides, "override a scenario key: key.path=value")->take_all();
  run->add_option("--threads", opt.threads, "OpenMP threads (default: all cores)");
  run->add_option("--plugin-path", run_plugin_paths, "extra folder to search for plugins")->take_all();
  run->add_option("--resume", resume, "continue from a checkpoint file, or the newest checkpoint of a run folder");
  run->add_option("--max-particle-steps", opt.max_particle_steps,
                  "refuse (exit 2) a scenario estimated to need more particle-steps than this");
  run->add_flag("--quiet,-q", opt.quiet, "no progress line");
  run->add_flag("--no-vtk", no_vtk, "do not write particles.pvd / vtk frames");
  run->callback([&] {
    die_with_the_driver();
    opt.scenario = scenario;
    opt.out = out;
    opt.resume = resume;
    opt.write_vtk = !no_vtk;
    opt.plugin_paths.assign(run_plugin_paths.begin(), run_plugin_paths.end());
    exit_code = wallbench::run_case(opt);
  });

  wallbench::driver::register_compare_command(app, exit_code);
  wallbench::driver::register_check_plugin_command(app, exit_code);
  wallbench::driver::register_new_plugin_command(app, exit_code);
  wallbench::driver::register_figures_command(app, exit_code);

  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    app.exit(e);
    return wallbench::kExitBadInput;
  } catch (const wallbench::InputError& e) {
    std::fprintf(stderr, "wallbench: error: %s\n", e.what());
    return wallbench::kExitBadInput;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "wallbench: error: %s\n", e.what());
    return wallbench::kExitFailed;
  }
  return exit_code;
}
