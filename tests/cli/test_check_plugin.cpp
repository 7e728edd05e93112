// `wallbench check-plugin LIB` and `wallbench new-plugin NAME` (docs/writing-a-plugin.md): the
// SDK's two commands, run as a user runs them. The out-of-tree round trip — scaffold, build
// against the installed package, check, compare — is tests/install/test_out_of_tree_plugin.sh.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "test_support.hpp"

using namespace wallbench;
namespace fs = std::filesystem;
using nlohmann::json;

namespace {

std::string q(const fs::path& p) { return "'" + p.string() + "'"; }

json read_json(const fs::path& file) {
  std::ifstream in(file);
  if (!in) return nullptr;
  return json::parse(in, nullptr, false);
}

const json* find_check(const json& report, const std::string& check) {
  for (const auto& c : report.at("checks"))
    if (c.at("check") == check) return &c;
  return nullptr;
}

std::string read_text(const fs::path& f) {
  std::ifstream in(f);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// The bundled `dynamic` passes every check, and check.json holds each figure with its bound.
TEST(CheckPlugin, ABundledPluginPassesEveryCheckAndTheReportHoldsEachFigure) {
  const auto dir = test::temp_dir("check_plugin_dynamic");
  const auto lib = fs::path(WALLBENCH_PLUGIN_DIR) / "libwallbench_dynamic.so";
  const auto r = test::run_command(q(test::wallbench_cli()) + " check-plugin " + q(lib) + " --out " + q(dir / "check"));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("dynamic: all checks passed"), std::string::npos) << r.output;
  const json report = read_json(dir / "check" / "check.json");
  ASSERT_TRUE(report.is_object()) << "no check.json";
  EXPECT_EQ(report.at("plugin"), "dynamic");
  EXPECT_EQ(report.at("passed"), true);
  EXPECT_EQ(report.at("complete"), true);
  ASSERT_EQ(report.at("checks").size(), 13u) << report.dump(2);
  for (const char* check : {"info", "hydrostatic", "impact_single", "impact_blob", "impact_corner", "energy_ledger", "standing_wave",
                            "resume", "translating_tank", "accelerating_tank", "oscillating_tank", "rotating_tank", "piston_stroke"}) {
    const json* c = find_check(report, check);
    ASSERT_NE(c, nullptr) << check;
    EXPECT_EQ(c->at("passed"), true) << c->dump(2);
  }
  // A figure under the plugin's own bound and one under the default's, each with its value.
  bool own = false, fallback = false;
  for (const auto& f : find_check(report, "energy_ledger")->at("figures")) {
    EXPECT_TRUE(f.at("value").is_number()) << f.dump();
    if (f.at("key") == "energy_residual_rel") own = f.at("bound_source") == "dynamic";
    if (f.at("key") == "dam_break_crossings") fallback = f.at("bound_source") == "default";
  }
  EXPECT_TRUE(own && fallback) << find_check(report, "energy_ledger")->dump(2);
  fs::remove_all(dir);
}

// A plugin whose energy leaks where no stage reports it fails the ledger check (exit 1) and the
// energy figure of the impact, and only those: the other checks and figures run and pass.
TEST(CheckPlugin, AnUnreportedEnergyFailsTheLedgerCheckAlone) {
  const auto dir = test::temp_dir("check_plugin_unreported");
  // Built beside the fixture folder, in a folder of its own (it has the bundled plugin's name).
  const auto lib = fs::path(WALLBENCH_FIXTURE_DIR).parent_path() / "unreported_energy" / "libwallbench_dynamic.so";
  const auto r = test::run_command(q(test::wallbench_cli()) + " check-plugin " + q(lib) +
                                   " --checks info,energy_ledger,impact_single --out " + q(dir / "check"));
  EXPECT_EQ(r.exit_code, 1) << r.output;
  const json report = read_json(dir / "check" / "check.json");
  ASSERT_TRUE(report.is_object()) << r.output;
  EXPECT_EQ(report.at("passed"), false);
  EXPECT_EQ(find_check(report, "info")->at("passed"), true);
  const json* impact = find_check(report, "impact_single");
  ASSERT_NE(impact, nullptr);
  for (const auto& f : impact->at("figures")) EXPECT_EQ(f.at("passed"), f.at("key") != "impact_single_energy_residual_max_rel") << f.dump();
  const json* ledger = find_check(report, "energy_ledger");
  ASSERT_NE(ledger, nullptr);
  EXPECT_EQ(ledger->at("passed"), false);
  bool residual_failed = false;
  for (const auto& f : ledger->at("figures"))
    if (f.at("key") == "energy_residual_rel") residual_failed = f.at("passed") == false;
  EXPECT_TRUE(residual_failed) << ledger->dump(2);
  EXPECT_NE(r.output.find("energy_residual_rel"), std::string::npos) << r.output;
  fs::remove_all(dir);
}

// A plugin that segfaults inside a stage fails the check with the crash named, and check-plugin
// itself survives it.
TEST(CheckPlugin, ACrashingPluginIsAFailedCheckNotACrash) {
  const auto dir = test::temp_dir("check_plugin_segfault");
  const auto lib = fs::path(WALLBENCH_FIXTURE_DIR) / "faulty" / "libwallbench_fault_segfault.so";
  const auto r =
      test::run_command(q(test::wallbench_cli()) + " check-plugin " + q(lib) + " --checks info,hydrostatic --out " + q(dir / "check"));
  EXPECT_EQ(r.exit_code, 1) << r.output;
  const json report = read_json(dir / "check" / "check.json");
  ASSERT_TRUE(report.is_object()) << r.output;
  EXPECT_EQ(find_check(report, "info")->at("passed"), true);
  const json* h = find_check(report, "hydrostatic");
  ASSERT_NE(h, nullptr);
  ASSERT_FALSE(h->at("problems").empty());
  EXPECT_NE(h->at("problems")[0].get<std::string>().find("crashed"), std::string::npos) << h->dump(2);
  fs::remove_all(dir);
}

// A bounds file of one's own replaces the installed entries key by key: a bound tighter than the
// measured figure fails that figure, naming the file's entry as its source.
TEST(CheckPlugin, AnAuthorsBoundsFileOverridesTheInstalledBound) {
  const auto dir = test::temp_dir("check_plugin_bounds");
  const auto bounds = test::write_json(dir / "bounds.json", {{"dynamic", {{"hydrostatic_slope_rel_error", 1e-9}}}});
  const auto lib = fs::path(WALLBENCH_PLUGIN_DIR) / "libwallbench_dynamic.so";
  const auto r = test::run_command(q(test::wallbench_cli()) + " check-plugin " + q(lib) + " --checks hydrostatic --bounds " + q(bounds) +
                                   " --out " + q(dir / "check"));
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find("hydrostatic_slope_rel_error"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("exceeds the bound 1e-09"), std::string::npos) << r.output;
  fs::remove_all(dir);
}

// Bad input: exit 2 and one message naming what is wrong.
TEST(CheckPlugin, BadInputIsRefusedWithExit2) {
  const auto dir = test::temp_dir("check_plugin_bad");
  const auto text = test::write_text(dir / "libwallbench_text.so", "not a library\n");
  struct Case {
    std::string args, expect;
  } cases[] = {
      {q(dir / "missing.so"), "does not exist"},
      {q(dir), "is not a file"},
      {q(text), text.string()},
      {q(fs::path(WALLBENCH_PLUGIN_DIR) / "libwallbench_dynamic.so") + " --checks info,no_such_check", "no check named 'no_such_check'"},
      {q(fs::path(WALLBENCH_FIXTURE_DIR) / "libwallbench_fixture_wrong_api.so"), "API version"},
  };
  for (const auto& c : cases) {
    const auto r = test::run_command(q(test::wallbench_cli()) + " check-plugin " + c.args);
    EXPECT_EQ(r.exit_code, 2) << c.args << "\n" << r.output;
    EXPECT_NE(r.output.find(c.expect), std::string::npos) << c.args << "\n" << r.output;
  }
  fs::remove_all(dir);
}

// new-plugin writes the four files with the name filled in everywhere, and refuses a name that is
// not an identifier or a folder that is not empty.
TEST(NewPlugin, WritesAProjectNamedAfterThePluginAndRefusesBadNames) {
  const auto dir = test::temp_dir("new_plugin");
  const auto r = test::run_command(q(test::wallbench_cli()) + " new-plugin my_wall --dir " + q(dir / "my_wall"));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  for (const char* f : {"CMakeLists.txt", "my_wall.cpp", "scenario.json", "README.md"}) {
    const std::string text = read_text(dir / "my_wall" / f);
    ASSERT_FALSE(text.empty()) << f;
    EXPECT_EQ(text.find("@PLUGIN_"), std::string::npos) << f << " has an unfilled placeholder";
    EXPECT_NE(text.find("my_wall"), std::string::npos) << f;
  }
  EXPECT_NE(read_text(dir / "my_wall" / "my_wall.cpp").find("class MyWall final"), std::string::npos);
  EXPECT_TRUE(read_json(dir / "my_wall" / "scenario.json").is_object());
  // The scenario is one `wallbench run` reads.
  const auto check = test::run_command(q(test::wallbench_cli()) + " run " + q(dir / "my_wall" / "scenario.json") +
                                       " --boundary dynamic --set time.end=0.01 --no-vtk --quiet --threads 1 --out " + q(dir / "run"));
  EXPECT_EQ(check.exit_code, 0) << check.output;

  for (const char* bad : {"MyWall", "1wall", "my-wall", "my wall"}) {
    const auto b = test::run_command(q(test::wallbench_cli()) + " new-plugin '" + bad + "' --dir " + q(dir / "bad"));
    EXPECT_EQ(b.exit_code, 2) << bad << "\n" << b.output;
    EXPECT_NE(b.output.find("is not a plugin name"), std::string::npos) << b.output;
  }
  const auto again = test::run_command(q(test::wallbench_cli()) + " new-plugin my_wall --dir " + q(dir / "my_wall"));
  EXPECT_EQ(again.exit_code, 2) << again.output;
  EXPECT_NE(again.output.find("exists and is not an empty folder"), std::string::npos) << again.output;
  fs::remove_all(dir);
}

}  // namespace
