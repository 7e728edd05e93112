// Moving walls from the command line (docs/core.md "Moving walls", docs/metrics.md "Wall loads"): a
// plugin that declares no moving-wall form is refused up front, naming the plugins that move
// walls; a moving tank's series carries its loads and surface probes in whole rows; a motion key
// with a typo is exit 2 naming its JSON path.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "test_support.hpp"

using namespace wallbench;
namespace fs = std::filesystem;

namespace {
nlohmann::json read_json(const fs::path& file) {
  std::ifstream in(file);
  return nlohmann::json::parse(in);
}
std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream s(line);
  std::string cell;
  while (std::getline(s, cell, ',')) out.push_back(cell);
  return out;
}
}  // namespace

TEST(MovingWallsCli, APluginWithoutAMovingWallFormIsRefusedUpFront) {
  const auto dir = test::temp_dir("moving_refused");
  const auto r = test::run_command(test::wallbench_cli() + " run " + test::source_dir() + "/experiments/translating_tank.json" +
                                   " --boundary fault_throw --plugin-path " + (fs::path(WALLBENCH_FIXTURE_DIR) / "faulty").string() +
                                   " --quiet --no-vtk --out " + (dir / "out").string() + " --set resolution.dx=0.1");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("/container/motion"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("does not support moving walls"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("dynamic"), std::string::npos) << r.output;  // a plugin that does
  EXPECT_EQ(read_json(dir / "out" / "summary.json").at("status"), "unsupported");
}

TEST(MovingWallsCli, APluginWithoutWallBodiesIsRefusedForAPiston) {
  const auto dir = test::temp_dir("bodies_refused");
  const auto r = test::run_command(test::wallbench_cli() + " run " + test::source_dir() + "/experiments/piston_stroke.json" +
                                   " --boundary fault_throw --plugin-path " + (fs::path(WALLBENCH_FIXTURE_DIR) / "faulty").string() +
                                   " --quiet --no-vtk --out " + (dir / "out").string() + " --set resolution.dx=0.04");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("/bodies"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("dynamic"), std::string::npos) << r.output;  // a plugin that does
  EXPECT_EQ(read_json(dir / "out" / "summary.json").at("status"), "unsupported");
}

TEST(MovingWallsCli, APistonsSeriesHasItsLoadsAndPoseAndItsSummaryItsLargestLoads) {
  const auto dir = test::temp_dir("bodies_series");
  const auto r = test::run_command(test::wallbench_cli() + " run " + test::source_dir() + "/experiments/piston_stroke.json" +
                                   " --boundary dynamic --threads 1 --quiet --no-vtk --out " + (dir / "out").string() +
                                   " --set resolution.dx=0.02 time.end=0.4");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  std::ifstream in(dir / "out" / "series.csv");
  std::string header, line, last;
  std::getline(in, header);
  const auto names = split(header);
  for (const char* column : {"drive_work", "piston_fx", "piston_fy", "piston_moment", "piston_dx", "piston_dy", "piston_angle"})
    EXPECT_NE(std::find(names.begin(), names.end(), column), names.end()) << column;
  EXPECT_EQ(std::find(names.begin(), names.end(), "container_fx"), names.end());  // the container does not move
  while (std::getline(in, line)) {
    ASSERT_EQ(split(line).size(), names.size());
    last = line;
  }
  // The piston's displacement at t = 0.4 s: U (t − T/2) after a smoothstep ramp of T = 0.2 s.
  const auto cells = split(last);
  const auto at = static_cast<std::size_t>(std::find(names.begin(), names.end(), "piston_dx") - names.begin());
  EXPECT_NEAR(std::stod(cells[at]), 0.3 * (0.4 - 0.1), 1e-9);
  const auto s = read_json(dir / "out" / "summary.json");
  EXPECT_GT(s.at("/moving_walls/bodies/piston/fx_abs_max"_json_pointer).get<double>(), 0.0);
  EXPECT_GT(s.at("/moving_walls/drive_work"_json_pointer).get<double>(), 0.0);  // the piston pushes the water
}

TEST(MovingWallsCli, AMovingTanksSeriesHasItsLoadsAndSurfaceProbesInWholeRows) {
  const auto dir = test::temp_dir("moving_series");
  const auto r = test::run_command(test::wallbench_cli() + " run " + test::source_dir() + "/experiments/accelerating_tank.json" +
                                   " --boundary dynamic --threads 1 --quiet --no-vtk --out " + (dir / "out").string() +
                                   " --set resolution.dx=0.05 time.end=1 validation.accelerating_tank.from=0.5");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  std::ifstream in(dir / "out" / "series.csv");
  std::string header;
  std::getline(in, header);
  const auto names = split(header);
  for (const char* column : {"drive_work", "container_fx", "container_fy", "container_moment", "container_dx", "container_angle",
                             "relative_speed_max", "surface_x50", "accel_surface_slope", "accel_pressure_gx"})
    EXPECT_NE(std::find(names.begin(), names.end(), column), names.end()) << column;
  std::string line;
  int rows = 0;
  double last_dx = 0.0;
  const auto at = std::find(names.begin(), names.end(), "container_dx") - names.begin();
  while (std::getline(in, line)) {
    const auto cells = split(line);
    ASSERT_EQ(cells.size(), names.size()) << "row " << rows;
    last_dx = std::stod(cells[static_cast<std::size_t>(at)]);
    ++rows;
  }
  EXPECT_GT(rows, 10);
  // The tank's displacement at t = 1 s of the smoothstep-ramped 1.962 m/s²: a T² (s⁴/4 − s⁵/10),
  // T = 4 s, s = 1/4 (docs/motion.md): 1.962 × 16 × (1/1024 − 1/10240) = 0.027591 m.
  EXPECT_NEAR(last_dx, 1.962 * 16.0 * (1.0 / 1024.0 - 1.0 / 10240.0), 1e-9);
  const auto s = read_json(dir / "out" / "summary.json");
  EXPECT_TRUE(s.at("moving_walls").at("drive_work").is_number());
  EXPECT_TRUE(s.at("/validation/accelerating_tank/surface_slope"_json_pointer).is_number());
}

TEST(MovingWallsCli, AMisspelledMotionKeyIsRefusedWithItsPath) {
  const auto dir = test::temp_dir("moving_typo");
  const auto r = test::run_command(test::wallbench_cli() + " run " + test::source_dir() + "/experiments/translating_tank.json" +
                                   " --quiet --no-vtk --out " + (dir / "out").string() + " --set container.motion.laws.0.velcity=[1,0]");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("/container/motion/laws/0"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("velcity"), std::string::npos) << r.output;
}

TEST(MovingWallsCli, AResumedMovingRunIsTheUninterruptedRunBitForBit) {
  // The tank carried at 1 m/s (its time step uses the speed relative to the tank: the kinematics
  // must be those of the checkpoint's time from the first step after the resume).
  const auto dir = test::temp_dir("moving_resume");
  // α = 0.01: the acoustic criterion c + |v − v_w| sets the step, not the viscous one.
  const std::string sets = " --set resolution.dx=0.1 time.end=0.4 time.checkpoint_at=0.2 physics.alpha=0.01";
  const std::string run = test::wallbench_cli() + " run " + test::source_dir() + "/experiments/translating_tank.json" +
                          " --boundary dynamic --threads 1 --quiet --no-vtk" + sets;
  ASSERT_EQ(test::run_command(run + " --out " + (dir / "whole").string()).exit_code, 0);
  fs::path kept;
  for (const auto& e : fs::directory_iterator(dir / "whole" / "checkpoints"))
    if (e.path().filename().string().rfind("kept_step_", 0) == 0) kept = e.path();
  ASSERT_FALSE(kept.empty());
  fs::copy(dir / "whole", dir / "resumed", fs::copy_options::recursive);
  const auto r = test::run_command(run + " --out " + (dir / "resumed").string() + " --resume " +
                                   (dir / "resumed" / "checkpoints" / kept.filename()).string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  auto text = [](const fs::path& f) {
    std::ifstream in(f);
    return std::string(std::istreambuf_iterator<char>(in), {});
  };
  EXPECT_EQ(text(dir / "whole" / "series.csv"), text(dir / "resumed" / "series.csv"));
}
