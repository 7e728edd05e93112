// End-to-end tests of `wallbench compare` against the real binary and the bundled plugins:
// bad input, a tiny real comparison, the baseline gate (pass and fail) with JUnit, the per-case
// timeout, Ctrl-C and the resolution study. The runs are tiny (dx = 0.1 m, 0.05 s of dam break).
#include <gtest/gtest.h>

#include <cmath>

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <nlohmann/json.hpp>

extern char** environ;

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

const std::string kBinary = WALLBENCH_BINARY;
const fs::path kSource = WALLBENCH_SOURCE_DIR;
const fs::path kDamBreak = kSource / "experiments" / "dam_break.json";
const std::vector<std::string> kTiny = {"--set", "resolution.dx=0.1", "--set", "time.end=0.05"};

struct Result {
  int code = -1;
  std::string out, err;
};

std::string slurp(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// A fresh folder per test.
fs::path scratch(const std::string& name) {
  fs::path d = fs::temp_directory_path() / ("wallbench_test_compare_" + name + "_" + std::to_string(getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

pid_t spawn(const std::vector<std::string>& args, const fs::path& out, const fs::path& err) {
  std::vector<char*> argv;
  argv.push_back(const_cast<char*>(kBinary.c_str()));
  for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  posix_spawn_file_actions_addopen(&fa, 1, out.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_addopen(&fa, 2, err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  pid_t pid = -1;
  const int rc = posix_spawn(&pid, kBinary.c_str(), &fa, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&fa);
  return rc == 0 ? pid : -1;
}

int wait_exit(pid_t pid) {
  int st = 0;
  if (waitpid(pid, &st, 0) != pid) return -1;
  return WIFEXITED(st) ? WEXITSTATUS(st) : 128 + WTERMSIG(st);
}

Result wallbench(const std::vector<std::string>& args, const fs::path& dir) {
  const fs::path out = dir / "stdout.txt", err = dir / "stderr.txt";
  Result r;
  const pid_t pid = spawn(args, out, err);
  if (pid < 0) return r;
  r.code = wait_exit(pid);
  r.out = slurp(out);
  r.err = slurp(err);
  return r;
}

std::vector<std::string> concat(std::vector<std::string> a, const std::vector<std::string>& b) {
  a.insert(a.end(), b.begin(), b.end());
  return a;
}

std::vector<std::string> plugin_names(const fs::path& dir) {
  const Result r = wallbench({"plugins", "--json"}, dir);
  std::vector<std::string> names;
  for (const auto& p : json::parse(r.out)) names.push_back(p.at("name").get<std::string>());
  return names;
}

std::size_t count_lines(const std::string& text) {
  std::size_t n = 0;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);)
    if (!line.empty()) ++n;
  return n;
}

}  // namespace

TEST(Compare, UnknownBoundaryIsBadInput) {
  const fs::path dir = scratch("unknown");
  const Result r = wallbench(concat({"compare", kDamBreak.string(), "--boundaries", "dynamic,no_such_wall", "--out",
                                     (dir / "out").string(), "--no-plots"}, kTiny), dir);
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_NE(r.err.find("unknown boundary 'no_such_wall'"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("dynamic"), std::string::npos) << "the message lists the known plugins: " << r.err;
  EXPECT_FALSE(fs::exists(dir / "out" / "dynamic")) << "nothing runs on bad input";
}

TEST(Compare, MissingScenarioIsBadInput) {
  const fs::path dir = scratch("missing");
  const Result r = wallbench({"compare", (dir / "nope.json").string(), "--no-plots"}, dir);
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("scenario file not found"), std::string::npos) << r.err;
}

TEST(Compare, BadBaselineIsBadInput) {
  const fs::path dir = scratch("badbaseline");
  std::ofstream(dir / "b.json") << R"({"plugins": {"dynamic": {"max_escapd_total": 3}}})";
  const Result r = wallbench(concat({"compare", kDamBreak.string(), "--boundaries", "dynamic", "--out",
                                     (dir / "out").string(), "--no-plots", "--baseline", (dir / "b.json").string()},
                                    kTiny), dir);
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("max_escapd_total"), std::string::npos) << r.err;
}

TEST(Compare, TinyComparisonWritesOneRowPerPlugin) {
  const fs::path dir = scratch("tiny");
  const auto names = plugin_names(dir);
  ASSERT_FALSE(names.empty());
  const fs::path out = dir / "out";
  const Result r = wallbench(concat({"compare", kDamBreak.string(), "--boundaries", "all", "--out", out.string(),
                                     "--no-plots"}, kTiny), dir);
  ASSERT_EQ(r.code, 0) << r.err;

  const json rows = json::parse(slurp(out / "comparison.json"));
  ASSERT_TRUE(rows.is_array());
  ASSERT_EQ(rows.size(), names.size());
  for (const auto& row : rows) {
    const std::string b = row.at("boundary");
    EXPECT_NE(std::find(names.begin(), names.end(), b), names.end());
    // This test is about the driver: the reference plugin must run cleanly; another plugin that
    // diverges at this very coarse spacing still has to get its row.
    if (b == "dynamic") EXPECT_EQ(row.at("status"), "ok") << row.dump();
    ASSERT_TRUE(row.contains("fluid_particles")) << b << ": " << row.dump();
    EXPECT_GT(row.at("fluid_particles").get<int>(), 0);
    EXPECT_TRUE(row.contains("penetration"));
    EXPECT_TRUE(row.contains("drift"));
    EXPECT_TRUE(row["validation"].contains("surge_front")) << "the dam break defines a surge-front reference";
    EXPECT_TRUE(fs::exists(out / b / "summary.json"));
    EXPECT_TRUE(fs::exists(out / b / "log.txt"));
  }
  const std::string csv = slurp(out / "comparison.csv");
  EXPECT_EQ(count_lines(csv), names.size() + 1);
  EXPECT_EQ(csv.rfind("boundary,status,fluid_particles,wall_particles,steps,wall_seconds", 0), 0u) << csv;
  EXPECT_NE(csv.find("escaped_total"), std::string::npos);
  EXPECT_NE(csv.find("energy_residual_rel"), std::string::npos);
  EXPECT_NE(csv.find("surge_front_rms_error_Z"), std::string::npos);

  const std::string md = slurp(out / "comparison.md");
  for (const auto& b : names) EXPECT_NE(md.find("| " + b + " | "), std::string::npos) << md;
  EXPECT_NE(md.find("| dynamic | ok |"), std::string::npos) << md;
  EXPECT_NE(md.find("Legend"), std::string::npos);
  EXPECT_NE(r.out.find("| boundary | status |"), std::string::npos) << "the table goes to stdout";
}

TEST(Compare, BaselinePassesThenATighterBoundFails) {
  const fs::path dir = scratch("baseline");
  const fs::path out = dir / "out", baseline = dir / "baseline.json";
  const auto base_args = concat({"compare", kDamBreak.string(), "--boundaries", "dynamic", "--out", out.string(),
                                 "--no-plots"}, kTiny);
  Result r = wallbench(concat(base_args, {"--write-baseline", baseline.string()}), dir);
  ASSERT_EQ(r.code, 0) << r.err;
  json b = json::parse(slurp(baseline));
  ASSERT_TRUE(b.contains("rule"));
  EXPECT_NE(b["rule"].get<std::string>().find("1.25"), std::string::npos) << "the margin rule is in the file";
  ASSERT_TRUE(b["plugins"].contains("dynamic"));
  EXPECT_EQ(b["plugins"]["dynamic"]["status"], "ok");
  EXPECT_TRUE(b["plugins"]["dynamic"].contains("max_escaped_total"));
  EXPECT_TRUE(b["plugins"]["dynamic"].contains("max_abs_energy_residual_rel"));

  // The same comparison passes its own baseline.
  r = wallbench(concat(base_args, {"--baseline", baseline.string(), "--junit", (dir / "pass.xml").string()}), dir);
  EXPECT_EQ(r.code, 0) << r.out << r.err;
  const std::string pass = slurp(dir / "pass.xml");
  EXPECT_NE(pass.find("<testcase classname=\"wallbench.compare.dam_break.dynamic\" name=\"escaped_total\""),
            std::string::npos) << pass;
  EXPECT_EQ(pass.find("<failure"), std::string::npos) << pass;

  // The gate is "measured <= bound": bounds a hair below the measured figures are a regression (exit 1,
  // a failing JUnit case each), bounds a hair above are not. The runs are deterministic (same
  // threads, same input), so the figures of the first run repeat to the last bit (JSON keeps 17 digits).
  const json measured = json::parse(slurp(out / "comparison.json")).at(0);
  ASSERT_EQ(measured.at("boundary"), "dynamic");
  const double escaped = measured.at("penetration").at("escaped_total").get<double>();
  const double energy_mech = std::abs(measured.at("drift").at("energy_mech_rel").get<double>());
  // A relative 1e-6 moves a bound off its figure and nowhere else; a zero figure (no particle has
  // escaped at t = 0.05 s) needs an absolute step.
  auto just_below = [](double m) { return m > 0 ? m * (1 - 1e-6) : -1e-12; };
  auto just_above = [](double m) { return m > 0 ? m * (1 + 1e-6) : 1e-12; };
  b["plugins"]["dynamic"]["max_escaped_total"] = just_below(escaped);
  b["plugins"]["dynamic"]["max_abs_energy_mech_rel"] = just_below(energy_mech);
  std::ofstream(baseline) << b.dump(2);
  r = wallbench(concat(base_args, {"--baseline", baseline.string(), "--junit", (dir / "fail.xml").string()}), dir);
  EXPECT_EQ(r.code, 1) << r.out << r.err;
  EXPECT_NE(r.out.find("FAIL dynamic escaped_total"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("FAIL dynamic energy_mech_rel"), std::string::npos) << r.out;
  const std::string fail = slurp(dir / "fail.xml");
  EXPECT_NE(fail.find("name=\"escaped_total\" time=\"0\">\n      <failure"), std::string::npos) << fail;
  EXPECT_NE(fail.find("name=\"energy_mech_rel\" time=\"0\">\n      <failure"), std::string::npos) << fail;
  EXPECT_NE(fail.find("failures=\"2\""), std::string::npos) << fail;

  b["plugins"]["dynamic"]["max_escaped_total"] = just_above(escaped);
  b["plugins"]["dynamic"]["max_abs_energy_mech_rel"] = just_above(energy_mech);
  std::ofstream(baseline) << b.dump(2);
  r = wallbench(concat(base_args, {"--baseline", baseline.string(), "--junit", (dir / "edge.xml").string()}), dir);
  EXPECT_EQ(r.code, 0) << r.out << r.err;
  const std::string edge = slurp(dir / "edge.xml");
  EXPECT_NE(edge.find("name=\"escaped_total\" time=\"0\">\n      <system-out>"), std::string::npos) << edge;
  EXPECT_NE(edge.find("name=\"energy_mech_rel\" time=\"0\">\n      <system-out>"), std::string::npos) << edge;
  EXPECT_EQ(edge.find("<failure"), std::string::npos) << edge;

  // A status the baseline does not allow is a regression too (the case is killed by a timeout).
  b = json::parse(slurp(baseline));
  b["plugins"]["dynamic"] = {{"status", "ok"}};
  std::ofstream(baseline) << b.dump(2);
  r = wallbench({"compare", kDamBreak.string(), "--boundaries", "dynamic", "--out", out.string(), "--no-plots",
                 "--set", "resolution.dx=0.1", "--set", "time.end=1000", "--case-timeout", "0.5", "--baseline",
                 baseline.string()}, dir);
  EXPECT_EQ(r.code, 1) << r.out << r.err;
  EXPECT_NE(r.out.find("FAIL dynamic status: status timeout, baseline allows ok"), std::string::npos) << r.out;
}

TEST(Compare, TimedOutCaseIsReportedAndTheComparisonCompletes) {
  const fs::path dir = scratch("timeout");
  const fs::path out = dir / "out";
  const auto t0 = std::chrono::steady_clock::now();
  const Result r = wallbench({"compare", kDamBreak.string(), "--boundaries", "all", "--out", out.string(),
                              "--no-plots", "--set", "resolution.dx=0.1", "--set", "time.end=1000",
                              "--case-timeout", "1"}, dir);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  EXPECT_EQ(r.code, 0) << "no baseline: a timeout is reported, not an error\n" << r.err;
  EXPECT_LT(seconds, 60.0);
  const json rows = json::parse(slurp(out / "comparison.json"));
  ASSERT_FALSE(rows.empty());
  EXPECT_EQ(rows.size(), plugin_names(dir).size()) << "every plugin gets its row";
  bool saw_dynamic = false;
  for (const auto& row : rows) {
    // 1000 s of dam break cannot finish in 1 s, and no bundled plugin diverges at dx = 0.1 within
    // the few simulated seconds that 1 s of wall clock reaches (run without a timeout, each one
    // passes 20 s of it without diverging): every case must be killed by the timeout. "diverged",
    // "crashed", "failed" or "interrupted" would each be a bug, in a plugin or in the driver.
    EXPECT_EQ(row.at("status"), "timeout") << row.dump();
    EXPECT_NE(row["driver"]["note"].get<std::string>().find("--case-timeout"), std::string::npos) << row.dump();
    EXPECT_GE(row["driver"]["elapsed_s"].get<double>(), 1.0) << "not killed before its time: " << row.dump();
    saw_dynamic = saw_dynamic || row.at("boundary") == "dynamic";
  }
  EXPECT_TRUE(saw_dynamic);
  const std::string md = slurp(out / "comparison.md");
  EXPECT_NE(md.find("| timeout |"), std::string::npos) << md;
  EXPECT_EQ(count_lines(slurp(out / "comparison.csv")), rows.size() + 1);
}

TEST(Compare, InterruptStopsChildrenAndKeepsTheTables) {
  const fs::path dir = scratch("interrupt");
  const fs::path out = dir / "out";
  const pid_t pid = spawn({"compare", kDamBreak.string(), "--boundaries", "all", "--out", out.string(), "--no-plots",
                           "--set", "resolution.dx=0.1", "--set", "time.end=1000"},
                          dir / "stdout.txt", dir / "stderr.txt");
  ASSERT_GT(pid, 0);
  std::this_thread::sleep_for(std::chrono::milliseconds(1500));
  ASSERT_EQ(kill(pid, SIGINT), 0);
  const auto t0 = std::chrono::steady_clock::now();
  const int code = wait_exit(pid);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  EXPECT_EQ(code, 130) << slurp(dir / "stderr.txt");
  EXPECT_LT(seconds, 15.0) << "children are stopped, not waited for";
  EXPECT_TRUE(fs::exists(out / "comparison.md"));
  const json rows = json::parse(slurp(out / "comparison.json"));
  for (const auto& row : rows) EXPECT_EQ(row.at("status"), "interrupted");
  EXPECT_NE(slurp(out / "comparison.md").find("Interrupted before finishing"), std::string::npos);
}

TEST(Compare, RefineRunsEachPluginAtHalvedSpacings) {
  const fs::path dir = scratch("refine");
  const fs::path out = dir / "out";
  const Result r = wallbench(concat({"compare", kDamBreak.string(), "--boundaries", "dynamic", "--out", out.string(),
                                     "--no-plots", "--refine", "2"}, kTiny), dir);
  ASSERT_EQ(r.code, 0) << r.err;
  const std::string csv = slurp(out / "refinement.csv");
  EXPECT_EQ(count_lines(csv), 3u) << csv;  // header + dx 0.1 + dx 0.05
  EXPECT_NE(csv.find("dynamic,0.1,"), std::string::npos) << csv;
  EXPECT_NE(csv.find("dynamic,0.05,"), std::string::npos) << csv;
  EXPECT_TRUE(fs::exists(out / "refinement.md"));
  EXPECT_TRUE(fs::exists(out / "refine" / "dx_0.05" / "dynamic" / "summary.json"));
  // the finer run has about four times the particles
  const json fine = json::parse(slurp(out / "refine" / "dx_0.05" / "dynamic" / "summary.json"));
  const json coarse = json::parse(slurp(out / "dynamic" / "summary.json"));
  EXPECT_NEAR(fine["fluid_particles"].get<double>() / coarse["fluid_particles"].get<double>(), 4.0, 0.5);
  // the finer row carries the observed order of the energy residual, from the two runs' own figures
  const json table = json::parse(slurp(out / "refinement.json"));
  ASSERT_EQ(table.size(), 2u);
  EXPECT_FALSE(table[0]["driver"].contains("order_energy_residual"));  // nothing coarser to compare with
  const double e_coarse = std::abs(table[0]["drift"]["energy_residual_rel"].get<double>());
  const double e_fine = std::abs(table[1]["drift"]["energy_residual_rel"].get<double>());
  EXPECT_NEAR(table[1]["driver"]["order_energy_residual"].get<double>(), std::log(e_coarse / e_fine) / std::log(2.0), 1e-9);
  EXPECT_NE(slurp(out / "refinement.md").find("E res order"), std::string::npos);
}
