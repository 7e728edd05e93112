// ghost_tangent: kernel-sum completeness of the mirrored lattice next to a flat wall and at a 90°
// corner (one image per wall, not N), free/no-slip ghost velocity, no axis-aligned assumption.
#include <gtest/gtest.h>

#include <cmath>

#include "test_support.hpp"
#include "wallbench/host/plugin_host.hpp"

using namespace wallbench;
namespace fs = std::filesystem;

namespace {
struct Setup {
  Physics ph;
  FluidParticles fluid;
  WallParticles wall;
};

// A lattice at rest filling [0, W] x [0, H] in box coordinates, rotated by `deg` about the origin.
Setup make(const geometry::Container& box, double deg, const nlohmann::json& params, double W = 1.0, double H = 0.6) {
  Setup s;
  s.ph.dx = 0.05;
  s.ph.h = 1.3 * s.ph.dx;
  s.ph.kernel.h = s.ph.h;
  s.ph.fluid_mass = s.ph.eos.rho0 * s.ph.dx * s.ph.dx;
  const double c = std::cos(deg * M_PI / 180), sn = std::sin(deg * M_PI / 180);
  std::int64_t id = 0;
  for (int j = 0; (j + 0.5) * s.ph.dx < H; ++j)
    for (int i = 0; (i + 0.5) * s.ph.dx < W; ++i) {
      const double x = (i + 0.5) * s.ph.dx, y = (j + 0.5) * s.ph.dx;
      s.fluid.x.push_back(c * x - sn * y);
      s.fluid.y.push_back(sn * x + c * y);
      s.fluid.vx.push_back(0.3);
      s.fluid.vy.push_back(-0.2);
      s.fluid.rho.push_back(s.ph.eos.rho0);
      s.fluid.p.push_back(0);
      s.fluid.c.push_back(s.ph.eos.c0);
      s.fluid.mass.push_back(s.ph.fluid_mass);
      s.fluid.id.push_back(id++);
    }
  auto plugin = PluginHost::load(fs::path(WALLBENCH_PLUGIN_DIR) / "libwallbench_ghost_tangent.so");
  auto t = plugin->create(ParameterSet::resolve(plugin->info().parameters, params, "test"));
  t->setup(SetupContext{box, s.ph, s.fluid}, s.wall);
  return s;
}

// Shepard sum Σ_j V_j W_ij over fluid and ghosts at point (x, y).
double kernel_sum(const Setup& s, double x, double y) {
  double sum = 0;
  for (std::size_t j = 0; j < s.fluid.size(); ++j)
    sum += s.fluid.mass[j] / s.fluid.rho[j] * s.ph.kernel.w(std::hypot(x - s.fluid.x[j], y - s.fluid.y[j]));
  for (std::size_t b = 0; b < s.wall.size(); ++b)
    sum += s.wall.mass[b] / s.wall.rho[b] * s.ph.kernel.w(std::hypot(x - s.wall.x[b], y - s.wall.y[b]));
  return sum;
}

double interior_sum(double dx, const Kernel& k) {
  double sum = 0;
  for (int i = -10; i <= 10; ++i)
    for (int j = -10; j <= 10; ++j) sum += dx * dx * k.w(dx * std::hypot(i, j));
  return sum;
}

struct Rotated {
  double c, s;
  geometry::Point2 operator()(double x, double y) const { return {c * x - s * y, s * x + c * y}; }
};
}  // namespace

class GhostTangentCompleteness : public ::testing::TestWithParam<std::tuple<std::string, std::string, double>> {};

TEST_P(GhostTangentCompleteness, FlatWallAndCornerSeeAFullNeighbourhood) {
  const auto [mode, corner, deg] = GetParam();
  // The lattice fills the box's lower part completely (box 1 x 1.2, fluid 1 x 0.6).
  const auto box = geometry::Container::box(1.0, 1.2, {0, 0}, deg);
  const auto s = make(*box, deg, {{"mode", mode}, {"corner_treatment", corner}});
  const double dx = s.ph.dx, interior = interior_sum(dx, s.ph.kernel);
  EXPECT_NEAR(interior, 1.01, 0.01);  // Wendland C2 at h = 1.3 dx
  const Rotated R{std::cos(deg * M_PI / 180), std::sin(deg * M_PI / 180)};
  // First row, middle of the bottom (dx/2 from the wall): one mirrored image, not N.
  const auto mid = R(0.5 * dx + 10 * dx, 0.5 * dx);
  EXPECT_NEAR(kernel_sum(s, mid.x, mid.y), interior, 0.01 * interior) << mode << " " << corner;
  // Second row.
  const auto second = R(0.5 * dx + 10 * dx, 1.5 * dx);
  EXPECT_NEAR(kernel_sum(s, second.x, second.y), interior, 0.01 * interior);
  // The corner particle and its neighbour along the bottom: two walls plus the corner image.
  for (int k : {0, 1}) {
    const auto c = R((0.5 + k) * dx, 0.5 * dx);
    EXPECT_NEAR(kernel_sum(s, c.x, c.y), interior, 0.02 * interior) << "corner particle " << k;
  }
}

