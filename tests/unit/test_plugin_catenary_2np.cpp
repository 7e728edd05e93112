// catenary_2np: the dissertation's own wall (§5.1.5–5.1.6, eqs. 5.6–5.15).
//   - the arc-length refill recurrence (eq. 5.13): gap bound for n = 4 and n = 36, all three variants measured;
//   - the analytic Frenet normal (eqs. 5.14–5.15) against a finite-difference normal of the curve;
//   - the dissertation's worked example (n = 4, α = β = 1, ξ_1 = −1.049, f(ξ_1) = 1.28184);
//   - the Newton projection onto the curve is a true closest point, to round-off;
//   - the constraint returns a particle placed outside to strictly inside, normal velocity × (−e);
//   - on a box (and a rotated box) the plugin fits a 2nP well and says so (approximated_container).
// Tolerances: the gap bound 1.05Δ is the refill's target spacing Δ (eq. 5.13: gaps ≤ Δ) with 5 %
// allowed over it (the test prints the largest gap/Δ measured); the normal check's 1e-7 is the central-difference
// truncation error (h_fd² f'''/6 relative) at h_fd = 1e-6 m; "round-off" is a few ulps of the scale.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>

#include "catenary_2np/catenary_wall.hpp"
#include "test_support.hpp"
#include "wallbench/errors.hpp"
#include "wallbench/host/plugin_host.hpp"

using namespace wallbench;
using geometry::CatenaryWellShape;
using geometry::Container;
using geometry::Point2;
namespace cw = wallbench::plugins::catenary;

namespace {

CatenaryWellShape well(int n, double truncation = 1.0, double rotation_deg = 0.0) {
  CatenaryWellShape s;
  s.alpha = s.beta = 1.0;
  s.n = n;
  s.scale = 1.0;
  s.truncation_height = truncation;
  s.rotation_deg = rotation_deg;
  return s;
}

std::shared_ptr<BoundaryTreatment> make_plugin(const nlohmann::json& params, std::shared_ptr<LoadedPlugin>& keep) {
  keep = PluginHost::load(std::filesystem::path(WALLBENCH_PLUGIN_DIR) / "libwallbench_catenary_2np.so");
  return keep->create(ParameterSet::resolve(keep->info().parameters, params, "test"));
}

Physics physics(double dx) {
  Physics ph;
  ph.dx = dx;
  ph.h = 1.3 * dx;
  ph.kernel.h = ph.h;
  ph.eos.c0 = 10.0 * std::sqrt(2.0 * 9.81 * 1.0);
  ph.fluid_mass = ph.eos.rho0 * dx * dx;
  return ph;
}

FluidParticles one_particle(Point2 p, Point2 v, const Physics& ph) {
  FluidParticles f;
  f.x = {p.x};
  f.y = {p.y};
  f.vx = {v.x};
  f.vy = {v.y};
  f.rho = {ph.eos.rho0};
  f.p = {0.0};
  f.c = {ph.eos.c0};
  f.mass = {ph.fluid_mass};
  f.id = {0};
  return f;
}

}  // namespace

