// The plugin-conformance harness (tests/conformance/README.md): every wall-treatment plugin
// the host finds — the bundled folder and every folder on WALLBENCH_PLUGIN_PATH — goes through the
// same checks, one TEST_P per check, instantiated over the discovered plugin names (test name =
// plugin name), so a new plugin is tested the moment its library exists. Checks 1, 2, 3 and 5
// are the ones `wallbench check-plugin` runs on any library (driver/src/conformance.cpp, run
// here through expect_check); 4, 6 and 7 need the core in-process.
//
//   1. Info       loads; name/version/API version/summary/reference; every parameter has a unit and a
//                 description; an unknown parameter is rejected naming the known ones; defaults create.
//   2. Hydrostatic  1 m of water in a 2 m tank for 3 s (experiments/hydrostatic.json, dx = 0.05,
//                 settled first): no fluid particle ever outside or crossing; the pressure field
//                 (interior fit, wall load, near-wall row), spurious speed, residual within bounds.
//   3. Impact     one particle, a 4×4 blob, and one particle into a corner, thrown at 2√(gH) (H = 1 m:
//                 6.264 m/s), gravity on: escaped particles against the plugin's recorded figure
//                 (0 for treatments that promise non-penetration).
//   4. Symmetry   a centred column collapsing in the 2nP well (n = 36, α = β = 1): horizontal momentum
//                 and mirror asymmetry of the particle cloud.
//   5. Energy     energy-ledger residual over a short dam break (dx = 0.05, 0.6 s), settled first:
//                 early wall work, start-up rise, escapes and crossings against their bounds.
//   6. Checkpoint a checkpoint taken mid-run and resumed into a fresh treatment object reproduces the
//                 uninterrupted run (positions, velocities, densities by particle id, ≤ 1e-12 relative).
//   7. Rotated    the single-particle side and corner impacts in the box rotated by 30° (start,
//                 velocity, gravity rotated alike) follow the unrotated trajectory: no plugin may
//                 assume x/y-aligned walls.
//
// Bounds: tests/conformance/bounds.json, per plugin with the measured value, date and command; a
// plugin without an entry gets "default" (strict physical bounds). See tests/conformance/README.md.
// Set WALLBENCH_CONFORMANCE_RECORD=<file> to append every measured figure as a JSON line.
#include <gtest/gtest.h>
#include <omp.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include "harness.hpp"
#include "test_support.hpp"
#include "wallbench/host/plugin_host.hpp"
#include "wallbench/scenario.hpp"
#include "wallbench/simulation.hpp"

using namespace wallbench;
using namespace wallbench::conformance;
using wallbench::driver::conformance::corner_angle;
using wallbench::driver::conformance::impact_scenario;
using wallbench::driver::conformance::kImpactSpeed;
namespace fs = std::filesystem;
using nlohmann::json;

