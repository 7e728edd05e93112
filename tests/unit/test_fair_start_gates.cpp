// The fair start's automatic gates (docs/core.md "Fair start"): a block face gets a gate when the
// container does not hold it, never the free surface. Known answers from the bundled scenarios'
// geometry.
#include <gtest/gtest.h>

#include <set>
#include <string>

#include "test_support.hpp"
#include "wallbench/scenario.hpp"

using namespace wallbench;

namespace {

std::set<std::string> gate_faces(const std::string& scenario, const std::vector<std::string>& sets = {}) {
  const Scenario s = load_scenario(std::filesystem::path(test::source_dir()) / "experiments" / scenario, sets);
  std::set<std::string> faces;
  for (const auto& g : s.settle.gates) faces.insert(std::to_string(g.block) + (g.axis == 0 ? ":x_" : ":y_") + (g.side > 0 ? "max" : "min"));
  return faces;
}

}  // namespace

TEST(FairStartGates, DamBreakColumnIsGatedOnItsFreeSideOnly) {
  // Column [0, 1] × [0, 2] in a 4 m tank: left and bottom faces lie on the walls, the top is the
  // free surface, the right face looks at a wall 3 m away (3 × the 1 m width > 0.25).
  EXPECT_EQ(gate_faces("dam_break.json"), (std::set<std::string>{"0:x_max"}));
  EXPECT_EQ(gate_faces("colagrossi_dam_break.json"), (std::set<std::string>{"0:x_max"}));
}

TEST(FairStartGates, TankAtRestHasNoGate) { EXPECT_TRUE(gate_faces("hydrostatic.json").empty()); }

TEST(FairStartGates, CurvedWallWithinAQuarterWidthHoldsTheFace) {
  // The catenary column's left face is 0.023–0.054 m from the 2nP wall (< 0.25 × 0.5 m): held by
  // the container, not gated; its right face looks 1.45 m across the well.
  EXPECT_EQ(gate_faces("catenary_dam_break.json"), (std::set<std::string>{"0:x_max"}));
  // The centred column is 0.75 m from either wall: both sides gated.
  EXPECT_EQ(gate_faces("catenary_center_collapse.json"), (std::set<std::string>{"0:x_max", "0:x_min"}));
}

TEST(FairStartGates, SettleIsOnForFluidAtRestAndOffForAThrownBlock) {
  const auto file = std::filesystem::path(test::source_dir()) / "experiments" / "dam_break.json";
  EXPECT_TRUE(load_scenario(file, {}).settle.enabled);
  EXPECT_FALSE(load_scenario(file, {"fluid.0.velocity=[1.0, 0.0]"}).settle.enabled);
  EXPECT_FALSE(load_scenario(file, {"settle.enabled=false"}).settle.enabled);
  EXPECT_TRUE(load_scenario(file, {"fluid.0.velocity=[1.0, 0.0]", "settle.enabled=true"}).settle.enabled);
}

TEST(FairStartGates, BadSettleKeysAreBadInput) {
  const auto file = std::filesystem::path(test::source_dir()) / "experiments" / "dam_break.json";
  EXPECT_THROW(load_scenario(file, {"settle.enabled=\"sometimes\""}), InputError);
  EXPECT_THROW(load_scenario(file, {"settle.gates=[{\"block\": 3, \"face\": \"x_max\"}]"}), InputError);
  EXPECT_THROW(load_scenario(file, {"settle.gates=[{\"block\": 0, \"face\": \"left\"}]"}), InputError);
  EXPECT_THROW(load_scenario(file, {"settle.min_time=5", "settle.max_time=1"}), InputError);
  EXPECT_THROW(load_scenario(file, {"settle.damping_time=-1"}), InputError);
}