// Eq. 5.13 gap bound: max Euclidean gap between consecutive markers ≤ 1.05 Δ for the default
// ("mirrored") variant; the printed end-to-end march and the exact-chord variant are measured too.
TEST(PluginCatenary2nP, RefillRecurrenceGapBound) {
  for (int n : {4, 36}) {
    const CatenaryWellShape s = well(n, n == 4 ? 1.28184 : 1.5);
    for (double delta : {0.04, 0.02, 0.01}) {
      const auto mirrored = cw::refill(s, delta, "mirrored");
      const auto published = cw::refill(s, delta, "published");
      const auto exact = cw::refill(s, delta, "exact");
      const double gm = cw::max_gap(s, mirrored), gp = cw::max_gap(s, published), ge = cw::max_gap(s, exact);
      std::printf("[refill n=%d delta=%.2f] max gap / delta: mirrored %.4f (%zu pts), published %.4f (%zu), exact %.4f (%zu)\n", n, delta,
                  gm / delta, mirrored.size(), gp / delta, published.size(), ge / delta, exact.size());
      EXPECT_LE(gm, 1.05 * delta) << "n = " << n;
      EXPECT_LE(ge, 1.05 * delta) << "n = " << n;
      // Ends on the curve's ends, ordered, symmetric.
      EXPECT_DOUBLE_EQ(mirrored.front(), -s.half_width());
      EXPECT_DOUBLE_EQ(mirrored.back(), s.half_width());
      for (std::size_t k = 1; k < mirrored.size(); ++k) EXPECT_GT(mirrored[k], mirrored[k - 1]);
      for (std::size_t k = 0; k < mirrored.size(); ++k) EXPECT_DOUBLE_EQ(mirrored[k], -mirrored[mirrored.size() - 1 - k]);
    }
  }
  // The printed recurrence marched end to end overshoots on the right branch at n = 36 (|f'| grows
  // within a step): that is why it is not the default.
  const CatenaryWellShape s36 = well(36, 1.5);
  EXPECT_GT(cw::max_gap(s36, cw::refill(s36, 0.02, "published")), 1.05 * 0.02);
}

// Eqs. 5.14–5.15 against the curve itself: the tangent by central differences of (x, f(x)).
TEST(PluginCatenary2nP, AnalyticNormalMatchesFiniteDifferenceNormal) {
  for (int n : {4, 36}) {
    const CatenaryWellShape s = well(n, 1.5);
    const double w = s.half_width();
    double worst = 0.0;
    for (int k = 0; k <= 400; ++k) {
      const double x = -w + 2.0 * w * k / 400.0 * 0.999999 + 1e-6 * w;
      const double hfd = 1e-6 / std::sqrt(1.0 + s.slope(x) * s.slope(x));
      const Point2 t{2.0 * hfd, s.height(x + hfd) - s.height(x - hfd)};
      const Point2 nfd = Point2{-t.y, t.x} * (1.0 / t.norm());  // tangent turned +90°: into the well
      const Point2 na = s.normal_local(x);
      worst = std::max(worst, (na - nfd).norm());
      EXPECT_NEAR(na.norm(), 1.0, 1e-14);
      EXPECT_NEAR(na.dot(s.tangent_local(x)), 0.0, 1e-14);
      EXPECT_GE(na.y, 0.0);  // points into the well (up)
      // f'' used by Newton, against a central difference of f'.
      const double fpp = (s.slope(x + hfd) - s.slope(x - hfd)) / (2.0 * hfd);
      EXPECT_NEAR(cw::curvature_term(s, x), fpp, 1e-5 * std::max(1.0, std::abs(fpp))) << "x = " << x;
    }
    std::printf("[normal n=%d] max |n_analytic - n_fd| = %.2e\n", n, worst);
    EXPECT_LT(worst, 1e-7);
  }
  // Eq. 5.15 as printed for n = 4 (with α): n = (−8βx⁷ sinh(βx⁸), α)/√(α² + 64β²x¹⁴ sinh²(βx⁸)).
  CatenaryWellShape s = well(4);
  s.alpha = 2.0;
  s.beta = 0.7;
  for (double x : {-1.0, -0.6, 0.3, 0.9}) {
    const double sh = std::sinh(s.beta * std::pow(x, 8)),
                 den = std::sqrt(s.alpha * s.alpha + 64 * s.beta * s.beta * std::pow(x, 14) * sh * sh);
    EXPECT_NEAR(s.normal_local(x).x, -8 * s.beta * std::pow(x, 7) * sh / den, 1e-15);
    EXPECT_NEAR(s.normal_local(x).y, s.alpha / den, 1e-15);
  }
}

