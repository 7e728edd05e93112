// `wallbench compare`: one scenario under many plugins, each as its own `wallbench run` child.
// This file decides *which* cases run (boundaries x spacings, timeouts, threads); scheduler.cpp
// decides *how* (local child processes); report.cpp and baseline.cpp turn results into tables,
// JUnit and exit codes; experiments/plots/plot_comparison.py draws the figures.
#include "wallbench/driver/compare.hpp"

#include <sched.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <memory>
#include <set>
#include <sstream>
#include <thread>

#include <nlohmann/json.hpp>

#include "wallbench/driver/baseline.hpp"
#include "wallbench/driver/cases.hpp"
#include "wallbench/driver/installed_files.hpp"
#include "wallbench/driver/report.hpp"
#include "wallbench/driver/scheduler.hpp"
#include "wallbench/errors.hpp"
#include "wallbench/scenario.hpp"


namespace fs = std::filesystem;
using nlohmann::json;

namespace wallbench::driver {

namespace {

constexpr double kDefaultCaseTimeout = 1800.0;  // s, when neither --case-timeout nor the scenario says
constexpr const char* kPython = "/usr/bin/python3";  // Debian's, which has python3-matplotlib

struct Options {
  std::string scenario;
  std::vector<std::string> boundaries;
  std::string out;
  int jobs = 0;
  std::vector<std::string> sets;
  double case_timeout = 0.0;
  std::string baseline, junit, write_baseline;
  int refine = 0;
  std::vector<std::string> plugin_paths;
  int threads_per_case = 0;
  bool no_plots = false;
  std::string resume;        // DIR of a compare to pick up (its study.json says what it was)
  double max_particle_steps = 0;
  std::string command_line;  // for the baseline's "command"
};

// DIR/study.json: what a compare was asked, so that `compare --resume DIR` rebuilds the same cases.
constexpr const char* kStudyFormat = "wallbench-compare-study-1";
json study_of(const Options& o) {
  return {{"format", kStudyFormat}, {"scenario", fs::absolute(o.scenario).string()}, {"boundaries", o.boundaries},
          {"sets", o.sets}, {"refine", o.refine}, {"plugin_paths", o.plugin_paths}, {"case_timeout", o.case_timeout},
          {"threads_per_case", o.threads_per_case}, {"jobs", o.jobs}, {"max_particle_steps", o.max_particle_steps},
          {"command_line", o.command_line}};
}

// The study of DIR with what may change on resuming (how many at a time, how long, the gate) from
// the command line; what defines the cases (scenario, --set, --boundaries, --refine) may not.
Options resumed_options(const Options& given) {
  const fs::path file = fs::path(given.resume) / "study.json";
  std::ifstream in(file);
  if (!in) throw InputError(file.string(), "not found", "pass the --out folder of an earlier `wallbench compare` (it writes study.json)");
  json j;
  try {
    j = json::parse(in);
  } catch (const std::exception& e) {
    throw InputError(file.string(), std::string("is not valid JSON: ") + e.what(), "pass the --out folder of an earlier compare");
  }
  if (j.value("format", "") != kStudyFormat) throw InputError(file.string(), "is not a compare study file", "pass the --out folder of an earlier compare");
  if (!given.scenario.empty() || !given.sets.empty() || !given.boundaries.empty() || given.refine != 0 || !given.out.empty())
    throw InputError("--resume " + given.resume, "continues the study as it was defined; a scenario, --set, --boundaries, --refine or --out cannot be given with it",
                     "drop them (study.json holds them), or start a new compare in another folder");
  Options o = given;
  try {
    o.scenario = j.at("scenario");
    o.boundaries = j.at("boundaries").get<std::vector<std::string>>();
    o.sets = j.at("sets").get<std::vector<std::string>>();
    o.refine = j.at("refine");
    o.plugin_paths = j.at("plugin_paths").get<std::vector<std::string>>();
    if (given.case_timeout <= 0) o.case_timeout = j.at("case_timeout");
    if (given.threads_per_case <= 0) o.threads_per_case = j.at("threads_per_case");
    if (given.jobs <= 0) o.jobs = j.at("jobs");
    if (given.max_particle_steps <= 0) o.max_particle_steps = j.value("max_particle_steps", 0.0);
    o.command_line = j.at("command_line");
  } catch (const json::exception& e) {
    throw InputError(file.string(), std::string("is incomplete: ") + e.what(), "start a new compare");
  }
  o.out = given.resume;
  return o;
}

// DIR/<case>/case.json: the driver's verdict on a case, written as soon as it finishes, so a
// study killed later still knows which of its cases are done.
void write_case_record(const CaseResult& r) {
  const json j = {{"status", r.status}, {"exit_code", r.exit_code}, {"signal", r.signal}, {"elapsed_s", r.elapsed_s}, {"note", r.note}};
  std::ofstream(r.spec.out_dir / "case.json.tmp") << j.dump(2);
  std::error_code ec;
  fs::rename(r.spec.out_dir / "case.json.tmp", r.spec.out_dir / "case.json", ec);
}

// A case of a resumed study is done when its record says so and its summary is still there.
// Interrupted and timed-out cases run again (continuing from their checkpoints when they have
// any: a longer --case-timeout then finishes them); ok, diverged, failed, crashed and
// unsupported are results, and would repeat.
bool reuse_finished_case(CaseResult& r) {
  std::ifstream in(r.spec.out_dir / "case.json");
  if (!in) return false;
  try {
    const json j = json::parse(in);
    r.status = j.at("status");
    r.exit_code = j.at("exit_code");
    r.signal = j.at("signal");
    r.elapsed_s = j.at("elapsed_s");
    r.note = j.at("note");
  } catch (const std::exception&) {
    return false;
  }
  if (r.status == "interrupted" || r.status == "timeout") return false;
  std::ifstream sin(r.spec.out_dir / "summary.json");
  if (sin) {
    try { r.summary = json::parse(sin); } catch (const std::exception&) { r.summary = nullptr; }
  }
  return !r.summary.is_null() || r.status == "crashed" || r.status == "failed";
}

bool has_checkpoint(const fs::path& run_dir) {
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(run_dir / "checkpoints", ec))
    if (e.path().extension() == ".cbor") return true;
  return false;
}

int available_cpus() {
  cpu_set_t set;
  CPU_ZERO(&set);
  if (sched_getaffinity(0, sizeof set, &set) == 0) return std::max(1, CPU_COUNT(&set));
  return std::max(1u, std::thread::hardware_concurrency());
}

double number_at(const json& doc, const std::string& pointer, double fallback) {
  const auto* v = find_value(doc, pointer);
  return v && v->is_number() ? v->get<double>() : fallback;
}

struct PluginInfo {
  std::string name, path;
};

std::vector<PluginInfo> parse_plugin_list(const CapturedRun& r, const std::string& what) {
  if (r.exit_code != 0) {
    std::string err = r.err;
    while (!err.empty() && (err.back() == '\n' || err.back() == '\r')) err.pop_back();
    throw InputError("wallbench plugins --json" + what, "failed (exit " + std::to_string(r.exit_code) + "): " + err,
                     "check the --plugin-path folders and WALLBENCH_PLUGIN_PATH");
  }
  std::vector<PluginInfo> out;
  try {
    for (const auto& p : json::parse(r.out)) out.push_back({p.at("name").get<std::string>(), p.value("path", "")});
  } catch (const std::exception& e) {
    throw InputError("wallbench plugins --json" + what, std::string("unreadable output: ") + e.what(), "");
  }
  return out;
}

// Every plugin `run` can load for this scenario: the ones discovered in the usual places plus the
// scenario's explicit "plugins" library paths (relative to the scenario file).
std::vector<PluginInfo> discover_plugins(const std::string& exe, const Options& o, const json& scenario,
                                         const fs::path& scenario_path) {
  std::vector<std::string> args = {"plugins", "--json"};
  for (const auto& p : o.plugin_paths) { args.push_back("--plugin-path"); args.push_back(p); }
  auto found = parse_plugin_list(run_capture(exe, args), "");
  if (scenario.contains("plugins") && scenario["plugins"].is_array()) {
    std::set<std::string> libs;
    std::vector<std::string> extra = args;
    for (const auto& lib : scenario["plugins"]) {
      if (!lib.is_string()) continue;
      fs::path p = lib.get<std::string>();
      if (p.is_relative()) p = scenario_path.parent_path() / p;
      std::error_code ec;
      auto canon = fs::weakly_canonical(p, ec);
      libs.insert(canon.string());
      extra.push_back("--plugin-path");
      extra.push_back(canon.parent_path().string());
    }
    for (const auto& pi : parse_plugin_list(run_capture(exe, extra), " (with the scenario's plugin folders)")) {
      std::error_code ec;
      if (!libs.count(fs::weakly_canonical(pi.path, ec).string())) continue;
      bool dup = false;
      for (const auto& f : found) dup = dup || f.name == pi.name;
      if (!dup) found.push_back(pi);
    }
  }
  return found;
}

std::string join(const std::vector<std::string>& v, const std::string& sep) {
  std::string s;
  for (const auto& x : v) s += (s.empty() ? "" : sep) + x;
  return s;
}

std::string dx_label(double dx) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "dx_%.4g", dx);
  return buf;
}

