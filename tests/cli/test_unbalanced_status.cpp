// A broken energy ledger is never `ok`, and the time step keeps it closed at low viscosity
// (docs/metrics.md "Status", docs/core.md "Time integration"). The standing wave
// (experiments/standing_wave.json, alpha = 0.02, the standard scheme, `dynamic`, 1 thread) to 3 s at C = 0.3: with the
// Courant number used as given the acoustic modes grow and the residual exceeds its bound (0.01);
// scaled for the low damping (C_used = 0.3 (0.2)^(1/3) = 0.175) it stays far below it (the measured
// residuals: docs/testing.md "Where the tests' figures come from").
#include <gtest/gtest.h>

#include <fstream>

#include "test_support.hpp"

using namespace wallbench;
namespace fs = std::filesystem;

namespace {
test::CommandResult run_standing_wave(const fs::path& out, const std::string& damped) {
  return test::run_command(test::wallbench_cli() + " run " + test::source_dir() + "/experiments/standing_wave.json" +
                           " --boundary dynamic --threads 1 --quiet --no-vtk --out " + out.string() +
                           " --set time.end=3 time.cfl=0.3 physics.kernel_gradient_correction=false time.damped_cfl=" + damped);
}
nlohmann::json read_json(const fs::path& file) {
  std::ifstream in(file);
  return nlohmann::json::parse(in);
}
}  // namespace

TEST(UnbalancedStatus, ARunThatCreatesEnergyEndsUnbalancedWithExit5) {
  const auto dir = test::temp_dir("unbalanced");
  const auto r = run_standing_wave(dir / "out", "false");
  EXPECT_EQ(r.exit_code, 5) << r.output;  // kExitUnbalanced
  const auto s = read_json(dir / "out" / "summary.json");
  EXPECT_EQ(s.at("status"), "unbalanced");
  EXPECT_NE(s.at("message").get<std::string>().find("time.energy_residual_bound"), std::string::npos) << s.at("message");
  EXPECT_GT(s.at("/drift/energy_residual_max_rel"_json_pointer).get<double>(), 0.01);
  EXPECT_EQ(s.at("/drift/energy_residual_bound"_json_pointer).get<double>(), 0.01);
  EXPECT_DOUBLE_EQ(s.at("sim_time").get<double>(), 3.0);  // it ran to its end: the data are kept
  EXPECT_EQ(read_json(dir / "out" / "run.json").at("status"), "unbalanced");
}

TEST(UnbalancedStatus, TheDampedCourantNumberKeepsTheLedgerClosedAtLowViscosity) {
  const auto dir = test::temp_dir("balanced");
  const auto r = run_standing_wave(dir / "out", "true");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  const auto s = read_json(dir / "out" / "summary.json");
  EXPECT_EQ(s.at("status"), "ok");
  EXPECT_LT(s.at("/drift/energy_residual_max_rel"_json_pointer).get<double>(), 1e-6);  // docs/testing.md
  const auto used = read_json(dir / "out" / "run.json").at("/scenario/time/cfl_used"_json_pointer).get<double>();
  EXPECT_NEAR(used, 0.3 * std::cbrt(0.2), 1e-12);
}

TEST(UnbalancedStatus, TheBoundIsAScenarioKeyWithARange) {
  const auto dir = test::temp_dir("bound_range");
  const auto r = test::run_command(test::wallbench_cli() + " run " + test::source_dir() + "/experiments/standing_wave.json" +
                                   " --quiet --no-vtk --out " + (dir / "out").string() + " --set time.energy_residual_bound=-1");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("/time/energy_residual_bound"), std::string::npos) << r.output;
}