// The worked example of §5.1.6: n = 4, α = β = 1, ξ_1 = −1.049, f(ξ_1) = cosh(1.049⁸) − 1 = 1.28184,
// and the first step of eq. 5.13 with f'(x) = 8x⁷ sinh(x⁸) (eq. 5.11).
TEST(PluginCatenary2nP, WorkedExampleOfTheDissertation) {
  const CatenaryWellShape s = well(4, 1.28184);
  EXPECT_NEAR(s.height(-1.049), 1.28184, 5e-6);
  const double delta = 0.05;
  const auto xi = cw::refill(s, delta, "mirrored");
  EXPECT_NEAR(xi[0], -1.049, 5e-6);
  const double x1 = xi[0];
  const double fp = 8.0 * std::pow(x1, 7) * std::sinh(std::pow(x1, 8));  // eq. 5.11, α = β = 1
  EXPECT_NEAR(s.slope(x1), fp, 1e-12 * std::abs(fp));
  EXPECT_NEAR(xi[1], x1 + delta / std::sqrt(1.0 + fp * fp), 1e-14);  // eq. 5.13
  const auto pub = cw::refill(s, delta, "published");
  EXPECT_NEAR(pub[1], xi[1], 1e-14);  // both variants start with the printed step
}

// The Newton projection is the closest point: (p − c)·τ = 0 to round-off, and no point of a dense
// sampling of the curve is closer.
TEST(PluginCatenary2nP, ProjectionIsTheClosestPointToRoundOff) {
  for (int n : {4, 36}) {
    const CatenaryWellShape s = well(n, 1.5, 20.0);
    const auto c = Container::catenary_well(s);
    const double w = s.half_width();
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> ux(-1.1 * w, 1.1 * w), uy(-0.1, 1.45);
    // Brute force on points every 4e-5 m of arc (geometry's exact-chord refill): its distance is an
    // upper bound of the true one and exceeds it by at most (2e-5)²(1 + dκ)/(2d) ≤ 1e-9/d (nearest
    // sample half a spacing away; dκ ≤ 4 for the outside points sampled here).
    const std::vector<double> dense = geometry::arc_length_refill(s, 4e-5, true);
    int checked[2] = {0, 0};
    for (int trial = 0; trial < 150; ++trial) {
      const Point2 pl{ux(rng), uy(rng)};
      const Point2 guess = s.to_local(c->closest(s.to_world(pl)).point);
      double best = 1e300;
      for (double xd : dense) best = std::min(best, std::hypot(pl.x - xd, pl.y - s.height(xd)));
      const double lid = std::hypot(pl.x - std::clamp(pl.x, -w, w), pl.y - s.truncation_height);
      // The whole-wall answer: |distance| = min(curve, lid), sign = strictly inside.
      const auto r = cw::nearest_local(s, pl, guess.x, w);
      const double ref = std::min(best, lid);
      EXPECT_LE(std::abs(r.distance), ref + 1e-12) << "n = " << n << " p = " << pl.x << "," << pl.y;
      EXPECT_GE(std::abs(r.distance), ref - 1e-9 / ref - 1e-12) << "n = " << n << " p = " << pl.x << "," << pl.y;
      EXPECT_EQ(r.distance > 0, cw::inside_local(s, pl, w));
      if (r.part == cw::Part::curve) {
        // Stationary to round-off: p − c is normal to the curve (unless c is an end of the curve).
        const double x = r.point.x;
        if (std::abs(x) < w) EXPECT_NEAR((pl - r.point).dot(s.tangent_local(x)), 0.0, 1e-12) << pl.x << "," << pl.y;
        EXPECT_LE((pl - r.point).norm(), best + 1e-12);
      }
      ++checked[r.part == cw::Part::curve ? 0 : 1];
    }
    EXPECT_GT(checked[0], 100);  // most samples have the curve as the nearest part
    EXPECT_GT(checked[1], 5);
  }
}

