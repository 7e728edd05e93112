// adami_2012: the extrapolated wall pressure of a fluid at rest is hydrostatic at the wall particle
// (Adami et al. 2012, eq. 27), the density inverts the EOS (eq. 28), the viscous term sees
// 2 v_w − ṽ_w (eq. 23) and continuity the wall's velocity, the layers fill the kernel support.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "adami_2012/adami_2012.hpp"
#include "wall_particle_fixture.hpp"

using namespace wallbench;
using wallbench::plugins::Adami2012;

namespace {
Adami2012 make(const nlohmann::json& params = nlohmann::json::object()) {
  return Adami2012(ParameterSet::resolve(Adami2012::info().parameters, params, "test"));
}
// Wall particles under the middle of the floor (away from the corners' mixed neighbourhoods) that
// the fluid reaches: the lattice starts dx/2 above the floor, so the third layer (2.5 dx below it,
// 3 dx from the first row) is outside every support at rest and keeps p = χ, ρ0.
template <class F>
void for_floor_middle(const WallParticles& w, double width, const Physics& ph, F&& f) {
  for (std::size_t b = 0; b < w.size(); ++b)
    if (w.y[b] < 0.0 && w.x[b] > 0.3 * width && w.x[b] < 0.7 * width) {
      if (0.5 * ph.dx - w.y[b] < ph.kernel.support())
        f(b);
      else {
        EXPECT_EQ(w.p[b], ph.eos.background);
        EXPECT_EQ(w.rho[b], ph.eos.rho0);
      }
    }
}
}  // namespace

TEST(Adami2012, LayersFillTheKernelSupport) {
  auto c = test::make_wall_case(0.4, 0.2);
  auto t = make();
  WallParticles w;
  t.setup(SetupContext{*c.box, c.ph, c.fluid}, w);
  EXPECT_TRUE(w.joins_sums);
  EXPECT_FALSE(w.wants_density_rate);
  EXPECT_EQ(w.viscosity, WallViscosity::own_velocity);
  const int deepest = *std::max_element(w.layer.begin(), w.layer.end());
  EXPECT_EQ(deepest + 1, 3);  // ceil((2·1.3 − 0.5)/1) = 3
  double lowest = 0.0;
  for (double y : w.y) lowest = std::min(lowest, y);
  // The deepest layer 2.5 dx behind the floor: a fluid particle on the floor curve finds wall
  // particles down to 2.5 dx of its 2.6 dx support; the next layer (3.5 dx) would be outside it.
  EXPECT_NEAR(lowest, -2.5 * c.ph.dx, 1e-12);
}

// With a uniform fluid density ρ0 and a linear pressure p = ρ0 g (H − y), eq. 27 is exact for any
// neighbour set: Σ p_f W/ΣW = ρ0 g (H − ȳ) and the hydrostatic term adds ρ0 g (ȳ − y_w).
TEST(Adami2012, ExtrapolatedPressureIsExactlyHydrostaticForUniformDensity) {
  const double H = 0.2, W = 0.4, g = 9.81;
  auto c = test::make_wall_case(
      W, H, [](double, double) { return 1000.0; }, [&](double, double y) { return 1000.0 * g * (H - y); });
  auto t = make();
  WallParticles w;
  t.setup(SetupContext{*c.box, c.ph, c.fluid}, w);
  t.refresh_wall_particles(test::step_context(c), c.fluid, w);
  int checked = 0;
  for_floor_middle(w, W, c.ph, [&](std::size_t b) {
    EXPECT_NEAR(w.p[b], 1000.0 * g * (H - w.y[b]), 1e-9 * 1000.0 * g * H) << "wall particle at y = " << w.y[b];
    ++checked;
  });
  EXPECT_GT(checked, 10);
}

