// The time-step floor: a run whose step collapses below time.dt_floor_fraction of its first step
// stops as diverged (exit 3) with the reason, the step, the time and the particles that set the
// step, and keeps its output. On the coarse dam break (dx = 0.05, settle off, `dynamic`) dt falls in
// the first 0.5 s as the surge accelerates (c + |v| grows), so a floor of 0.97 must fire and 0.9 must
// not (the measured fall: docs/testing.md "Where the tests' figures come from").
#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <iterator>

#include "test_support.hpp"

using namespace wallbench;
namespace fs = std::filesystem;

namespace {

test::CommandResult run_dam_break(const fs::path& out, const std::string& floor) {
  return test::run_command(test::wallbench_cli() + " run " + test::source_dir() + "/experiments/dam_break.json" +
                           " --boundary dynamic --threads 1 --quiet --no-vtk --out " + out.string() +
                           " --set resolution.dx=0.05 time.end=0.5 settle.enabled=false time.dt_floor_fraction=" + floor);
}

nlohmann::json read_json(const fs::path& file) {
  std::ifstream in(file);
  return nlohmann::json::parse(in);
}

}  // namespace

TEST(TimeStepFloor, ACollapsingStepStopsTheRunAsDivergedWithItsParticles) {
  const auto dir = test::temp_dir("dt_floor");
  const auto r = run_dam_break(dir / "out", "0.97");
  EXPECT_EQ(r.exit_code, 3) << r.output;  // kExitDiverged
  ASSERT_TRUE(fs::exists(dir / "out" / "summary.json")) << r.output;
  const auto s = read_json(dir / "out" / "summary.json");
  EXPECT_EQ(s.at("status"), "diverged");
  ASSERT_TRUE(s.contains("divergence")) << s.dump(1);
  const auto& d = s.at("divergence");
  EXPECT_NE(d.at("reason").get<std::string>().find("time step collapsed"), std::string::npos) << d.dump();
  EXPECT_GT(d.at("step").get<long>(), 0);
  EXPECT_GT(d.at("time").get<double>(), 0.0);
  EXPECT_LT(d.at("time").get<double>(), 0.5);  // it stopped before the end
  const auto ids = d.at("particle_ids").get<std::vector<long>>();
  ASSERT_FALSE(ids.empty());
  EXPECT_LE(ids.size(), 10u);
  const long n = s.at("fluid_particles").get<long>();
  for (long id : ids) {
    EXPECT_GE(id, 0);
    EXPECT_LT(id, n);
  }
  // The message on stderr names the reason and the particles too.
  EXPECT_NE(r.output.find("particle ids:"), std::string::npos) << r.output;
  // The output is kept: the series up to the stop, ending in a whole row.
  std::ifstream series(dir / "out" / "series.csv");
  const std::string text((std::istreambuf_iterator<char>(series)), std::istreambuf_iterator<char>());
  EXPECT_GT(std::count(text.begin(), text.end(), '\n'), 10);
  ASSERT_FALSE(text.empty());
  EXPECT_EQ(text.back(), '\n');
}

TEST(TimeStepFloor, AnOrdinaryRunDoesNotTripIt) {
  const auto dir = test::temp_dir("dt_floor_ok");
  const auto r = run_dam_break(dir / "out", "0.9");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  const auto s = read_json(dir / "out" / "summary.json");
  EXPECT_EQ(s.at("status"), "ok");
  EXPECT_FALSE(s.contains("divergence"));
}

TEST(TimeStepFloor, AFractionOutsideZeroToOneIsRefused) {
  const auto dir = test::temp_dir("dt_floor_bad");
  const auto r = run_dam_break(dir / "out", "1.5");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("/time/dt_floor_fraction"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(dir / "out" / "summary.json"));
}