// The constraint: a particle put outside (below the bottom, beyond the steep wall, above the lid)
// comes back strictly inside (the core's test on the container), its normal velocity reversed ×e,
// its tangential velocity kept; the energy change is tallied.
TEST(PluginCatenary2nP, ConstraintReturnsOutsideParticleStrictlyInsideWithRestitution) {
  const double e = 0.5;
  const CatenaryWellShape s = well(36, 1.5, 0.0);
  const auto container = Container::catenary_well(s);
  const Physics ph = physics(0.02);
  struct Case {
    Point2 local_p;
    Point2 v;
  };
  const double w = s.half_width();
  const double xw = 0.995;  // on the steep part of the right wall
  const Point2 nw = s.normal_local(xw);
  const std::vector<Case> cases = {
      {{0.3, -0.004}, {0.4, -1.5}},                         // through the bottom
      {Point2{xw, s.height(xw)} - nw * 0.003, {2.0, 0.5}},  // through the steep wall
      {{-0.2, 1.5 + 0.002}, {0.3, 1.0}},                    // through the lid
  };
  for (std::size_t k = 0; k < cases.size(); ++k) {
    const auto& cs = cases[k];
    ASSERT_FALSE(container->inside(cs.local_p));
    std::shared_ptr<LoadedPlugin> keep;
    auto plugin = make_plugin({{"restitution", e}}, keep);
    FluidParticles f = one_particle({0.0, 0.5}, {0.0, 0.0}, ph);  // set up inside, then moved out
    WallParticles wall;
    plugin->setup({*container, ph, f}, wall);
    f.x[0] = cs.local_p.x;
    f.y[0] = cs.local_p.y;
    f.vx[0] = cs.v.x;
    f.vy[0] = cs.v.y;
    const Point2 guess = s.to_local(container->closest(cs.local_p).point);
    const auto before = cw::nearest_local(s, cs.local_p, guess.x, w);
    StepContext ctx{*container, ph, 0.0, 1e-4, 0, nullptr};
    plugin->constrain(ctx, f);
    const Point2 p{f.x[0], f.y[0]}, v{f.vx[0], f.vy[0]};
    EXPECT_TRUE(container->inside(p)) << "case " << k;
    EXPECT_TRUE(cw::inside_local(s, p, w)) << "case " << k;
    const Point2 n = before.normal;
    EXPECT_NEAR(v.dot(n), -e * cs.v.dot(n), 1e-12) << "case " << k;
    const Point2 t{n.y, -n.x};
    EXPECT_NEAR(v.dot(t), cs.v.dot(t), 1e-12) << "case " << k;
    // Returned to depth e·|d| (the billiard), at least min_depth·dx.
    const auto after = cw::nearest_local(s, p, s.to_local(container->closest(p).point).x, w);
    EXPECT_NEAR(after.distance, std::max(e * -before.distance, 0.001 * ph.dx), 1e-9) << "case " << k;
    const auto summary = plugin->run_summary();
    EXPECT_EQ(summary["constraint_corrections"], 1);
    EXPECT_EQ(summary["approximated_container"], false);
    const double m = ph.fluid_mass;
    const double dE = m * (0.5 * (v.dot(v) - cs.v.dot(cs.v)) - (ph.gx * (p.x - cs.local_p.x) + ph.gy * (p.y - cs.local_p.y)));
    EXPECT_NEAR(summary["constraint_energy_changed"].get<double>(), dE, 1e-12 * std::abs(m));
  }
  // A particle strictly inside is left alone.
  std::shared_ptr<LoadedPlugin> keep;
  auto plugin = make_plugin(nlohmann::json::object(), keep);
  FluidParticles f = one_particle({0.1, 0.3}, {1.0, -2.0}, ph);
  WallParticles wall;
  plugin->setup({*container, ph, f}, wall);
  StepContext ctx{*container, ph, 0.0, 1e-4, 0, nullptr};
  plugin->constrain(ctx, f);
  EXPECT_EQ(f.x[0], 0.1);
  EXPECT_EQ(f.vy[0], -2.0);
  // Wall markers: on the analytic curve, with the analytic normals.
  for (std::size_t b = 0; b < wall.size(); ++b) {
    const Point2 l = s.to_local({wall.x[b], wall.y[b]});
    if (std::abs(l.y - s.truncation_height) < 1e-12) continue;  // lid
    EXPECT_NEAR(l.y, s.height(l.x), 1e-12);
    EXPECT_NEAR(wall.nx[b], s.normal_local(l.x).x, 1e-14);
  }
}

