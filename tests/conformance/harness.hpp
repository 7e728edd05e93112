#pragma once
// The plugin-conformance harness's shared parts (tests/conformance/README.md): plugin discovery,
// the per-plugin bounds of bounds.json, recording measured figures, and running one case through
// the CLI. Used by test_conformance.cpp (the per-plugin checks) and test_geometry_family.cpp (every
// plugin on every container of the generated family).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "test_support.hpp"
#include "wallbench/host/plugin_host.hpp"
#include "wallbench/scenario.hpp"

namespace wallbench::conformance {

namespace fs = std::filesystem;
using nlohmann::json;

// ---- discovery ---------------------------------------------------------------------------------

// One host for the whole process: bundled folder (next to the test binary, and the build's plugin
// folder WALLBENCH_PLUGIN_DIR), then every folder of WALLBENCH_PLUGIN_PATH (PluginHost::discover).
inline PluginHost& host() {
  static PluginHost* h = [] {
    auto* p = new PluginHost;  // never destroyed: plugin libraries stay loaded until exit
    std::vector<fs::path> extra;
    if (fs::is_directory(WALLBENCH_PLUGIN_DIR) &&
        fs::weakly_canonical(WALLBENCH_PLUGIN_DIR) != fs::weakly_canonical(PluginHost::bundled_folder()))
      extra.emplace_back(WALLBENCH_PLUGIN_DIR);
    p->discover(extra, {});
    return p;
  }();
  return *h;
}

// Computed at static-initialisation time by INSTANTIATE_TEST_SUITE_P below.
inline std::vector<std::string> discovered_names() {
  std::vector<std::string> names;
  for (const auto& p : host().plugins()) names.push_back(p->info().name);
  std::sort(names.begin(), names.end());
  return names;
}

inline std::shared_ptr<LoadedPlugin> plugin(const std::string& name) { return host().find(name, "conformance harness"); }

// ---- bounds ------------------------------------------------------------------------------------

inline const json& bounds_file() {
  static const json j = [] {
    const fs::path file = fs::path(WALLBENCH_SOURCE_DIR) / "tests" / "conformance" / "bounds.json";
    std::ifstream in(file);
    if (!in) return json::object();
    return json::parse(in, nullptr, true, /*ignore_comments=*/true);
  }();
  return j;
}

// The plugin's recorded bound for `key`, else the "default" entry. Returns NaN (and the test fails)
// when neither exists: every check must have a stated bound.
struct Bound {
  double value = NAN;
  std::string source;  // "dynamic" or "default"
};
// A figure of the geometry family, "family_<case>_<figure>", falls back to "family_<figure>" (one
// bound for every case unless the case records its own): plugin's exact key, plugin's family key,
// default's exact key, default's family key.
inline std::string family_generic_key(const std::string& key) {
  if (key.rfind("family_", 0) != 0) return "";
  for (const char* figure : {"escaped_total", "crossed_particles"}) {
    const std::string suffix = std::string("_") + figure;
    if (key.size() > suffix.size() && key.compare(key.size() - suffix.size(), suffix.size(), suffix) == 0)
      return std::string("family_") + figure;
  }
  return "";
}
inline Bound bound_for(const std::string& name, const std::string& key) {
  const json& b = bounds_file();
  const std::string generic = family_generic_key(key);
  for (const std::string& who : {name, std::string("default")})
    for (const std::string& k : {key, generic})
      if (!k.empty() && b.contains(who) && b.at(who).contains(k) && b.at(who).at(k).is_number())
        return {b.at(who).at(k).get<double>(), who + (k == key ? "" : " " + k)};
  return {};
}
inline bool flag_for(const std::string& name, const std::string& key, bool fallback) {
  const json& b = bounds_file();
  if (b.contains(name) && b.at(name).contains(key) && b.at(name).at(key).is_boolean()) return b.at(name).at(key).get<bool>();
  if (b.contains("default") && b.at("default").contains(key) && b.at("default").at(key).is_boolean())
    return b.at("default").at(key).get<bool>();
  return fallback;
}

inline std::string today() {
  const std::time_t t = std::time(nullptr);
  char buf[16];
  std::strftime(buf, sizeof buf, "%Y-%m-%d", std::gmtime(&t));
  return buf;
}

// Prints a measured figure, records it as a test property (ctest --output-junit shows it), and
// appends it to $WALLBENCH_CONFORMANCE_RECORD for updating bounds.json.
inline void record(const std::string& name, const std::string& key, double value, const std::string& command) {
  const Bound b = bound_for(name, key);
  std::ostringstream line;
  line.precision(6);
  line << "[conformance] " << name << " " << key << " = " << value;
  if (std::isfinite(b.value)) {
    line << "  (bound " << b.value << " from '" << b.source << "'";
    if (value > 0) line << ", margin " << b.value / value;
    line << ")";
  } else {
    line << "  (measured only: no bound in bounds.json)";  // an exact check, or a figure kept for the record
  }
  std::cout << line.str() << std::endl;
  ::testing::Test::RecordProperty(key, std::to_string(value));
  if (const char* file = std::getenv("WALLBENCH_CONFORMANCE_RECORD")) {
    std::ofstream out(file, std::ios::app);
    out << json{{"plugin", name}, {"key", key}, {"value", value}, {"date", today()}, {"command", command}}.dump() << '\n';
  }
}

// Asserts value ≤ the plugin's bound for key (recording it first).
inline void check_bound(const std::string& name, const std::string& key, double value, const std::string& command) {
  record(name, key, value, command);
  const Bound b = bound_for(name, key);
  ASSERT_TRUE(std::isfinite(b.value)) << "no bound for '" << key << "' in tests/conformance/bounds.json (neither '" << name
                                      << "' nor 'default')";
  EXPECT_TRUE(std::isfinite(value)) << name << ": " << key << " is not finite";
  EXPECT_LE(value, b.value) << name << ": " << key << " = " << value << " exceeds the bound " << b.value << " recorded for '"
                            << b.source << "' in tests/conformance/bounds.json (command: " << command << ")";
}

// ---- running cases -----------------------------------------------------------------------------

// Escapes of a plugin that promises non-penetration must have bound 0 — unless they are a recorded,
// open FINDING (bounds.json "open_finding_<key>": true): then the measured count is the bound, so it
// cannot get worse unnoticed, and the finding is printed on every run instead of being hidden.
inline void check_escape_bound(const std::string& name, const std::string& key, double escaped, const std::string& command) {
  const bool promises = flag_for(name, "promises_non_penetration", true);
  const Bound b = bound_for(name, key);
  const bool open_finding = flag_for(name, "open_finding_" + key, false);
  if (promises && !open_finding)
    EXPECT_EQ(b.value, 0.0) << name << " promises non-penetration, so its bound for " << key << " must be 0 (bounds.json)";
  if (promises && open_finding)
    std::cout << "[conformance] OPEN FINDING: " << name << " promises non-penetration but " << key << " is recorded at "
              << b.value << " (tests/conformance/bounds.json)" << std::endl;
  check_bound(name, key, escaped, command);
}

inline std::string quote(const std::string& s) { return "'" + s + "'"; }

struct CliRun {
  std::string command;
  test::CommandResult result;
  json summary;
};

// Runs `wallbench run` at one thread on `scenario` under plugin `name` (the very library the harness
// discovered: its folder is passed with --plugin-path, which takes precedence) and reads summary.json.
inline CliRun run_cli(const std::string& name, const fs::path& scenario, const fs::path& out, const std::vector<std::string>& sets) {
  CliRun r;
  std::string cmd = quote(test::wallbench_cli()) + " run " + quote(scenario.string()) + " --boundary " + name +
                    " --plugin-path " + quote(plugin(name)->path().parent_path().string()) + " --out " + quote(out.string()) +
                    " --no-vtk --quiet --threads 1";
  for (const auto& s : sets) cmd += " --set " + quote(s);
  r.command = cmd;
  r.result = test::run_command(cmd);
  std::ifstream in(out / "summary.json");
  if (in) r.summary = json::parse(in, nullptr, false);
  return r;
}

// Short command for the record (relative to the source tree).
inline std::string short_command(const std::string& name, const std::string& scenario, const std::vector<std::string>& sets) {
  std::string c = "wallbench run " + scenario + " --boundary " + name + " --no-vtk --threads 1";
  for (const auto& s : sets) c += " --set " + s;
  return c;
}

inline double number_at(const json& j, const json::json_pointer& ptr) {
  if (!j.contains(ptr) || !j.at(ptr).is_number()) return NAN;
  return j.at(ptr).get<double>();
}

inline std::shared_ptr<BoundaryTreatment> create_default(const std::string& name, const Scenario& s) {
  const auto p = plugin(name);
  return p->create(ParameterSet::resolve(p->info().parameters, s.boundary_params, "conformance: /boundary/params"));
}

// Directory for one plugin × check; removed when the test passes, kept for the post-mortem otherwise.
class Workdir {
 public:
  explicit Workdir(const std::string& tag) : dir_(test::temp_dir("conformance_" + tag)) {}
  ~Workdir() {
    std::error_code ec;
    if (!::testing::Test::HasFailure()) fs::remove_all(dir_, ec);
    else std::cout << "[conformance] kept " << dir_ << " for inspection" << std::endl;
  }
  const fs::path& path() const { return dir_; }

 private:
  fs::path dir_;
};


}  // namespace wallbench::conformance
