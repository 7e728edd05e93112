// lennard_jones (Monaghan 1994): the law, its placement, its direction on a rotated wall, its time-step bound.
#include <gtest/gtest.h>

#include <cmath>

#include "lennard_jones/lennard_jones.hpp"
#include "wall_force_fixture.hpp"

using namespace wallbench;
using plugins::LennardJones;

TEST(PluginLennardJones, ZeroAtTheCutOffRepulsiveBelowNothingBeyond) {
  const double r0 = 0.02, D = 49.05, p1 = 12, p2 = 4;
  EXPECT_DOUBLE_EQ(LennardJones::factor(r0, r0, D, p1, p2), 0.0);    // bracket vanishes at r0
  EXPECT_EQ(LennardJones::factor(1.0001 * r0, r0, D, p1, p2), 0.0);  // cut off beyond r0
  EXPECT_EQ(LennardJones::factor(0.0, r0, D, p1, p2), 0.0);          // no direction: no force
  for (double s : {0.3, 0.5, 0.8, 0.95, 0.999}) EXPECT_GT(LennardJones::factor(s * r0, r0, D, p1, p2), 0.0) << s;
  // Continuity at the cut-off: the force tends to 0 as r -> r0 from below.
  EXPECT_LT(LennardJones::factor((1 - 1e-9) * r0, r0, D, p1, p2) * r0, 1e-6 * D / r0);
  // Monotone: the closer, the stronger.
  EXPECT_GT(LennardJones::factor(0.5 * r0, r0, D, p1, p2), LennardJones::factor(0.6 * r0, r0, D, p1, p2));
}

TEST(PluginLennardJones, DividesByRSquaredNotTheSlashRrTimesRrBug) {
  // |f| = D[(r0/r)^12 − (r0/r)^4] / r at r = r0/2 — the `/rr*rr` precedence bug would give ×r instead.
  const double r0 = 0.02, D = 49.05, r = 0.5 * r0;
  const double magnitude = LennardJones::factor(r, r0, D, 12, 4) * r;
  EXPECT_NEAR(magnitude, D * (4096.0 - 16.0) / r, 1e-9 * magnitude);
}

TEST(PluginLennardJones, StiffnessIsTheDerivativeOfTheForce) {
  const double r0 = 0.02, D = 49.05;
  for (double s : {0.5, 0.8, 0.99}) {
    const double r = s * r0, e = 1e-7 * r0;
    const double dg = (LennardJones::factor(r + e, r0, D, 12, 4) * (r + e) - LennardJones::factor(r - e, r0, D, 12, 4) * (r - e)) / (2 * e);
    EXPECT_NEAR(LennardJones::stiffness(r, r0, D, 12, 4), std::abs(dg), 1e-5 * std::abs(dg)) << s;
  }
}

TEST(PluginLennardJones, PushesAlongTheInwardNormalOfARotatedWallAndIsZeroAtRest) {
  const auto box = geometry::Container::box(2.0, 1.0, {0.3, -0.2}, 30.0);
  test::WallForceProbe probe("lennard_jones", nullptr, box);
  const auto& ph = probe.physics();
  const std::size_t b = probe.middle_marker();
  const auto n = probe.normal(b), t = probe.tangent(b), xb = probe.position(b);
  // The marker line is 0.5 dx behind the wall: the marker is 0.5 dx outside the container.
  EXPECT_NEAR(box->signed_distance(xb), -0.5 * ph.dx, 1e-9);
  // A particle at rest position (dx/2 inside the wall, above the marker) is at r0: no force.
  const auto a_rest = probe.acceleration(xb + n * ph.dx);
  EXPECT_LT(a_rest.norm(), 1e-9);
  // Closer: repulsive, along n (only this marker within r0), with the magnitude of the law, D = 5 g H.
  const double r = 0.8 * ph.dx;
  const auto a = probe.acceleration(xb + n * r);
  EXPECT_GT(a.dot(n), 0.0);
  EXPECT_LT(test::sin_angle(a, n), 1e-9);
  const double D = 5.0 * 9.81 * ph.max_fall_height;
  EXPECT_NEAR(a.norm(), D * (std::pow(1.25, 12) - std::pow(1.25, 4)) / r, 1e-9 * a.norm());
  // Between two markers the force is central from both: the tangential parts cancel.
  const auto a_mid = probe.acceleration(xb + n * (0.6 * ph.dx) + t * (0.5 * ph.dx));
  EXPECT_GT(a_mid.dot(n), 0.0);
  EXPECT_LT(std::abs(a_mid.dot(t)), 1e-9 * a_mid.norm());
}

TEST(PluginLennardJones, TimeStepBoundTightensAsAParticleIsPressedIn) {
  const auto box = geometry::Container::box(2.0, 1.0);
  test::WallForceProbe probe("lennard_jones", nullptr, box);
  const auto& ph = probe.physics();
  ASSERT_TRUE(probe.treatment().stages() & kStageTimeStep);
  const std::size_t b = probe.middle_marker();
  const auto n = probe.normal(b), xb = probe.position(b);
  EXPECT_TRUE(std::isinf(probe.max_time_step(xb + n * (1.5 * ph.dx))));  // out of range
  const double dt_near = probe.max_time_step(xb + n * (0.99 * ph.dx));
  const double dt_close = probe.max_time_step(xb + n * (0.7 * ph.dx));
  EXPECT_LT(dt_close, dt_near);
  // dt = 0.1/ω with ω² = k(r) of the one marker in range.
  const double D = 5.0 * 9.81 * ph.max_fall_height;
  EXPECT_NEAR(dt_close, 0.1 / std::sqrt(LennardJones::stiffness(0.7 * ph.dx, ph.dx, D, 12, 4)), 1e-9 * dt_close);
}

TEST(PluginLennardJones, RejectsExponentsThatAreNotRepulsive) {
  auto plugin = PluginHost::load(std::filesystem::path(WALLBENCH_PLUGIN_DIR) / "libwallbench_lennard_jones.so");
  EXPECT_THROW(plugin->create(ParameterSet::resolve(plugin->info().parameters, {{"p1", 4}, {"p2", 12}}, "test")), InputError);
}
