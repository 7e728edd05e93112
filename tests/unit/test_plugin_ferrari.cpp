// ferrari: the point-mirrored ghosts of a particle next to a flat wall complete the truncated
// lattice's normal kernel gradient (a uniform pressure exerts ~no net force), the Rusanov term
// vanishes, the continuity term repels an approaching particle, and marker spacing does not matter.
#include <gtest/gtest.h>

#include <cmath>

#include "test_support.hpp"
#include "wallbench/host/plugin_host.hpp"

using namespace wallbench;
namespace fs = std::filesystem;

namespace {
struct Case {
  Physics ph;
  FluidParticles fluid;
  WallParticles wall;
  WallTerms out;
};

// A lattice at uniform pressure p filling the lower part of a box rotated by `deg`; wall terms evaluated.
Case run(double deg, const nlohmann::json& params, double p, double vn = 0.0) {
  Case s;
  s.ph.dx = 0.05;
  s.ph.h = 1.3 * s.ph.dx;
  s.ph.kernel.h = s.ph.h;
  s.ph.fluid_mass = s.ph.eos.rho0 * s.ph.dx * s.ph.dx;
  const double c = std::cos(deg * M_PI / 180), sn = std::sin(deg * M_PI / 180);
  const double rho = s.ph.eos.density(p);
  for (int j = 0; j < 12; ++j)
    for (int i = 0; i < 20; ++i) {
      const double x = (i + 0.5) * s.ph.dx, y = (j + 0.5) * s.ph.dx;
      s.fluid.x.push_back(c * x - sn * y);
      s.fluid.y.push_back(sn * x + c * y);
      // normal velocity vn along the bottom's inward normal (−vn: approaching)
      s.fluid.vx.push_back(-sn * vn);
      s.fluid.vy.push_back(c * vn);
      s.fluid.rho.push_back(rho);
      s.fluid.p.push_back(p);
      s.fluid.c.push_back(s.ph.eos.sound_speed(rho));
      s.fluid.mass.push_back(s.ph.fluid_mass);
      s.fluid.id.push_back(static_cast<std::int64_t>(s.fluid.id.size()));
    }
  const auto box = geometry::Container::box(1.0, 1.2, {0, 0}, deg);
  auto plugin = PluginHost::load(fs::path(WALLBENCH_PLUGIN_DIR) / "libwallbench_ferrari.so");
  auto t = plugin->create(ParameterSet::resolve(plugin->info().parameters, params, "test"));
  t->setup(SetupContext{*box, s.ph, s.fluid}, s.wall);
  NeighbourGrid grid;
  grid.build(s.fluid.x.data(), s.fluid.y.data(), s.fluid.size(), s.ph.kernel.support());
  StepContext ctx{*box, s.ph, 0.0, 1e-4, 0, &grid};
  s.out.resize_and_zero(s.fluid.size());
  t->add_wall_terms(ctx, s.fluid, s.wall, s.out);
  return s;
}

// Normal (into the fluid) component of the fluid's own-pressure truncation force on particle i:
// −Σ_j m_j 2p/ρ² ∇_iW_ij (zero in the interior of a uniform lattice).
double fluid_normal_force(const Case& s, std::size_t i, double nx, double ny) {
  double f = 0;
  for (std::size_t j = 0; j < s.fluid.size(); ++j) {
    const double dx = s.fluid.x[i] - s.fluid.x[j], dy = s.fluid.y[i] - s.fluid.y[j], r = std::hypot(dx, dy);
    if (r <= 0 || r >= s.ph.kernel.support()) continue;
    const double fr = s.ph.kernel.dw_dr(r) / r, pt = 2.0 * s.fluid.p[i] / (s.fluid.rho[i] * s.fluid.rho[i]);
    f -= s.fluid.mass[j] * pt * (dx * nx + dy * ny) * fr;
  }
  return f;
}

// The header's first-row figure computed from its formula, not by the plugin. A particle at height
// d = dx/2 above a flat wall (y = 0) with markers at x_w = kΔs: each marker gives the ghost
// x_G = 2x_w − x_i with weight ω = 2Δs/dx, pushing i off the wall with 2 m p/ρ² S,
// S = Σ_G ω (x_i − x_G)·n (−W′(r_iG)/r_iG). Written per unit marker arc, S = Σ_k Δs g(x_i − kΔs) with
//   g(s) = (2/dx) · 2d · (−W′(r)/r),  r = 2√(s² + d²),   s = (x_i − x_w) along the wall,
// i.e. the trapezoid rule of step Δs for the row integral S_∞ = ∫ g ds, which does not depend on Δs.
// g vanishes for |s| ≥ s_max = √(h² − d²) (ghost beyond 2h), which is exactly the plugin's reach
// |x_i − x_w| < h, so the plugin keeps every ghost of this sum.
double ghost_row_integrand(const Kernel& k, double dx, double s) {
  const double d = 0.5 * dx, gy = 2.0 * d, r = 2.0 * std::hypot(s, d);
  return (2.0 / dx) * gy * (-k.dw_dr(r) / r);
}
double ghost_row_reach(const Kernel& k, double dx) { return std::sqrt(k.h * k.h - 0.25 * dx * dx); }

// 2 dx³ S of the ghost row of markers spaced Δs, for a particle at x_along (markers at kΔs).
double first_row_figure(const Kernel& k, double dx, double marker_spacing, double x_along) {
  const double reach = ghost_row_reach(k, dx);
  double S = 0;
  for (long m = static_cast<long>(std::floor((x_along - reach) / marker_spacing));
       m <= static_cast<long>(std::ceil((x_along + reach) / marker_spacing)); ++m)
    S += marker_spacing * ghost_row_integrand(k, dx, x_along - m * marker_spacing);
  return 2.0 * dx * dx * dx * S;
}

// 2 dx³ S_∞, the limit of fine markers: composite Simpson over the support of g. g is C² with a jump
// in g‴ only at ±s_max (W′ ∝ (1 − q/2)³ for Wendland C2), so 4000 panels leave ~1e-10 relative.
double first_row_figure_continuum(const Kernel& k, double dx) {
  const int n = 4000;
  const double a = -ghost_row_reach(k, dx), step = -2.0 * a / n;
  double sum = 0;
  for (int i = 0; i <= n; ++i) {
    const double g = ghost_row_integrand(k, dx, a + i * step);
    sum += (i == 0 || i == n) ? g : (i % 2 ? 4 * g : 2 * g);
  }
  return 2.0 * dx * dx * dx * sum * step / 3.0;
}

// Bound of the trapezoid error |Σ_k Δs g(a + kΔs) − ∫g| for this compactly supported g (Euler–Maclaurin
// with the periodic Bernoulli function B̃₃, |B̃₃| ≤ √3/36; the end terms vanish with g, g′, g″):
//   |E| ≤ Δs³ (√3/216) ∫|g‴| ds,
// valid because g″ is continuous (Wendland C2; the cubic spline's W″ jumps and would need the Δs² form).
// ∫|g‴| by a midpoint sum of the 5-point third difference (step e = 1e-3 dx: its error is O(e²), and at
// the two jumps of g‴ it only smooths over 4e), returned as 2 dx³ E so it compares with the figures.
double first_row_quadrature_error_bound(const Kernel& k, double dx, double marker_spacing) {
  const int n = 4000;
  const double reach = ghost_row_reach(k, dx), step = 2.0 * reach / n, e = 1e-3 * dx;
  double integral = 0;
  for (int i = 0; i < n; ++i) {
    const double s = -reach + (i + 0.5) * step;
    auto g = [&](double t) { return ghost_row_integrand(k, dx, t); };
    integral += std::abs((g(s + 2 * e) - 2 * g(s + e) + 2 * g(s - e) - g(s - 2 * e)) / (2 * e * e * e)) * step;
  }
  return 2.0 * dx * dx * dx * std::pow(marker_spacing, 3) * std::sqrt(3.0) / 216.0 * integral;
}

// 2 dx³ S as the plugin produced it: ay = 2 m p/ρ² S at rest (no viscosity, Rusanov ≡ 0).
double plugin_first_row_figure(const Case& s, std::size_t i, double p) {
  const double rho = s.fluid.rho[i], m = s.fluid.mass[i], dx = s.ph.dx;
  return 2.0 * dx * dx * dx * s.out.ay[i] * rho * rho / (2.0 * m * p);
}
}  // namespace