INSTANTIATE_TEST_SUITE_P(Modes, GhostTangentCompleteness,
                         ::testing::Values(std::make_tuple("multiple_tangent", "mass_division", 0.0),
                                           std::make_tuple("multiple_tangent", "point_reflection", 0.0),
                                           std::make_tuple("single_tangent", "mass_division", 0.0),
                                           std::make_tuple("single_tangent", "point_reflection", 0.0),
                                           std::make_tuple("multiple_tangent", "mass_division", 10.0),
                                           std::make_tuple("multiple_tangent", "point_reflection", 33.0)));

TEST(GhostTangent, WithoutMassDivisionAFlatWallIsOverCounted) {
  const auto box = geometry::Container::box(1.0, 1.2);
  const auto s = make(*box, 0.0, {{"corner_treatment", "none"}});
  const double dx = s.ph.dx;
  EXPECT_GT(kernel_sum(s, 10.5 * dx, 0.5 * dx), 1.3 * interior_sum(dx, s.ph.kernel));
}

TEST(GhostTangent, GhostVelocityFreeSlipAndNoSlip) {
  const auto box = geometry::Container::box(1.0, 1.2);
  for (const std::string slip : {"free_slip", "no_slip"}) {
    const auto s = make(*box, 0.0, {{"slip", slip}});
    ASSERT_GT(s.wall.size(), 0u);
    EXPECT_TRUE(s.wall.joins_sums);
    EXPECT_TRUE(s.wall.positions_change);
    for (std::size_t b = 0; b < s.wall.size(); ++b) {
      const std::size_t i = static_cast<std::size_t>(s.wall.source[b]);
      if (std::abs(s.wall.ny[b] - 1.0) > 1e-12) continue;  // bottom wall ghosts (normal +y)
      EXPECT_NEAR(s.wall.y[b], -s.fluid.y[i], 1e-12);
      EXPECT_NEAR(s.wall.x[b], s.fluid.x[i], 1e-12);
      if (slip == "free_slip") {
        EXPECT_DOUBLE_EQ(s.wall.vx[b], 0.3);
        EXPECT_DOUBLE_EQ(s.wall.vy[b], 0.2);
      } else {
        EXPECT_DOUBLE_EQ(s.wall.vx[b], -0.3);
        EXPECT_DOUBLE_EQ(s.wall.vy[b], 0.2);
      }
      EXPECT_DOUBLE_EQ(s.wall.rho[b], s.fluid.rho[i]);
    }
  }
}

TEST(GhostTangent, OnlyParticlesWithinTheSupportAreMirrored) {
  const auto box = geometry::Container::box(1.0, 1.2);
  const auto s = make(*box, 0.0, {});
  for (std::size_t b = 0; b < s.wall.size(); ++b) {
    const std::size_t i = static_cast<std::size_t>(s.wall.source[b]);
    EXPECT_LT(box->signed_distance({s.fluid.x[i], s.fluid.y[i]}), 2.0 * s.ph.h + 1e-12);
    EXPECT_FALSE(box->inside({s.wall.x[b], s.wall.y[b]}));
  }
}

