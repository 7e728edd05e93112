// A recorded weakness of `mdbc` as published (docs/plugins/mdbc.md "Inclined walls"), bounded so
// that it cannot grow unnoticed, and the effect of its optional mDBC2 condition-number guard.
// experiments/tilted_tank.json at its own resolution (dx = 0.02, 3 s, settled first), one thread; the
// figures the bounds come from, with and without the guard: docs/testing.md "Where the tests'
// figures come from". Bounds: the measured figure + 20 %, wider than the 10 % of the
// conformance bounds because a largest speed after 1.5 s of sloshing is chaotic in the summation
// order (as the symmetry figures are, tests/conformance/README.md). The guard's bound lies far below
// the default's measured figure, so the second test fails if the guard stops acting.
#include <gtest/gtest.h>

#include <fstream>

#include "test_support.hpp"

using namespace wallbench;
namespace fs = std::filesystem;

namespace {

struct TiltedTankFigures {
  double spurious_speed_over_sqrt_gH = NAN;
  double wall_work_force_over_E0 = NAN;
};

TiltedTankFigures run_tilted_tank(const std::string& name, const std::string& overrides) {
  const auto dir = test::temp_dir(name);
  const auto r = test::run_command(test::wallbench_cli() + " run " + test::source_dir() + "/experiments/tilted_tank.json" +
                                   " --boundary mdbc --threads 1 --quiet --no-vtk --out " + (dir / "out").string() + overrides);
  EXPECT_EQ(r.exit_code, 0) << r.output;
  std::ifstream in(dir / "out" / "summary.json");
  if (!in) return {};
  const auto s = nlohmann::json::parse(in);
  const auto& e = s.at("energy");
  return {s.at("validation").at("spurious_velocity").at("max_over_sqrt_gH").get<double>(),
          e.at("wall_work_force").get<double>() / e.at("E0").get<double>()};
}

}  // namespace

TEST(MdbcInclinedWalls, TheTiltedTanksSpuriousSpeedAndWallWorkStayWithinTheirRecordedBounds) {
  const auto f = run_tilted_tank("mdbc_tilted_default", "");
  EXPECT_LE(f.spurious_speed_over_sqrt_gH, 1.2 * 0.744);
  EXPECT_LE(f.wall_work_force_over_E0, 1.2 * 5.2e-3);
}

TEST(MdbcInclinedWalls, TheConditionNumberGuardRemovesTheContactLineKicks) {
  const auto f = run_tilted_tank("mdbc_tilted_guard", " --set boundary.params.max_condition=50");
  EXPECT_LE(f.spurious_speed_over_sqrt_gH, 1.2 * 0.131);
  EXPECT_LE(f.wall_work_force_over_E0, 1.2 * 1.2e-3);
}