// The repulsive term is Monaghan's (2005) profile along the analytic normal: ½ (0.02 c²/ŷ) F(ŷ/h), ŷ = y + dx/2.
TEST(PluginCatenary2nP, WallTermIsMonaghan2005AlongTheAnalyticNormal) {
  const CatenaryWellShape s = well(36, 1.5, 30.0);
  const auto container = Container::catenary_well(s);
  const Physics ph = physics(0.02);
  std::shared_ptr<LoadedPlugin> keep;
  auto plugin = make_plugin(nlohmann::json::object(), keep);
  const double y = 0.6 * ph.dx;  // above the bottom at local x = 0.2
  const Point2 local{0.2, s.height(0.2) + y};
  FluidParticles f = one_particle(s.to_world(local), {0.0, 0.0}, ph);
  WallParticles wall;
  plugin->setup({*container, ph, f}, wall);
  WallTerms out;
  out.resize_and_zero(1);
  StepContext ctx{*container, ph, 0.0, 1e-4, 0, nullptr};
  plugin->add_wall_terms(ctx, f, wall, out);
  const double yh = y + 0.5 * ph.dx;  // Monaghan's boundary line dx/2 behind the curve (offset)
  const double expected = 0.5 * 0.02 * ph.eos.c0 * ph.eos.c0 / yh * wallbench::plugins::monaghan2005::F(yh / ph.h);
  const Point2 nw = s.rotate_to_world(s.normal_local(0.2));
  EXPECT_NEAR(out.ax[0], expected * nw.x, 1e-9 * expected);
  EXPECT_NEAR(out.ay[0], expected * nw.y, 1e-9 * expected);
  EXPECT_EQ(out.drho[0], 0.0);
}

// On a container that is not a 2nP well, the plugin fits one of the same width and depth and says so.
TEST(PluginCatenary2nP, BoxContainerIsApproximatedByAFittedWellAndReported) {
  const Physics ph = physics(0.02);
  for (double rot : {0.0, 25.0}) {
    const auto box = Container::box(2.0, 1.5, {0.0, 0.0}, rot);
    std::shared_ptr<LoadedPlugin> keep;
    auto plugin = make_plugin(nlohmann::json::object(), keep);
    const Point2 centre = box->lower_left() * 0.5 + box->upper_right() * 0.5;
    FluidParticles f = one_particle(centre, {0.0, 0.0}, ph);
    WallParticles wall;
    plugin->setup({*box, ph, f}, wall);
    const auto j = plugin->run_summary();
    EXPECT_EQ(j["approximated_container"], true) << rot;
    ASSERT_TRUE(j.contains("fitted_shape"));
    EXPECT_EQ(j["fitted_shape"]["n"], 36);
    EXPECT_NEAR(j["fitted_shape"]["half_width"].get<double>(), 1.0, 1e-9);
    EXPECT_NEAR(j["fitted_shape"]["truncation_height"].get<double>(), 1.5, 1e-9);
    EXPECT_NEAR(j["fitted_shape"]["rotation_deg"].get<double>(), rot, 1e-9);
    EXPECT_EQ(j["fitted_well_inside_container"], true) << rot;
    EXPECT_EQ(j["container_kind"], "box");
    // The constraint confines to the fitted well: a particle through the box bottom comes back inside both.
    const CatenaryWellShape fit = [&] {
      CatenaryWellShape s;
      const auto& fs = j["fitted_shape"];
      s.alpha = fs["alpha"];
      s.beta = fs["beta"];
      s.n = fs["n"];
      s.scale = fs["scale"];
      s.truncation_height = fs["truncation_height"];
      s.center_x = fs["center_x"];
      s.bottom_y = fs["bottom_y"];
      s.rotation_deg = fs["rotation_deg"];
      return s;
    }();
    const Point2 out_p = fit.to_world({0.1, -0.003});
    f.x[0] = out_p.x;
    f.y[0] = out_p.y;
    f.vx[0] = 0.0;
    f.vy[0] = -1.0;
    StepContext ctx{*box, ph, 0.0, 1e-4, 0, nullptr};
    plugin->constrain(ctx, f);
    EXPECT_TRUE(box->inside({f.x[0], f.y[0]}));
    EXPECT_TRUE(cw::inside_local(fit, fit.to_local({f.x[0], f.y[0]}), fit.half_width()));
  }
}