// run_away = reflect (plugins/common/run_away_reflection.hpp): a particle that ended a step behind
// the wall takes its image's state — position mirrored about the tangent at the closest wall point,
// normal velocity reversed, tangential kept — on a rotated wall and through a corner; with
// restitution e the returned depth and normal speed scale by e. Particles inside are not touched.
TEST(GhostTangent, RunAwayReflectionReturnsAParticleAsItsOwnImage) {
  for (double deg : {0.0, 27.0}) {
    const Rotated R{std::cos(deg * M_PI / 180), std::sin(deg * M_PI / 180)};
    const auto box = geometry::Container::box(1.0, 1.2, {0, 0}, deg);
    for (double e : {1.0, 0.5}) {
      auto plugin = PluginHost::load(fs::path(WALLBENCH_PLUGIN_DIR) / "libwallbench_ghost_tangent.so");
      auto t = plugin->create(ParameterSet::resolve(plugin->info().parameters, {{"restitution", e}}, "test"));
      ASSERT_TRUE(t->stages() & kStageConstraint);
      auto s = make(*box, deg, {}, 0.2, 0.2);
      t->setup(SetupContext{*box, s.ph, s.fluid}, s.wall);
      const std::size_t inside = s.fluid.size();
      auto add = [&](double x, double y, double vx, double vy) {  // box coordinates
        const auto p = R(x, y), v = R(vx, vy);
        s.fluid.x.push_back(p.x);
        s.fluid.y.push_back(p.y);
        s.fluid.vx.push_back(v.x);
        s.fluid.vy.push_back(v.y);
        s.fluid.rho.push_back(1000);
        s.fluid.p.push_back(0);
        s.fluid.c.push_back(s.ph.eos.c0);
        s.fluid.mass.push_back(s.ph.fluid_mass);
        s.fluid.id.push_back(static_cast<std::int64_t>(s.fluid.size()));
      };
      add(0.5, -0.002, 0.7, -0.4);    // 2 mm below the bottom, moving out
      add(1.003, 0.6, 0.3, 0.25);     // 3 mm right of the right wall
      add(1.002, -0.001, 0.2, -0.1);  // behind the lower-right corner: both walls
      const auto before = s.fluid;
      // setup() cached the clearances of the lattice only; the new particles are unknown → checked.
      t->setup(SetupContext{*box, s.ph, s.fluid}, s.wall);
      t->constrain(StepContext{*box, s.ph, 0.0, 1e-4, 0, nullptr}, s.fluid);
      for (std::size_t i = 0; i < inside; ++i) {
        EXPECT_EQ(s.fluid.x[i], before.x[i]);
        EXPECT_EQ(s.fluid.vy[i], before.vy[i]);
      }
      auto local = [&](std::size_t i) {  // back to box coordinates
        return geometry::Point2{R.c * s.fluid.x[i] + R.s * s.fluid.y[i], -R.s * s.fluid.x[i] + R.c * s.fluid.y[i]};
      };
      auto local_v = [&](std::size_t i) {
        return geometry::Point2{R.c * s.fluid.vx[i] + R.s * s.fluid.vy[i], -R.s * s.fluid.vx[i] + R.c * s.fluid.vy[i]};
      };
      const double tol = 1e-12;
      auto p0 = local(inside), v0 = local_v(inside);
      EXPECT_NEAR(p0.x, 0.5, tol);
      EXPECT_NEAR(p0.y, e * 0.002, tol);
      EXPECT_NEAR(v0.x, 0.7, tol);
      EXPECT_NEAR(v0.y, e * 0.4, tol);
      auto p1 = local(inside + 1), v1 = local_v(inside + 1);
      EXPECT_NEAR(p1.x, 1.0 - e * 0.003, tol);
      EXPECT_NEAR(p1.y, 0.6, tol);
      EXPECT_NEAR(v1.x, -e * 0.3, tol);
      EXPECT_NEAR(v1.y, 0.25, tol);
      auto p2 = local(inside + 2), v2 = local_v(inside + 2);
      EXPECT_TRUE(box->inside({s.fluid.x[inside + 2], s.fluid.y[inside + 2]})) << p2.x << " " << p2.y;
      EXPECT_LT(v2.x, 0.0);
      EXPECT_GT(v2.y, 0.0);
      if (e == 1.0) EXPECT_NEAR(std::hypot(v2.x, v2.y), std::hypot(0.2, 0.1), tol);  // elastic: |v| kept
      const auto summary = t->run_summary();
      EXPECT_EQ(summary.at("run_away_reflections").get<int>(), 3);
      EXPECT_NEAR(summary.at("run_away_max_depth_over_dx").get<double>(), 0.003 / s.ph.dx, 1e-9);
    }
  }
  // run_away = none: the pure image method leaves the particle where it is.
  auto plugin = PluginHost::load(fs::path(WALLBENCH_PLUGIN_DIR) / "libwallbench_ghost_tangent.so");
  auto t = plugin->create(ParameterSet::resolve(plugin->info().parameters, {{"run_away", "none"}}, "test"));
  EXPECT_FALSE(t->stages() & kStageConstraint);
}