fs::path find_plot_script() {
  if (const char* env = std::getenv("WALLBENCH_PLOT_SCRIPT")) return env;
  return find_installed_file("experiments/plots/plot_comparison.py");
}

void make_plots(const fs::path& out_dir) {
  const fs::path script = find_plot_script();
  if (script.empty()) {
    std::cerr << "wallbench compare: warning: plot script plot_comparison.py not found; no plots "
                 "(set WALLBENCH_PLOT_SCRIPT)\n";
    return;
  }
  if (access(kPython, X_OK) != 0) {
    std::cerr << "wallbench compare: warning: " << kPython
              << " not found; no plots (install python3-matplotlib: apt-get install python3-matplotlib)\n";
    return;
  }
  std::cerr << "wallbench compare: plotting (" << script.string() << ")\n";
  auto r = run_capture(kPython, {script.string(), "--dir", out_dir.string()});
  if (!r.err.empty()) std::cerr << r.err;
  if (r.exit_code == 3)
    std::cerr << "wallbench compare: warning: matplotlib is missing for " << kPython
              << "; no plots (apt-get install python3-matplotlib python3-numpy)\n";
  else if (r.exit_code != 0)
    std::cerr << "wallbench compare: warning: the plot script failed (exit " << r.exit_code
              << "); the tables are complete\n";
  else if (!r.out.empty())
    std::cerr << r.out;
}

