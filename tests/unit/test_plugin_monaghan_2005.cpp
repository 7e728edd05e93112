// monaghan_2005 (Monaghan 2005; PySPH MonaghanBoundaryForce): F and χ, the y > 0 guard, direction on a rotated wall.
#include <gtest/gtest.h>

#include <cmath>

#include "monaghan_2005/monaghan_2005.hpp"
#include "wall_force_fixture.hpp"

using namespace wallbench;
using plugins::Monaghan2005;

TEST(PluginMonaghan2005, FIsContinuousAtItsJoinsAndVanishesAtTwo) {
  const double e = 1e-12;
  for (double q : {2.0 / 3.0, 1.0, 2.0}) EXPECT_NEAR(Monaghan2005::F(q - e), Monaghan2005::F(q + e), 1e-10) << q;
  EXPECT_DOUBLE_EQ(Monaghan2005::F(0.3), 2.0 / 3.0);
  EXPECT_DOUBLE_EQ(Monaghan2005::F(1.0), 0.5);
  EXPECT_EQ(Monaghan2005::F(2.5), 0.0);
  EXPECT_EQ(Monaghan2005::F(-0.1), 0.0);
}

TEST(PluginMonaghan2005, ChiIsAHatThatSumsToOneBetweenNeighbours) {
  const double dp = 0.02;
  EXPECT_DOUBLE_EQ(Monaghan2005::chi(0.0, dp), 1.0);
  EXPECT_DOUBLE_EQ(Monaghan2005::chi(dp, dp), 0.0);
  EXPECT_EQ(Monaghan2005::chi(1.01 * dp, dp), 0.0);
  for (double s = 0.0; s <= 1.0; s += 0.05)
    EXPECT_NEAR(Monaghan2005::chi(s * dp, dp) + Monaghan2005::chi((s - 1.0) * dp, dp), 1.0, 1e-14) << s;
}

TEST(PluginMonaghan2005, GammaIsGuardedAtAndBehindTheWall) {
  EXPECT_EQ(Monaghan2005::Gamma(0.0, 0.026, 39.24), 0.0);  // PySPH: β/y before the q test → NaN at y = 0
  EXPECT_EQ(Monaghan2005::Gamma(-1e-3, 0.026, 39.24), 0.0);
  EXPECT_DOUBLE_EQ(Monaghan2005::Gamma(0.01, 0.026, 39.24), 39.24 / 0.01 * (2.0 / 3.0));
}

TEST(PluginMonaghan2005, PushesAlongTheInwardNormalOfARotatedWallWithAConstantForceAlongIt) {
  const auto box = geometry::Container::box(2.0, 1.0, {0.3, -0.2}, 30.0);
  test::WallForceProbe probe("monaghan_2005", nullptr, box);
  const auto& ph = probe.physics();
  const std::size_t b = probe.middle_marker();
  const auto n = probe.normal(b), t = probe.tangent(b), xb = probe.position(b);
  EXPECT_NEAR(box->signed_distance(xb), 0.0, 1e-9);  // markers on the wall
  const double y = 0.5 * ph.dx;
  const auto a0 = probe.acceleration(xb + n * y);
  EXPECT_GT(a0.dot(n), 0.0);
  EXPECT_LT(test::sin_angle(a0, n), 1e-12);
  // f = ½ (β/y) F(y/h) with β = 0.02 c0², same mass boundary particles.
  const double beta = 0.02 * ph.eos.c0 * ph.eos.c0;
  EXPECT_NEAR(a0.norm(), 0.5 * beta / y * Monaghan2005::F(y / ph.h), 1e-9 * a0.norm());
  // Sliding parallel to the wall: the same force everywhere between two boundary particles.
  for (double s : {0.1, 0.25, 0.5, 0.8}) {
    const auto a = probe.acceleration(xb + n * y + t * (s * ph.dx));
    EXPECT_NEAR(a.norm(), a0.norm(), 1e-9 * a0.norm()) << s;
    EXPECT_LT(test::sin_angle(a, n), 1e-12) << s;
  }
  // Behind the wall line: nothing (and no NaN).
  const auto behind = probe.acceleration(xb - n * (0.1 * ph.dx));
  EXPECT_EQ(behind.x, 0.0);
  EXPECT_EQ(behind.y, 0.0);
  const auto on = probe.acceleration(xb);
  EXPECT_TRUE(std::isfinite(on.x) && std::isfinite(on.y));
}

