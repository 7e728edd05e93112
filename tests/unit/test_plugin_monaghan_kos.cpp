// monaghan_kos (Monaghan & Kos 1999, SPHysics form): P profiles, R, ε, direction on a rotated wall.
#include <gtest/gtest.h>

#include <cmath>

#include "monaghan_kos/monaghan_kos.hpp"
#include "wall_force_fixture.hpp"

using namespace wallbench;
using plugins::MonaghanKos;
using Profile = plugins::MonaghanKos::Profile;

TEST(PluginMonaghanKos, PiProfileSumsToOneBetweenNeighboursThePublishedTwoPiDoesNot) {
  const double db = 0.02;
  for (double s = 0.0; s <= 1.0; s += 0.05) {
    // [DERIVED] P(ξ) + P(Δb − ξ) = 1 for the SPHysics π form.
    EXPECT_NEAR(MonaghanKos::profile(Profile::sphysics_pi, s * db, db) + MonaghanKos::profile(Profile::sphysics_pi, (s - 1.0) * db, db),
                1.0, 1e-14)
        << s;
    // Published 2π form (support Δb/2): the sum is ½[1 + cos(2πξ/Δb)].
    const double sum2 =
        MonaghanKos::profile(Profile::published_2pi, s * db, db) + MonaghanKos::profile(Profile::published_2pi, (s - 1.0) * db, db);
    const double a = std::min(s, 1.0 - s);
    EXPECT_NEAR(sum2, 0.5 * (1.0 + std::cos(2.0 * M_PI * a)), 1e-14) << s;
  }
  EXPECT_NEAR(MonaghanKos::profile(Profile::published_2pi, 0.5 * db, db), 0.0, 1e-15);  // the hole midway
  EXPECT_DOUBLE_EQ(MonaghanKos::profile(Profile::published_2pi, 0.0, db), 1.0);
}

TEST(PluginMonaghanKos, NormalProfileOnlyInFrontOfTheWallAndWithinTwoH) {
  const double h = 0.026, A = 100.0;
  EXPECT_EQ(MonaghanKos::normal_profile(0.0, h, A), 0.0);
  EXPECT_EQ(MonaghanKos::normal_profile(-0.001, h, A), 0.0);
  EXPECT_EQ(MonaghanKos::normal_profile(2.0 * h, h, A), 0.0);
  const double psi = 0.5 * h, q = psi / (2 * h);
  EXPECT_DOUBLE_EQ(MonaghanKos::normal_profile(psi, h, A), A * (1 - q) / std::sqrt(q));
}

TEST(PluginMonaghanKos, DepthAndVelocityCorrectionsAsInTheGuide) {
  EXPECT_DOUBLE_EQ(MonaghanKos::eps_depth(0.5, 2.0, 0.02), 0.02);   // above h0
  EXPECT_DOUBLE_EQ(MonaghanKos::eps_depth(-1.0, 2.0, 0.02), 0.52);  // |z/h0| + 0.02
  EXPECT_DOUBLE_EQ(MonaghanKos::eps_depth(-2.5, 2.0, 0.02), 1.0);   // below the bed
  // A tank bottom at exactly z = −h0 gets the published 1 + eps_min, and so does one that round-off
  // (a turned tank's elevations) puts a few 10⁻¹⁶ m off it, on either side of the jump.
  EXPECT_DOUBLE_EQ(MonaghanKos::eps_depth(-2.0, 2.0, 0.02), 1.02);
  EXPECT_DOUBLE_EQ(MonaghanKos::eps_depth(-2.0 * (1 + 4e-16), 2.0, 0.02), 1.02);
  EXPECT_DOUBLE_EQ(MonaghanKos::eps_depth(-2.0 * (1 - 4e-16), 2.0, 0.02), 1.02);
  EXPECT_DOUBLE_EQ(MonaghanKos::eps_velocity(1.0, 40.0, 20.0), 0.0);   // separating
  EXPECT_DOUBLE_EQ(MonaghanKos::eps_velocity(-1.0, 40.0, 20.0), 0.5);  // 20|u⊥|/c0
  EXPECT_DOUBLE_EQ(MonaghanKos::eps_velocity(-3.0, 40.0, 20.0), 1.0);  // capped
}