// With the hydrostatic Tait densities the hydrostatic term weighs ρ_f instead of ρ0: the error is
// at most g · max|ρ_f − ρ0| · 2h (the lever r_wf is shorter than the support), about 5 Pa here
// against ρ0 g H = 1962 Pa at the floor.
TEST(Adami2012, ExtrapolatedPressureAtRestIsHydrostaticAtTheWallParticle) {
  const double H = 0.2, W = 0.4, g = 9.81;
  auto c = test::make_wall_case(W, H);
  auto t = make();
  WallParticles w;
  t.setup(SetupContext{*c.box, c.ph, c.fluid}, w);
  t.refresh_wall_particles(test::step_context(c), c.fluid, w);
  double drho_max = 0.0;
  for (double r : c.fluid.rho) drho_max = std::max(drho_max, std::abs(r - c.ph.eos.rho0));
  const double tol = g * drho_max * c.ph.kernel.support();
  int checked = 0;
  for_floor_middle(w, W, c.ph, [&](std::size_t b) {
    const double exact = c.ph.eos.rho0 * g * (H - w.y[b]);
    EXPECT_NEAR(w.p[b], exact, tol) << "wall particle at y = " << w.y[b];
    // Eq. 28: the density inverts the Tait EOS at p_w.
    EXPECT_NEAR(c.ph.eos.pressure(w.rho[b]), w.p[b], 1e-9 * exact);
    EXPECT_NEAR(w.c[b], c.ph.eos.sound_speed(w.rho[b]), 1e-12);
    ++checked;
  });
  EXPECT_GT(checked, 10);
  EXPECT_LT(tol, 0.01 * c.ph.eos.rho0 * g * H);  // the bound is a sharp test, not a loose one
}

// Eq. 28 with a background pressure χ: ρ_w inverts the EOS at p_w − χ.
TEST(Adami2012, DensityInvertsTheEquationOfStateWithBackgroundPressure) {
  TaitEOS eos;
  eos.c0 = 20.0;
  eos.background = 500.0;
  plugins::AdamiSums s;
  s.w = 2.0;
  s.pw = 2.0 * 1500.0;  // mean fluid pressure 1500 Pa, no lever
  const auto st = plugins::adami_wall_state(s, 0.0, -9.81, eos, false);
  EXPECT_DOUBLE_EQ(st.p, 1500.0);
  EXPECT_NEAR(eos.pressure(st.rho), 1500.0, 1e-9);
  EXPECT_NEAR(st.rho, eos.rho0 * std::pow(1000.0 / eos.B() + 1.0, 1.0 / 7.0), 1e-12);
  // No neighbours: the wall rests at the background pressure and ρ0.
  const auto none = plugins::adami_wall_state(plugins::AdamiSums{}, 0.0, -9.81, eos, false);
  EXPECT_EQ(none.p, 500.0);
  EXPECT_EQ(none.rho, eos.rho0);
  // The clip acts on a tension only.
  s.pw = -2.0 * 100.0;
  EXPECT_DOUBLE_EQ(plugins::adami_wall_state(s, 0.0, -9.81, eos, false).p, -100.0);
  EXPECT_DOUBLE_EQ(plugins::adami_wall_state(s, 0.0, -9.81, eos, true).p, 0.0);
}

// Eq. 22–23: a fluid sliding at u along the floor gives the viscous term the dummy velocity −u
// (no slip: the wall velocity 0 is the mean of u and −u), continuity the wall's own 0.
TEST(Adami2012, NoSlipDummyVelocityInTheViscousTermOnly) {
  const double H = 0.2, W = 0.4;
  auto c = test::make_wall_case(W, H);
  std::fill(c.fluid.vx.begin(), c.fluid.vx.end(), 0.3);
  std::fill(c.fluid.vy.begin(), c.fluid.vy.end(), -0.1);
  for (const char* slip : {"no_slip", "free_slip"}) {
    auto t = make({{"slip", slip}});
    WallParticles w;
    t.setup(SetupContext{*c.box, c.ph, c.fluid}, w);
    t.refresh_wall_particles(test::step_context(c), c.fluid, w);
    EXPECT_EQ(w.viscosity, std::string(slip) == "no_slip" ? WallViscosity::own_velocity : WallViscosity::none);
    for_floor_middle(w, W, c.ph, [&](std::size_t b) {
      EXPECT_EQ(w.vx[b], 0.0);
      EXPECT_EQ(w.vy[b], 0.0);
      EXPECT_NEAR(w.vvx[b], -0.3, 1e-12);
      EXPECT_NEAR(w.vvy[b], 0.1, 1e-12);
    });
  }
}