int run_compare(const Options& o) {
  // ---- the scenario, as the children will see it -----------------------------------------------
  if (o.scenario.empty())
    throw InputError("wallbench compare", "no scenario given", "wallbench compare experiments/dam_break.json");
  const fs::path scenario_path = fs::absolute(o.scenario);
  // The document `run` will read, overrides applied the same way (core/src/scenario.cpp): the
  // driver plans on time.end, resolution.dx and compare.* as the children will see them.
  const json scenario = read_scenario_document(scenario_path, o.sets);
  const std::string name = scenario.value("name", scenario_path.stem().string());
  const double dx = number_at(scenario, "/resolution/dx", 0.0);
  const double t_end = number_at(scenario, "/time/end", 0.0);

  // ---- which plugins ------------------------------------------------------------------------------
  const std::string exe = self_executable();
  const auto discovered = discover_plugins(exe, o, scenario, scenario_path);
  std::vector<std::string> known;
  for (const auto& p : discovered) known.push_back(p.name);
  if (known.empty())
    throw InputError("wallbench compare", "no plugins found",
                     "build them (cmake --build build) or pass --plugin-path DIR / set WALLBENCH_PLUGIN_PATH");
  std::vector<std::string> requested = o.boundaries;
  std::string where = "--boundaries";
  if (requested.empty()) {
    where = o.scenario + ": /compare/boundaries";
    if (const auto* b = find_value(scenario, "/compare/boundaries")) {
      if (b->is_string()) requested.push_back(b->get<std::string>());
      else if (b->is_array())
        for (const auto& x : *b)
          if (x.is_string()) requested.push_back(x.get<std::string>());
    }
    if (requested.empty()) requested.push_back("all");
  }
  std::vector<std::string> selected;
  bool all_selected = false;
  for (const auto& b : requested) {
    if (b == "all") {
      all_selected = true;
      for (const auto& k : known)
        if (std::find(selected.begin(), selected.end(), k) == selected.end()) selected.push_back(k);
      continue;
    }
    if (std::find(known.begin(), known.end(), b) == known.end())
      throw InputError(where, "unknown boundary '" + b + "'",
                       "use one of: " + join(known, ", ") + " (or all); `wallbench plugins` lists them");
    if (std::find(selected.begin(), selected.end(), b) == selected.end()) selected.push_back(b);
  }

  // ---- which spacings -----------------------------------------------------------------------------
  std::vector<double> refine_dx;
  const auto* listed = find_value(scenario, "/compare/refine");
  const bool dx_overridden = std::any_of(o.sets.begin(), o.sets.end(),
                                         [](const std::string& s) { return s.rfind("resolution.dx=", 0) == 0; });
  // The study is opt-in (--refine N): the finest level costs ~ 2^(3(N-1)) times the comparison.
  // The scenario's compare.refine only says which spacings to use.
  const int levels = o.refine;
  if (levels >= 2) {
    if (dx <= 0)
      throw InputError(o.scenario + ": /resolution/dx", "a resolution study needs the spacing resolution.dx (m)",
                       "add \"resolution\": {\"dx\": ...} or --set resolution.dx=...");
    if (listed && listed->is_array() && !dx_overridden) {
      for (const auto& v : *listed) {
        if (!v.is_number() || v.get<double>() <= 0)
          throw InputError(o.scenario + ": /compare/refine", "must be a list of positive spacings (m)", "");
        if (static_cast<int>(refine_dx.size()) < levels) refine_dx.push_back(v.get<double>());
      }
    } else {
      refine_dx.push_back(dx);
    }
    while (static_cast<int>(refine_dx.size()) < levels) refine_dx.push_back(refine_dx.back() / 2);
  }

  // ---- the cases ------------------------------------------------------------------------------------
  const double base_timeout =
      o.case_timeout > 0 ? o.case_timeout : number_at(scenario, "/compare/case_timeout_s", kDefaultCaseTimeout);
  const fs::path out_dir = fs::absolute(o.out.empty() ? (fs::path("results") / scenario_path.stem()) : fs::path(o.out));
  std::vector<CaseSpec> cases;
  auto add_case = [&](const std::string& b, int level, double case_dx, const fs::path& dir) {
    CaseSpec c;
    c.boundary = b;
    c.level = level;
    c.dx = case_dx;
    c.out_dir = dir;
    // Cost grows like (dx0/dx)^3 in 2D (particles ~ dx^-2, steps ~ dx^-1): so does the limit.
    c.timeout_s = base_timeout * (level > 0 && dx > 0 ? std::pow(dx / case_dx, 3) : 1.0);
    c.run_args = {"run", scenario_path.string(), "--boundary", b, "--out", dir.string(), "--quiet"};
    for (const auto& s : o.sets) { c.run_args.push_back("--set"); c.run_args.push_back(s); }
    if (level > 0) {
      char buf[64];
      std::snprintf(buf, sizeof buf, "resolution.dx=%.10g", case_dx);
      c.run_args.push_back("--set");
      c.run_args.push_back(buf);
    }
    for (const auto& p : o.plugin_paths) { c.run_args.push_back("--plugin-path"); c.run_args.push_back(p); }
    if (o.max_particle_steps > 0) { c.run_args.push_back("--max-particle-steps"); c.run_args.push_back(format_number(o.max_particle_steps, 17)); }
    cases.push_back(c);
  };
  for (const auto& b : selected) add_case(b, 0, dx, out_dir / b);
  int level = 0;
  for (double rdx : refine_dx) {
    if (dx > 0 && std::fabs(rdx - dx) <= 1e-9 * dx) continue;  // the comparison itself
    ++level;
    for (const auto& b : selected) add_case(b, level, rdx, out_dir / "refine" / dx_label(rdx) / b);
  }
  const int cpus = available_cpus();
  const int jobs = o.jobs > 0 ? o.jobs : std::max(1, std::min<int>(static_cast<int>(cases.size()), cpus));
  const int threads = o.threads_per_case > 0 ? o.threads_per_case : std::max(1, cpus / jobs);
  for (auto& c : cases) {
    c.threads = threads;
    c.run_args.insert(c.run_args.begin() + 7, {"--threads", std::to_string(threads)});
  }

  nlohmann::json baseline;
  if (!o.baseline.empty()) baseline = load_baseline(o.baseline);  // bad baseline: exit 2 before running

  std::error_code ec;
  fs::create_directories(out_dir, ec);
  if (ec) throw InputError(out_dir.string(), "cannot create the output folder: " + ec.message(), "choose another --out");
  {
    std::ofstream(out_dir / "study.json.tmp") << study_of(o).dump(2);
    fs::rename(out_dir / "study.json.tmp", out_dir / "study.json", ec);
  }
  // Resuming: the finished cases keep their rows; the others run again, from their checkpoints.
  std::vector<CaseResult> reused(cases.size());
  std::vector<CaseSpec> pending;
  std::vector<std::size_t> pending_index;
  for (std::size_t i = 0; i < cases.size(); ++i) {
    reused[i].spec = cases[i];
    if (!o.resume.empty() && reuse_finished_case(reused[i])) continue;
    if (!o.resume.empty() && has_checkpoint(cases[i].out_dir)) {
      cases[i].resume = true;
      cases[i].run_args.push_back("--resume");
      cases[i].run_args.push_back(cases[i].out_dir.string());
    }
    pending.push_back(cases[i]);
    pending_index.push_back(i);
  }
  if (!o.resume.empty())
    std::cerr << "wallbench compare: resuming " << o.out << ": " << cases.size() - pending.size() << " case(s) finished, "
              << pending.size() << " to run\n";

  std::cerr << "wallbench compare: " << name << " under " << selected.size() << " plugin(s) (" << join(selected, ", ")
            << "), " << cases.size() << " case(s), " << jobs << " at a time x " << threads << " thread(s); output "
            << out_dir.string() << "\n";

  // ---- run -------------------------------------------------------------------------------------------
  std::vector<CaseResult> results;
  int stop_signal = 0;
  {
    StopSignalGuard guard;
    LocalProcessScheduler scheduler(exe, jobs);
    const auto ran = scheduler.run(pending, [&](const CaseResult& r, std::size_t done, std::size_t total) {
      write_case_record(r);
      std::cerr << "wallbench compare: [" << done << "/" << total << "] " << r.spec.boundary;
      if (r.spec.level > 0) std::cerr << " dx=" << format_number(r.spec.dx, 4);
      std::cerr << ": " << r.status << " in " << format_number(r.elapsed_s, 3) << " s";
      if (r.status != "ok") std::cerr << " — " << r.note << " (log: " << (r.spec.out_dir / "log.txt").string() << ")";
      std::cerr << "\n";
    });
    results = reused;
    for (std::size_t k = 0; k < ran.size(); ++k) results[pending_index[k]] = ran[k];
    stop_signal = g_stop_signal;
  }

  // ---- tables ----------------------------------------------------------------------------------------
  ComparisonContext ctx;
  ctx.scenario_name = name;
  ctx.scenario_path = o.scenario;
  ctx.dx = dx;
  ctx.t_end = t_end;
  ctx.symmetric = scenario.value("symmetric", false);
  ctx.sets = o.sets;
  ctx.jobs = jobs;
  ctx.threads_per_case = threads;
  std::vector<CaseResult> base;
  for (const auto& r : results)
    if (r.spec.level == 0) {
      base.push_back(r);
      if (!r.finished()) ctx.interrupted.push_back(r.spec.boundary);
    }
  std::string md = write_comparison_tables(out_dir, ctx, base);
  std::string refine_md;
  if (!refine_dx.empty()) {
    std::vector<CaseResult> study;
    for (const auto& r : results) {
      bool listed_dx = std::any_of(refine_dx.begin(), refine_dx.end(),
                                   [&](double d) { return std::fabs(d - r.spec.dx) <= 1e-9 * d; });
      if (listed_dx) study.push_back(r);
    }
    refine_md = write_refinement_tables(out_dir, ctx, study);
  }

  if (stop_signal) {
    std::cout << md;
    std::cerr << "wallbench compare: interrupted by signal " << stop_signal << "; tables hold the "
              << (base.size() - ctx.interrupted.size()) << " finished case(s)\n";
    return 130;
  }

  if (!o.no_plots) make_plots(out_dir);

  // ---- gate ------------------------------------------------------------------------------------------
  std::vector<Check> checks;
  if (!o.baseline.empty()) checks = check_against_baseline(baseline, base, all_selected);
  else if (!o.junit.empty()) checks = status_only_checks(base);
  if (!o.junit.empty()) write_junit(o.junit, "wallbench.compare." + name, checks);
  if (!o.write_baseline.empty()) {
    write_baseline(o.write_baseline, name, o.command_line, base);
    std::cerr << "wallbench compare: wrote baseline " << o.write_baseline << " (review it, then commit it)\n";
  }

  std::cout << md;
  if (!refine_md.empty()) std::cout << "\n" << refine_md;
  int failed = 0;
  for (const auto& c : checks) failed += (!c.passed && !c.skipped);
  if (!o.baseline.empty()) {
    std::cout << "\n## Baseline check (" << o.baseline << ")\n\n";
    for (const auto& c : checks)
      if (!c.passed && !c.skipped) std::cout << "- FAIL " << c.plugin << " " << c.name << ": " << c.message << "\n";
    std::cout << (failed ? "- " + std::to_string(failed) + " check(s) failed: a plugin regressed\n"
                         : "- all " + std::to_string(checks.size()) + " checks passed\n");
    return failed ? 1 : 0;
  }
  return 0;
}

}  // namespace