TEST(PluginMonaghan2005, GammaStiffnessIsTheSlopeOfGamma) {
  // |dΓ/dy| against a central difference of Γ, in each piece of F (q = y/h), and (2/3)β/y² in the 1/y layer.
  const double h = 0.026, beta = 39.24;
  for (double q : {0.05, 0.3, 0.6, 0.8, 0.95, 1.2, 1.7, 1.95}) {
    const double y = q * h, e = 1e-7 * h;
    const double slope = (Monaghan2005::Gamma(y + e, h, beta) - Monaghan2005::Gamma(y - e, h, beta)) / (2.0 * e);
    EXPECT_NEAR(plugins::monaghan2005::Gamma_stiffness(y, h, beta), std::abs(slope), 1e-5 * std::abs(slope)) << q;
  }
  EXPECT_DOUBLE_EQ(plugins::monaghan2005::Gamma_stiffness(0.1 * h, h, beta), (2.0 / 3.0) * beta / (0.01 * h * h));
  EXPECT_EQ(plugins::monaghan2005::Gamma_stiffness(0.0, h, beta), 0.0);
  EXPECT_EQ(plugins::monaghan2005::Gamma_stiffness(2.5 * h, h, beta), 0.0);
}

TEST(PluginMonaghan2005, TimeStepResolvesTheOneOverYLayerSoNoParticleStepsOverIt) {
  // Γ = (2/3)β/y next to the wall: a logarithmic barrier, impermeable only if the step resolves it.
  // Directly above a boundary particle (χ = 1, its neighbours χ = 0), same mass: ω = √(½ (2/3) β)/y, and
  // the bound is dt = 0.1/ω. Then a particle approaching at half the sound speed moves less than its
  // distance to the wall in one step (0.5 c0 dt = 0.05 c0 y/√(β/3) = 0.61 y, as β = 0.02 c0²).
  const auto box = geometry::Container::box(2.0, 1.0, {0.3, -0.2}, 30.0);
  test::WallForceProbe probe("monaghan_2005", nullptr, box);
  const auto& ph = probe.physics();
  const std::size_t b = probe.middle_marker();
  const auto n = probe.normal(b), xb = probe.position(b);
  const double beta = 0.02 * ph.eos.c0 * ph.eos.c0;
  for (double y_dx : {0.5, 0.1, 1e-2, 1e-4}) {
    const double y = y_dx * ph.dx;
    const double dt = probe.max_time_step(xb + n * y);
    EXPECT_NEAR(dt, 0.1 * y / std::sqrt(beta / 3.0), 1e-9 * dt) << y_dx;
    EXPECT_LT(0.5 * ph.eos.c0 * dt, y) << y_dx;
  }
  // Out of reach of every boundary particle: no bound.
  EXPECT_TRUE(std::isinf(probe.max_time_step(xb + n * (2.5 * ph.h))));
}

TEST(PluginMonaghan2005, AReentrantCornerPushesLikeTheWallTheParticleFacesNotAlongItsBisector) {
  // A step into the fluid (the notch): its top corners are re-entrant (270° through the fluid). The
  // corner particle's bisector tangent line runs through the fluid; measured from it, y → 0 and
  // Γ ∝ 1/y is singular there. The wall a particle beside the step faces is the step's side, so the
  // force must be the flat-wall one: ½ Γ(y) along the side's normal, the hats of the corner and its
  // neighbour summing to 1. In the fan above the corner the corner point is the nearest wall point.
  const auto notch =
      geometry::Container::polygon({{-0.6, 0.0}, {-0.1, 0.0}, {-0.1, 0.2}, {0.1, 0.2}, {0.1, 0.0}, {0.6, 0.0}, {0.6, 1.0}, {-0.6, 1.0}});
  test::WallForceProbe probe("monaghan_2005", nullptr, notch);
  const auto& ph = probe.physics();
  const double beta = 0.02 * ph.eos.c0 * ph.eos.c0, dx = ph.dx;
  const geometry::Point2 corner{0.1, 0.2}, side_normal{1.0, 0.0};
  // The lattice site dx/2 beside the side and dx/2 below the top lies on the bisector tangent line;
  // just above it (1e-6 dx) the bisector reading gives y ~ 1e-6 dx.
  for (double lift : {0.0, 1e-6, 0.25}) {
    const geometry::Point2 p = corner + geometry::Point2{0.5 * dx, -(0.5 - lift) * dx};
    ASSERT_TRUE(notch->inside(p));
    const auto a = probe.acceleration(p);
    const double y = 0.5 * dx;
    EXPECT_NEAR(a.norm(), 0.5 * beta / y * Monaghan2005::F(y / ph.h), 1e-9 * a.norm()) << lift;
    EXPECT_LT(test::sin_angle(a, side_normal), 1e-9) << lift;
    EXPECT_GT(a.x, 0.0) << lift;
  }
  // The fan: radial from the corner, ½ Γ(|r|).
  const geometry::Point2 r{0.3 * dx, 0.4 * dx};
  const auto a = probe.acceleration(corner + r);
  EXPECT_NEAR(a.norm(), 0.5 * beta / r.norm() * Monaghan2005::F(r.norm() / ph.h), 1e-9 * a.norm());
  EXPECT_LT(test::sin_angle(a, r), 1e-9);
  // Inside the step (behind both of its walls): nothing.
  const auto in_step = probe.acceleration(corner + geometry::Point2{-0.2 * dx, -0.3 * dx});
  EXPECT_EQ(in_step.x, 0.0);
  EXPECT_EQ(in_step.y, 0.0);
}