namespace {

constexpr double kG = 9.81;

// ---- the suite ---------------------------------------------------------------------------------

class Conformance : public ::testing::TestWithParam<std::string> {
 protected:
  std::string name() const { return GetParam(); }
};

// 1. ----------------------------------------------------------------------------------------------
// Loading, info, parameters, stages, the CLI listing (driver/src/conformance.cpp check_info).
TEST_P(Conformance, Info) { expect_check(name(), "info"); }

// 2. ----------------------------------------------------------------------------------------------
// The tank at rest, and the three impacts (driver/src/conformance.cpp: check_hydrostatic,
// check_impact; what they run and assert: tests/conformance/README.md).
TEST_P(Conformance, Hydrostatic) { expect_check(name(), "hydrostatic"); }
TEST_P(Conformance, ImpactSingleParticle) { expect_check(name(), "impact_single"); }
TEST_P(Conformance, ImpactBlob) { expect_check(name(), "impact_blob"); }
TEST_P(Conformance, ImpactCorner) { expect_check(name(), "impact_corner"); }

// 4. ----------------------------------------------------------------------------------------------
// A 0.5 m × 1 m column centred in the 2nP well (n = 36, α = β = 1, scale 1 m: 2.0 m wide at 1 m,
// an almost-box with rounded corners), 1.0 s: collapse, both surges hit the steep walls and run up.
// In-process, so that the final cloud is exact (VTK frames are written with 12 digits).
TEST_P(Conformance, Symmetry) {
  Workdir wd(name() + "_symmetry");
  const double dx = 0.05;
  const json sj = {{"name", "catenary_center_collapse_conformance"},
                   {"description", "conformance: centred column collapse in the 2nP well, n = 36, alpha = beta = 1"},
                   {"container",
                    {{"type", "catenary_well"},
                     {"alpha", 1.0},
                     {"beta", 1.0},
                     {"n", 36},
                     {"scale", 1.0},
                     {"truncation_height", 2.0},
                     {"center_x", 0.0},
                     {"bottom_y", 0.0}}},
                   {"fluid", {{{"min", {-0.25, 0.0}}, {"max", {0.25, 1.0}}}}},
                   {"resolution", {{"dx", dx}, {"h_over_dx", 1.3}}},
                   {"physics", {{"rho0", 1000.0}, {"gravity", {0.0, -kG}}, {"kernel", "wendland_c2"}, {"alpha", 0.1}, {"beta", 0.0}}},
                   {"time", {{"end", 1.0}, {"cfl", 0.25}}},
                   {"boundary", {{"name", name()}}},
                   {"symmetric", true}};
  const auto file = test::write_json(wd.path() / "symmetry.json", sj);
  const std::string cmd =
      "in-process Simulation, <symmetry scenario of tests/conformance/test_conformance.cpp>, boundary " + name() + ", 1 thread";
  omp_set_num_threads(1);
  const Scenario s = load_scenario(file, {});
  Simulation sim(s, create_default(name(), s));
  sim.initialise();

  // Mirror partners by id from the initial lattice (x → −x about the well axis x = 0).
  const auto& f0 = sim.fluid();
  const std::size_t n = f0.size();
  std::map<std::int64_t, std::pair<double, double>> start;
  for (std::size_t i = 0; i < n; ++i) start[f0.id[i]] = {f0.x[i], f0.y[i]};
  std::map<std::int64_t, std::int64_t> partner;
  for (const auto& [id, pos] : start) {
    double best = INFINITY;
    std::int64_t who = -1;
    for (const auto& [jd, q] : start) {
      const double d = std::hypot(q.first + pos.first, q.second - pos.second);
      if (d < best) {
        best = d;
        who = jd;
      }
    }
    ASSERT_LT(best, 1e-9 * dx) << "the initial lattice is not mirror-symmetric";
    partner[id] = who;
  }

  // The wall particles' own asymmetry (markers or particles that join the sums): the sampling of
  // the curve, not the flow; bounded so that a change of the sampling shows.
  {
    const auto& w = sim.wall();
    double w2 = 0.0;
    for (std::size_t i = 0; i < w.size(); ++i) {
      double best = INFINITY;
      for (std::size_t j = 0; j < w.size(); ++j) best = std::min(best, std::hypot(-w.x[j] - w.x[i], w.y[j] - w.y[i]));
      w2 += best * best;
    }
    if (w.size() > 0) check_bound(name(), "symmetry_wall_particles_rms_over_dx", std::sqrt(w2 / w.size()) / dx, cmd);
  }

  // Cloud symmetry: each particle's distance to the nearest mirrored particle (blind to swaps).
  // Pair symmetry: each particle against the mirror image of its initial partner (strict).
  struct Asymmetry {
    double cloud_rms, cloud_max, pair_rms;
  };
  auto asymmetry = [&]() {
    const auto& f = sim.fluid();
    std::map<std::int64_t, std::size_t> index;
    for (std::size_t i = 0; i < n; ++i) index[f.id[i]] = i;
    double cloud2 = 0.0, pair2 = 0.0, cloud_max = 0.0;
    for (std::size_t i = 0; i < n; ++i) {
      double best = INFINITY;
      for (std::size_t j = 0; j < n; ++j) best = std::min(best, std::hypot(-f.x[j] - f.x[i], f.y[j] - f.y[i]));
      cloud2 += best * best;
      cloud_max = std::max(cloud_max, best);
      const std::size_t j = index.at(partner.at(f.id[i]));
      pair2 += std::pow(-f.x[j] - f.x[i], 2) + std::pow(f.y[j] - f.y[i], 2);
    }
    return Asymmetry{std::sqrt(cloud2 / n) / dx, cloud_max / dx, std::sqrt(pair2 / n) / dx};
  };

  double mass = 0.0;
  for (double m : f0.mass) mass += m;
  const double p_scale = mass * std::sqrt(kG * s.physics.max_fall_height);  // as summary.json's momentum_scale
  double px_max = 0.0;
  bool early_done = false;
  const double t_early = 0.2;  // the fronts have not reached the side walls yet (only the bottom)
  while (sim.time() < s.time.end * (1.0 - 1e-12)) {
    ASSERT_TRUE(sim.advance()) << "diverged at t = " << sim.time();
    double px, py, ang;
    sim.momentum(px, py, ang);
    px_max = std::max(px_max, std::abs(px));
    if (!early_done && sim.time() >= t_early) {
      early_done = true;
      check_bound(name(), "symmetry_pair_rms_over_dx_at_0_2s", asymmetry().pair_rms, cmd);
    }
  }
  const Asymmetry a = asymmetry();
  const double cloud_rms = a.cloud_rms, pair_rms = a.pair_rms;
  check_bound(name(), "symmetry_escaped_total", static_cast<double>(sim.penetration().escaped_total), cmd);
  check_bound(name(), "symmetry_cloud_max_over_dx", a.cloud_max, cmd);
  check_bound(name(), "symmetry_momentum_x_abs_max_rel", px_max / p_scale, cmd);
  check_bound(name(), "symmetry_cloud_rms_over_dx", cloud_rms, cmd);
  check_bound(name(), "symmetry_pair_rms_over_dx", pair_rms, cmd);
}

// 5. ----------------------------------------------------------------------------------------------
// The dam break's energy ledger and fair start (driver/src/conformance.cpp check_energy_ledger).
TEST_P(Conformance, EnergyLedger) { expect_check(name(), "energy_ledger"); }

// The first sloshing mode's period and the ledger at alpha = 0.02 (check_standing_wave).
TEST_P(Conformance, StandingWave) { expect_check(name(), "standing_wave"); }

// Moving walls (driver/src/conformance.cpp, docs/metrics.md "Wall loads"): the tank carried at
// 1 m/s against the tank at rest; under constant acceleration; oscillated below resonance; a full
// circular tank turning with its water. Sealed within the recorded bounds with a closed ledger,
// or refused up front.
TEST_P(Conformance, TranslatingTank) { expect_check(name(), "translating_tank"); }
TEST_P(Conformance, AcceleratingTank) { expect_check(name(), "accelerating_tank"); }
TEST_P(Conformance, OscillatingTank) { expect_check(name(), "oscillating_tank"); }
TEST_P(Conformance, RotatingTank) { expect_check(name(), "rotating_tank"); }
TEST_P(Conformance, PistonStroke) { expect_check(name(), "piston_stroke"); }

// 6. ----------------------------------------------------------------------------------------------
// The dam break (dx = 0.05) to 0.4 s, checkpointed at the first step past 0.2 s (the CLI's rule for
// time.checkpoint_at). The checkpoint goes through JSON text (as checkpoint.json does) into a fresh
// Simulation with a fresh treatment object: anything the plugin keeps outside save_state() is lost
// there and shows up as a difference. One thread: the run is deterministic.
TEST_P(Conformance, CheckpointResume) {
  omp_set_num_threads(1);
  const auto file = fs::path(test::source_dir()) / "experiments" / "dam_break.json";
  const Scenario s = load_scenario(file, {"resolution.dx=0.05", "time.end=0.4"}, name());
  const double t_cp = 0.2;
  std::string cp_text;
  Simulation a(s, create_default(name(), s));
  a.initialise();
  while (a.time() < s.time.end * (1.0 - 1e-12)) {
    ASSERT_TRUE(a.advance()) << "diverged at t = " << a.time();
    if (cp_text.empty() && a.time() >= t_cp) cp_text = a.checkpoint().dump();
  }
  ASSERT_FALSE(cp_text.empty());
  Simulation b(s, create_default(name(), s));
  b.initialise();
  b.restore(json::parse(cp_text));
  while (b.time() < s.time.end * (1.0 - 1e-12)) ASSERT_TRUE(b.advance()) << "resumed run diverged at t = " << b.time();

  EXPECT_EQ(a.steps(), b.steps());
  EXPECT_EQ(a.time(), b.time());
  const auto &fa = a.fluid(), &fb = b.fluid();
  ASSERT_EQ(fa.size(), fb.size());
  std::map<std::int64_t, std::size_t> ib;
  for (std::size_t i = 0; i < fb.size(); ++i) ib[fb.id[i]] = i;
  double worst = 0.0;  // relative to the scale of each field
  const double L = 4.0, V = std::sqrt(2.0 * kG * 2.0), R = s.physics.eos.rho0;
  for (std::size_t i = 0; i < fa.size(); ++i) {
    const std::size_t j = ib.at(fa.id[i]);
    worst = std::max({worst, std::abs(fa.x[i] - fb.x[j]) / L, std::abs(fa.y[i] - fb.y[j]) / L, std::abs(fa.vx[i] - fb.vx[j]) / V,
                      std::abs(fa.vy[i] - fb.vy[j]) / V, std::abs(fa.rho[i] - fb.rho[j]) / R});
  }
  const auto &wa = a.wall(), &wb = b.wall();
  EXPECT_EQ(wa.size(), wb.size());
  if (wa.size() == wb.size())
    for (std::size_t i = 0; i < wa.size(); ++i)
      worst = std::max({worst, std::abs(wa.x[i] - wb.x[i]) / L, std::abs(wa.y[i] - wb.y[i]) / L, std::abs(wa.rho[i] - wb.rho[i]) / R});
  const std::string cmd = "in-process dam_break dx=0.05 to 0.4 s, checkpoint at 0.2 s, 1 thread";
  record(name(), "checkpoint_max_rel_difference", worst, cmd);
  EXPECT_LE(worst, 1e-12) << name() << ": the resumed run differs from the uninterrupted one (state not in save_state()?)";
  EXPECT_EQ(a.penetration().escaped_total, b.penetration().escaped_total);
  EXPECT_NEAR(a.ledger().wall_work_force, b.ledger().wall_work_force, 1e-12 * std::max(1.0, std::abs(a.ledger().e0)));
  EXPECT_NEAR(a.ledger().wall_work_constraint, b.ledger().wall_work_constraint, 1e-12 * std::max(1.0, std::abs(a.ledger().e0)));
  EXPECT_EQ(a.penetration().crossings, b.penetration().crossings);
  EXPECT_NEAR(a.ledger().dissipated, b.ledger().dissipated, 1e-12 * std::max(1.0, std::abs(a.ledger().e0)));
  // The plugin's summary figures too (running maxima, counters): state it must save as well.
  EXPECT_EQ(a.boundary().run_summary(), b.boundary().run_summary()) << name() << ": run_summary() after resuming differs";
}

// 7. ----------------------------------------------------------------------------------------------
// No axis-aligned assumption: the single-particle impacts (side wall, corner) run in the impact box
// and in the same box rotated by 30° about its origin, with the start, the velocity and gravity
// rotated alike. A treatment that uses only geometry/'s normals, distances and samples gives the same
// trajectory in box coordinates up to round-off; one that assumes x/y-aligned walls (or samples a
// rotated wall differently) moves the particle by a sizeable fraction of dx or lets it out.
// The two runs advance in lockstep; the largest distance between the unrotated run and the rotated
// run mapped back is asserted.
TEST_P(Conformance, RotatedContainer) {
  const double dx = 0.05, deg = 30.0, c = std::cos(deg * M_PI / 180.0), sn = std::sin(deg * M_PI / 180.0);
  const double corner = corner_angle(1.0 + 0.5 * dx, 1.0 - 0.5 * dx, kImpactSpeed);
  struct Launch {
    const char* label;
    double vx, vy;
  };
  const Launch launches[] = {{"side", kImpactSpeed, 0.0}, {"corner", kImpactSpeed * std::cos(corner), -kImpactSpeed * std::sin(corner)}};
  omp_set_num_threads(1);
  Workdir wd(name() + "_rotated");
  double worst = 0.0;
  for (const auto& l : launches) {
    auto scenario = [&](double cs, double sns, const std::string& file) {
      auto R = [&](double x, double y) { return std::pair<double, double>{cs * x - sns * y, sns * x + cs * y}; };
      const auto [px, py] = R(1.0 + 0.5 * dx, 1.0 - 0.5 * dx);
      const auto [vx, vy] = R(l.vx, l.vy);
      const auto [gx, gy] = R(0.0, -kG);
      // The fall height H (hence c0 and, e.g., Lennard-Jones' D = 5gH) comes from the fluid block's
      // corners, and a world-aligned block is not rotation-invariant: its upper edge is trimmed so that
      // the highest corner along −g lies dx/2 above the particle in both runs (one particle either way).
      const double upper = 0.5 * dx * (1.0 - sns) / cs;
      json j = impact_scenario(std::string("rotated_") + l.label, px - 0.5 * dx, py - 0.5 * dx, px + upper, py + upper, vx, vy);
      j["container"]["rotation_deg"] = std::atan2(sns, cs) * 180.0 / M_PI;
      j["physics"]["gravity"] = {gx, gy};
      j["boundary"]["name"] = name();
      return load_scenario(test::write_json(wd.path() / file, j), {});
    };
    const Scenario s0 = scenario(1.0, 0.0, std::string(l.label) + "_0.json");
    const Scenario s1 = scenario(c, sn, std::string(l.label) + "_30.json");
    Simulation a(s0, create_default(name(), s0)), b(s1, create_default(name(), s1));
    a.initialise();
    b.initialise();
    ASSERT_EQ(a.fluid().size(), 1u);
    ASSERT_EQ(b.fluid().size(), 1u);
    while (a.time() < s0.time.end * (1.0 - 1e-12)) {
      ASSERT_TRUE(a.advance()) << "diverged at t = " << a.time();
      ASSERT_TRUE(b.advance()) << "rotated run diverged at t = " << b.time();
      const double bx = c * b.fluid().x[0] + sn * b.fluid().y[0], by = -sn * b.fluid().x[0] + c * b.fluid().y[0];
      worst = std::max(worst, std::hypot(bx - a.fluid().x[0], by - a.fluid().y[0]) / dx);
    }
    EXPECT_EQ(a.penetration().escaped_total, b.penetration().escaped_total) << l.label;
  }
  const std::string cmd =
      "in-process Simulation, <impact_single and impact_corner in the impact box and rotated by 30 deg>, boundary " + name() + ", 1 thread";
  check_bound(name(), "rotated_max_deviation_over_dx", worst, cmd);
}

// A correction never hides a crossing: one particle thrown at 30 m/s at the right wall of the impact
// box under ghost_tangent (its run-away return on) gets through the images within a step or two
// (W′(0) = 0: the image barrier of an isolated particle is finite) and is returned. The table must
// read escaped = 0 and crossings ≥ 1, with the returns booked as constraint work.
TEST(ConformanceCrossings, AReturnedParticleIsACrossingNotAnEscape) {
  Workdir wd("crossing_returned");
  json sj = impact_scenario("crossing_returned", 1.0, 1.0 - 0.05, 1.05, 1.0, 30.0, 0.0);
  sj["time"]["end"] = 0.1;
  const auto file = test::write_json(wd.path() / "crossing.json", sj);
  const auto r = run_cli("ghost_tangent", file, wd.path() / "out", {"boundary.params.run_away=\"reflect\""});
  ASSERT_EQ(r.result.exit_code, 0) << r.command << "\n" << r.result.output;
  EXPECT_EQ(number_at(r.summary, "/penetration/escaped_total"_json_pointer), 0);
  EXPECT_GE(number_at(r.summary, "/penetration/crossings"_json_pointer), 1);
  EXPECT_GE(number_at(r.summary, "/penetration/crossed_particles"_json_pointer), 1);
  EXPECT_GT(number_at(r.summary, "/penetration/max_depth_over_dx"_json_pointer), 0.0);
  EXPECT_GE(number_at(r.summary, "/boundary_summary/run_away_reflections"_json_pointer), 1);
  // The same throw without the return: the particle stays out, and crossings count every step it is.
  const auto open = run_cli("ghost_tangent", file, wd.path() / "open", {"boundary.params.run_away=\"none\""});
  ASSERT_EQ(open.result.exit_code, 0) << open.command << "\n" << open.result.output;
  EXPECT_EQ(number_at(open.summary, "/penetration/escaped_total"_json_pointer), 1);
  EXPECT_GE(number_at(open.summary, "/penetration/crossings"_json_pointer), number_at(r.summary, "/penetration/crossings"_json_pointer));
}

std::string test_name(const ::testing::TestParamInfo<std::string>& info) {
  std::string s = info.param;
  for (char& c : s)
    if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
  return s;
}

}  // namespace