void register_compare_command(CLI::App& app, int& exit_code) {
  auto opts = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand(
      "compare", "Run a scenario under several boundary plugins (one child process each) and tabulate the results");
  cmd->add_option("scenario", opts->scenario, "Scenario JSON file, e.g. experiments/dam_break.json");
  cmd->add_option("--boundaries", opts->boundaries,
                  "Comma-separated plugin names, or 'all' (default: the scenario's compare.boundaries, else all)")
      ->delimiter(',');
  cmd->add_option("--out", opts->out, "Output folder (default: results/<scenario file stem>)");
  cmd->add_option("--jobs", opts->jobs, "Cases run at the same time (default: min(#cases, #cpus))");
  cmd->add_option("--set", opts->sets, "key.path=value scenario override, passed to every run (repeatable)");
  cmd->add_option("--case-timeout", opts->case_timeout,
                  "Wall-clock limit per case in s (default: the scenario's compare.case_timeout_s, else 1800)");
  cmd->add_option("--baseline", opts->baseline, "Baseline JSON to check against; exit 1 when a plugin regresses");
  cmd->add_option("--junit", opts->junit, "Write a JUnit XML file, one test case per plugin x check");
  cmd->add_option("--write-baseline", opts->write_baseline,
                  "Write (or update) a baseline from this comparison's results");
  cmd->add_option("--refine", opts->refine,
                  "Resolution study over N spacings: the first N of the scenario's compare.refine list (m), "
                  "else dx, dx/2, dx/4, ... (also when --set resolution.dx=... is given)");
  cmd->add_option("--plugin-path", opts->plugin_paths, "Extra folder to search for plugins (repeatable)");
  cmd->add_option("--threads-per-case", opts->threads_per_case,
                  "Threads per run (default: max(1, #cpus / jobs), so the machine is not oversubscribed)");
  cmd->add_flag("--no-plots", opts->no_plots, "Do not run the plot script");
  cmd->add_option("--resume", opts->resume,
                  "Pick up the compare in DIR: run only the cases that did not finish (from their checkpoints), "
                  "then rebuild the tables");
  cmd->add_option("--max-particle-steps", opts->max_particle_steps,
                  "Passed to every run: refuse a case estimated to need more particle-steps");
  cmd->callback([opts, &exit_code, &app]() {
    try {
      if (!opts->resume.empty()) {
        *opts = resumed_options(*opts);
      } else {
        opts->command_line = "wallbench compare " + opts->scenario;
        for (const auto& s : opts->sets) opts->command_line += " --set " + s;
        if (!opts->boundaries.empty()) opts->command_line += " --boundaries " + join(opts->boundaries, ",");
      }
      if (opts->refine < 0) throw InputError("--refine", "must be >= 0", "");
      if (opts->jobs < 0) throw InputError("--jobs", "must be >= 0", "");
      if (opts->threads_per_case < 0) throw InputError("--threads-per-case", "must be >= 0", "");
      exit_code = run_compare(*opts);
    } catch (const InputError& e) {
      std::cerr << "wallbench compare: " << e.what() << "\n";
      exit_code = 2;
    } catch (const std::exception& e) {
      std::cerr << "wallbench compare: error: " << e.what() << "\n";
      exit_code = 2;
    }
    (void)app;
  });
}

}  // namespace wallbench::driver