// The two scenarios load and run a few steps under catenary_2np without any particle outside.
TEST(PluginCatenary2nP, CatenaryScenariosRunCoarse) {
  for (const char* name : {"catenary_dam_break", "catenary_center_collapse"}) {
    const auto out = test::temp_dir(std::string("cat_") + name);
    const auto r = test::run_command(test::wallbench_cli() + " run " + test::source_dir() + "/experiments/" + name +
                                     ".json --boundary catenary_2np --out " + out.string() +
                                     " --set resolution.dx=0.05 --set time.end=0.2 --threads 1");
    ASSERT_EQ(r.exit_code, 0) << r.output;
    std::ifstream in(out / "summary.json");
    const auto j = nlohmann::json::parse(in);
    EXPECT_EQ(j["status"], "ok");
    EXPECT_EQ(j["penetration"]["escaped_total"], 0);
    EXPECT_EQ(j["boundary_summary"]["approximated_container"], false);
  }
}

// The fitted well's frame: a container symmetric about a vertical axis gets the unrotated well
// (the minimum-area rectangle of a 96-gon is turned by half a facet, 1.875°); a tilted box is fitted
// in its own frame. Tolerance: round-off of the angle (1e-9 deg).
TEST(PluginCatenary2nP, FittedWellFrameIsUnrotatedForAVerticallySymmetricContainer) {
  const Point2 g{0.0, -9.81};
  std::vector<Point2> circle;
  for (int k = 0; k < 96; ++k) circle.push_back({0.6 * std::cos(2 * M_PI * k / 96), 0.6 * std::sin(2 * M_PI * k / 96)});
  EXPECT_GT(std::abs(cw::min_area_rectangle_angle(cw::convex_hull(circle), g)), 1e-3);  // the rectangle alone turns it
  for (double phi : {30.0, 60.0, 90.0, 120.0}) {
    const double yj = 0.5 / std::tan(phi * M_PI / 360.0);
    const std::vector<Point2> wedge = {{0.0, 0.0}, {0.5, yj}, {0.5, yj + 0.8}, {-0.5, yj + 0.8}, {-0.5, yj}};
    bool sym = false;
    EXPECT_NEAR(cw::fit_frame_angle(wedge, g, &sym), 0.0, 1e-12) << phi;
    EXPECT_TRUE(sym) << phi;
    EXPECT_NEAR(cw::fit_well(wedge, g, 1.0, 1.0, 36).rotation_deg, 0.0, 1e-9) << phi;
  }
  bool sym = false;
  EXPECT_NEAR(cw::fit_well(circle, g, 1.0, 1.0, 36).rotation_deg, 0.0, 1e-9);
  EXPECT_NEAR(cw::fit_frame_angle(circle, g, &sym), 0.0, 1e-12);
  EXPECT_TRUE(sym);
  for (double deg : {15.0, 30.0}) {
    const auto box = Container::box(1.2, 1.0, {0.0, 0.0}, deg);
    EXPECT_NEAR(cw::fit_well(box->vertices(), g, 1.0, 1.0, 36).rotation_deg, deg, 1e-9) << deg;
    EXPECT_FALSE([&] {
      bool s = true;
      cw::fit_frame_angle(box->vertices(), g, &s);
      return s;
    }()) << deg;
  }
}