TEST(Ferrari, MirroredRowCompletesTheNormalGradientOfAFlatWall) {
  for (double deg : {0.0, 10.0}) {
    const auto s = run(deg, {}, 5000.0);
    const double nx = -std::sin(deg * M_PI / 180), ny = std::cos(deg * M_PI / 180);
    EXPECT_FALSE(s.wall.joins_sums);
    const std::size_t i = 10;  // first row, mid-bottom (dx/2 from the wall, between two markers)
    const double fluid = fluid_normal_force(s, i, nx, ny);
    const double wall = s.out.ax[i] * nx + s.out.ay[i] * ny;
    EXPECT_LT(fluid, 0.0);  // the truncated lattice pushes the first row into the wall
    EXPECT_GT(wall, 0.0);   // the ghosts push it back
    // 82 % (between markers) … 103 % (above a marker) of the deficit (docs/plugins/ferrari.md, the weight ω_w).
    EXPECT_GT(wall / -fluid, 0.75) << deg;
    EXPECT_LT(wall / -fluid, 1.10) << deg;
    // Second row (1.5 dx): out of reach of the ghosts (|x_i − x_w| ≥ h), as in the paper.
    EXPECT_DOUBLE_EQ(s.out.ax[20 + 10], 0.0);
  }
}

TEST(Ferrari, LiteralFullMassPerWallParticleSuppliesAboutHalf) {
  const auto row = run(0.0, {}, 5000.0), literal = run(0.0, {{"weighting", "per_wall_particle"}}, 5000.0);
  EXPECT_NEAR(literal.out.ay[10] / row.out.ay[10], 0.5, 1e-9);
  const auto one = run(0.0, {{"weighting", "one_image"}}, 5000.0);
  EXPECT_LT(one.out.ay[10], literal.out.ay[10]);
}