// ctest runs each plugin × check as `--gtest_filter=Plugins/Conformance.<Check>/<plugin>`. If that
// plugin is not found when the process starts (its library missing, being re-linked, or failing to
// load), the filter matches nothing and GoogleTest would report success: make that a failure.
class NothingRanIsAFailure : public ::testing::EmptyTestEventListener {
  void OnTestIterationEnd(const ::testing::UnitTest& unit, int) override {
    if (unit.test_to_run_count() > 0) return;
    std::string msg = "no test matched (the plugin named in --gtest_filter was not discovered)";
    for (const auto& problem : host().problems()) msg += "\n  " + problem;
    ADD_FAILURE() << msg;
  }
};
const bool nothing_ran_listener = [] {
  ::testing::UnitTest::GetInstance()->listeners().Append(new NothingRanIsAFailure);
  return true;
}();

INSTANTIATE_TEST_SUITE_P(Plugins, Conformance, ::testing::ValuesIn(discovered_names()), test_name);
GTEST_ALLOW_UNINSTANTIATED_PARAMETERIZED_TEST(Conformance);

// Discovery itself: at least the bundled `dynamic`, and no library in a plugin folder that fails to
// load (a broken plugin would otherwise silently drop out of the suite).
TEST(ConformanceDiscovery, FindsPluginsAndNoBrokenLibraries) {
  EXPECT_FALSE(host().plugins().empty()) << "no plugin found in " << WALLBENCH_PLUGIN_DIR;
  EXPECT_NO_THROW(host().find("dynamic", "conformance harness"));
  for (const auto& problem : host().problems()) ADD_FAILURE() << problem;
  for (const auto& p : host().plugins())
    std::cout << "[conformance] found " << p->info().name << " " << p->info().version << " at " << p->path() << std::endl;
}

TEST(ConformanceDiscovery, BoundsFileIsReadable) {
  const json& b = bounds_file();
  ASSERT_TRUE(b.is_object() && b.contains("default")) << "tests/conformance/bounds.json is missing or has no \"default\" entry";
}