// A container the fitted well does not fit in (a V, a circle, a step on the floor) is refused in
// setup() with UnsupportedContainer naming the plugin, /container, how far outside and a fix; a tilted
// box is accepted with the well inside it.
TEST(PluginCatenary2nP, RefusesAContainerTheFittedWellDoesNotFitIn) {
  const Physics ph = physics(0.025);
  std::vector<Point2> circle;
  for (int k = 0; k < 96; ++k) circle.push_back({0.6 * std::cos(2 * M_PI * k / 96), 0.6 * std::sin(2 * M_PI * k / 96)});
  const double yj = 0.5 / std::tan(30.0 * M_PI / 180.0);
  struct Case {
    const char* name;
    geometry::ContainerPtr c;
    Point2 fluid;
    const char* says;
  };
  const std::vector<Case> cases = {
      {"wedge_60",
       Container::polygon({{0.0, 0.0}, {0.5, yj}, {0.5, yj + 0.8}, {-0.5, yj + 0.8}, {-0.5, yj}}),
       {0.0, 0.6},
       "outside the container"},
      {"circle", Container::polygon(circle), {0.0, 0.1}, "outside the container"},
      {"notch",
       Container::polygon({{-0.6, 0.0}, {-0.1, 0.0}, {-0.1, 0.2}, {0.1, 0.2}, {0.1, 0.0}, {0.6, 0.0}, {0.6, 1.0}, {-0.6, 1.0}}),
       {0.0, 0.5},
       "outside the container"},  // the step holds the well's bottom: caught by its curve
  };
  for (const auto& cs : cases) {
    std::shared_ptr<LoadedPlugin> keep;
    auto plugin = make_plugin(nlohmann::json::object(), keep);
    FluidParticles f = one_particle(cs.fluid, {0.0, 0.0}, ph);
    WallParticles wall;
    try {
      plugin->setup({*cs.c, ph, f}, wall);
      ADD_FAILURE() << cs.name << " was not refused: " << plugin->run_summary().dump();
    } catch (const UnsupportedContainer& e) {
      const std::string msg = e.what();
      EXPECT_NE(msg.find("catenary_2np"), std::string::npos) << msg;
      EXPECT_NE(msg.find("/container"), std::string::npos) << msg;
      EXPECT_NE(msg.find(cs.says), std::string::npos) << msg;
      EXPECT_NE(msg.find("fix:"), std::string::npos) << msg;
    }
  }
  for (double deg : {0.0, 15.0, 45.0}) {
    const auto box = Container::box(1.2, 1.0, {-0.6, -0.5}, deg);
    std::shared_ptr<LoadedPlugin> keep;
    auto plugin = make_plugin(nlohmann::json::object(), keep);
    FluidParticles f = one_particle(box->lower_left() * 0.5 + box->upper_right() * 0.5, {0.0, 0.0}, ph);
    WallParticles wall;
    ASSERT_NO_THROW(plugin->setup({*box, ph, f}, wall)) << deg;
    const auto j = plugin->run_summary();
    EXPECT_EQ(j["fitted_well_inside_container"], true) << deg;
    EXPECT_GE(j["fitted_well_min_signed_distance_in_container"].get<double>(), -1e-9) << deg;
    // The wall the well leaves off is its rounded corners, under one spacing at n = 36 (1.2 m × 1 m).
    EXPECT_LT(j["fitted_well_max_gap_to_container_wall"].get<double>(), ph.dx) << deg;
  }
}

// The dissertation's purely geometric wall (strength 0: no force, only the specular confinement) on
// the coarse dam break, 0.3 s, started as given (no settle: the test is about the ledger). A specular
// return changes no energy, so the ledger must close as well as the force walls' does on the same
// run (their residuals on the coarse dam break are ≤ 2.3e-4 of E0, experiments/baselines): bound
// 1e-3. The half-kick after a return must use rates of the returned state, which the core
// re-evaluates (this run's residuals with and without the re-evaluation: docs/testing.md "Where the
// tests' figures come from").
TEST(PluginCatenary2nP, PurelyGeometricWallRunsTheDamBreakWithAClosedLedger) {
  const auto out = test::temp_dir("cat_geometric_dam_break");
  const auto r = test::run_command(
      test::wallbench_cli() + " run " + test::source_dir() + "/experiments/dam_break.json --boundary catenary_2np --out " + out.string() +
      " --set resolution.dx=0.04 --set time.end=0.3 --set boundary.params.strength=0 --set settle.enabled=false --threads 1 --no-vtk");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  std::ifstream in(out / "summary.json");
  const auto j = nlohmann::json::parse(in);
  EXPECT_EQ(j["status"], "ok");
  EXPECT_EQ(j["penetration"]["escaped_total"], 0);
  EXPECT_GT(j["penetration"]["crossings"].get<double>(), 100) << "the geometric wall must be doing the holding";
  EXPECT_LT(j["drift"]["energy_residual_max_rel"].get<double>(), 1e-3);
}