TEST(Ferrari, IndependentOfWallParticleSpacing) {
  // The marker spacing Δs only changes the quadrature of one spacing-independent row integral S_∞
  // (first_row_figure): at Δs = dx the ghost row (spacing 2dx) under-resolves the kernel, finer
  // markers converge to S_∞. The lattice (x_i = (i + ½)dx) sits midway between markers at Δs = dx and
  // above one at dx/2 and dx/4.
  const double p = 5000.0;
  for (double spacing : {1.0, 0.5, 0.25}) {
    const auto s = run(0.0, {{"spacing", spacing}}, p);
    ASSERT_EQ(s.ph.kernel.type, Kernel::Type::wendland_c2);  // the error bound needs g″ continuous
    const double dx = s.ph.dx, marker_spacing = spacing * dx;
    const double continuum = first_row_figure_continuum(s.ph.kernel, dx);
    const double quadrature_bound = first_row_quadrature_error_bound(s.ph.kernel, dx, marker_spacing);
    for (std::size_t i = 4; i < 16; ++i) {  // bottom row, away from the corners
      const double plugin = plugin_first_row_figure(s, i, p);
      // The plugin evaluates the same finite sum over the same ghosts as first_row_figure: only
      // round-off separates them (marker positions from the arc-length sampler and the p/ρ² factors
      // carry a few ulp, ~1e-15 relative), so 1e-12 catches any change of a weight or a ghost.
      const double lattice = first_row_figure(s.ph.kernel, dx, marker_spacing, s.fluid.x[i]);
      EXPECT_NEAR(plugin, lattice, 1e-12 * lattice) << "spacing " << spacing << " i=" << i;
      // and the spacing dependence is no larger than the trapezoid error bound of that sum.
      EXPECT_LE(std::abs(plugin - continuum), quadrature_bound) << "spacing " << spacing << " i=" << i;
    }
  }
}

TEST(Ferrari, DensityRateZeroAtRestPositiveWhenApproaching) {
  const auto rest = run(0.0, {}, 5000.0);
  for (std::size_t i = 0; i < rest.fluid.size(); ++i) EXPECT_EQ(rest.out.drho[i], 0.0);  // Rusanov ≡ 0 (ρ_G = ρ_i)
  const auto in = run(0.0, {}, 5000.0, -0.5), out = run(0.0, {}, 5000.0, +0.5);
  EXPECT_GT(in.out.drho[10], 0.0);
  EXPECT_LT(out.out.drho[10], 0.0);
}

// The header's derivation of the bottom-pressure excess: the wall force on a first-row particle at
// uniform p is 2 m p/ρ² S, and holding a column needs 2 dx³ S = 1. A first-row particle midway
// between markers (this lattice: particles at (i + ½)dx, markers at k dx) has its ghosts at odd
// multiples of dx along the wall with ω = 2; the header quotes 2 dx³ S = 0.74 there (p_1 = 1.35 ρgH).
TEST(Ferrari, FirstRowSuppliesThreeQuartersOfTheColumnForce) {
  const double p = 5000.0;
  const auto s = run(0.0, {}, p);
  const double dx = s.ph.dx;
  for (std::size_t i = 4; i < 16; ++i) {  // away from the corners
    // Same ghosts, same sum as the plugin (first_row_figure): only round-off (~1e-15 relative)
    // separates them, see IndependentOfWallParticleSpacing.
    const double expected = first_row_figure(s.ph.kernel, dx, dx, s.fluid.x[i]);
    EXPECT_NEAR(plugin_first_row_figure(s, i, p), expected, 1e-12 * expected) << i;
    // The header's figure is given to two digits.
    EXPECT_NEAR(expected, 0.74, 0.005) << i;
  }
  EXPECT_EQ(s.out.ay[20 + 10], 0.0);  // the second row (d = 1.5 dx > h) has no ghost
}