TEST(PluginMonaghanKos, PushesAlongTheInwardNormalOfARotatedWall) {
  const auto box = geometry::Container::box(2.0, 1.0, {0.3, -0.2}, 30.0);
  // h_swl tiny: every boundary particle is above the still-water level, ε(z) = 0.02 everywhere.
  for (const char* profile : {"published_2pi", "sphysics_pi"}) {
    test::WallForceProbe probe("monaghan_kos", {{"p_profile", profile}, {"h_swl", 1e-9}}, box);
    const auto& ph = probe.physics();
    const std::size_t b = probe.middle_marker();
    const auto n = probe.normal(b), t = probe.tangent(b), xb = probe.position(b);
    EXPECT_NEAR(box->signed_distance(xb), 0.0, 1e-9);
    const double psi = 0.5 * ph.dx, q = psi / (2 * ph.h);
    const double A = 0.01 * ph.eos.c0 * ph.eos.c0 / ph.h;
    const auto a0 = probe.acceleration(xb + n * psi);
    EXPECT_GT(a0.dot(n), 0.0) << profile;
    EXPECT_LT(test::sin_angle(a0, n), 1e-12) << profile;
    EXPECT_NEAR(a0.norm(), A * (1 - q) / std::sqrt(q) * 0.02, 1e-9 * a0.norm()) << profile;
    // Approaching the wall raises ε by 20|u⊥|/c0.
    const auto a_in = probe.acceleration(xb + n * psi, n * (-0.05 * ph.eos.c0));
    EXPECT_NEAR(a_in.norm(), a0.norm() * (0.02 + 1.0) / 0.02, 1e-9 * a_in.norm()) << profile;
    // Behind the wall line: no force (as published).
    const auto behind = probe.acceleration(xb - n * (0.1 * ph.dx));
    EXPECT_EQ(behind.norm(), 0.0) << profile;
    // Along the wall: constant for the π form, a hole midway for the published 2π form.
    const auto mid = probe.acceleration(xb + n * psi + t * (0.5 * ph.dx));
    if (std::string(profile) == "sphysics_pi") {
      EXPECT_NEAR(mid.norm(), a0.norm(), 1e-9 * a0.norm());
      EXPECT_LT(test::sin_angle(mid, n), 1e-12);
    } else {
      EXPECT_LT(mid.norm(), 1e-9 * a0.norm());
    }
  }
}

TEST(PluginMonaghanKos, StillWaterLevelDefaultsToTheFallHeight) {
  const auto box = geometry::Container::box(4.0, 4.0);
  test::WallForceProbe probe("monaghan_kos", nullptr, box);
  const auto s = probe.treatment().run_summary();
  EXPECT_DOUBLE_EQ(s.at("h_swl_used").get<double>(), probe.physics().max_fall_height);
  EXPECT_EQ(s.at("p_profile").get<std::string>(), "sphysics_pi");
}

TEST(PluginMonaghanKos, WallFrictionOpposesTheSlidingVelocity) {
  const auto box = geometry::Container::box(2.0, 1.0, {0.0, 0.0}, 30.0);
  test::WallForceProbe off("monaghan_kos", {{"p_profile", "sphysics_pi"}}, box);
  test::WallForceProbe on("monaghan_kos", {{"p_profile", "sphysics_pi"}, {"visc_wall", 1e-3}}, box);
  const std::size_t b = on.middle_marker();
  const auto n = on.normal(b), t = on.tangent(b), xb = on.position(b);
  const auto p = xb + n * (0.5 * on.physics().dx);
  const auto v = t * 1.0;
  const auto friction = on.acceleration(p, v) - off.acceleration(p, v);
  EXPECT_LT(friction.dot(t), 0.0);
  EXPECT_LT(test::sin_angle(friction, t), 1e-12);
}
