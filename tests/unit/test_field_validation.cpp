// Hydrostatic field figures and the time-shifted surge-front fit on synthetic data with known answers.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <utility>
#include <vector>

#include "wallbench/field_validation.hpp"

using namespace wallbench::field_validation;

namespace {

constexpr double kRho0 = 1000.0, kG = 9.81, kDx = 0.02, kSupport = 2 * 1.3 * kDx;  // 2h, h = 1.3 dx

// The hydrostatic scenario's lattice: fluid [0, 2] × [0, 1] with particles at ((i + ½) dx, (j + ½) dx)
// in a box [0, 2] × [0, 1.5]; clearance = distance to the nearest of the four walls.
struct Lattice {
  std::vector<double> x, y, p, clearance;
  double mass = 0;
  template <class Pressure>
  explicit Lattice(Pressure pressure, double width = 2.0, double depth = 1.0, double box_height = 1.5) {
    const int nx = static_cast<int>(std::lround(width / kDx)), ny = static_cast<int>(std::lround(depth / kDx));
    for (int i = 0; i < nx; ++i)
      for (int j = 0; j < ny; ++j) {
        const double px = (i + 0.5) * kDx, py = (j + 0.5) * kDx;
        x.push_back(px);
        y.push_back(py);
        p.push_back(pressure(px, py));
        clearance.push_back(std::min({px, width - px, py, box_height - py}));
      }
    mass = kRho0 * kDx * kDx * static_cast<double>(x.size());
  }
  FluidFieldView view() const { return FluidFieldView(x, y, p, clearance); }
};

HydrostaticInput resting_input(double mass) {
  HydrostaticInput in;
  in.bottom = 0.0;
  in.gx = 0.0;
  in.gy = -kG;
  in.rho0 = kRho0;
  in.dx = kDx;
  in.support = kSupport;
  in.x_min = 0.5;
  in.x_max = 1.5;
  in.wall_fx = 0.0;
  in.wall_fy = mass * kG;  // the walls carry the weight
  in.fluid_mass = mass;
  return in;
}

double exact_hydrostatic(double, double y) { return kRho0 * kG * (1.0 - y); }  // η = 1

// Round-off bound for the fitted figures: p ~ 1e4 Pa summed over ~2000 particles in double
// precision; relative errors of a few 1e-15 are expected, 1e-12 leaves three orders of margin.
constexpr double kRoundOff = 1e-12;

using Curve = std::vector<std::pair<double, double>>;

// The abscissae of Martin & Moyce (1952) table 2 (experiments/data/martin_moyce_1952_surge_n2_2.csv).
const std::vector<double> kMartinMoyceT = {0.00, 0.41, 0.84, 1.19, 1.43, 1.63, 1.83, 1.98, 2.20, 2.32, 2.51, 2.65, 2.83, 2.98, 3.11, 3.33};

template <class F>
Curve sample_curve(F f, double t0, double t1, double step) {
  Curve c;
  const int n = static_cast<int>(std::lround((t1 - t0) / step));
  for (int k = 0; k <= n; ++k) c.emplace_back(t0 + k * step, f(t0 + k * step));
  return c;
}
template <class F>
Curve reference_on(F f) {
  Curve c;
  for (double t : kMartinMoyceT) c.emplace_back(t, f(t));
  return c;
}

}  // namespace

// ---------------------------------------------------------------------------------------------
// A. Hydrostatic field
// ---------------------------------------------------------------------------------------------

TEST(HydrostaticField, ExactLatticeGivesZeroErrors) {
  const Lattice lat(exact_hydrostatic);
  const auto s = hydrostatic_field(lat.view(), resting_input(lat.mass));
  EXPECT_NEAR(s.free_surface_height, 1.0, 1e-12);
  EXPECT_EQ(s.top_layer_particles, 50);  // x = 0.51 … 1.49 (i = 25 … 74) in the window [0.5, 1.5]
  EXPECT_NEAR(s.intercept_rel_error, 0.0, kRoundOff);
  EXPECT_NEAR(s.slope_rel_error, 0.0, kRoundOff);
  EXPECT_NEAR(s.interior_intercept, kRho0 * kG, kRoundOff * kRho0 * kG);
  EXPECT_NEAR(s.interior_slope, -kRho0 * kG, kRoundOff * kRho0 * kG);
  EXPECT_DOUBLE_EQ(s.expected_slope, -kRho0 * kG);
  // Interior rows: clearance > 2h = 0.052 → z ≥ 0.07; depth > 0.052 → z ≤ 0.93: 44 rows × 50 columns.
  EXPECT_EQ(s.interior_samples, 44 * 50);
  EXPECT_NEAR(s.wall_load_rel_error, 0.0, kRoundOff);
  EXPECT_EQ(s.near_wall_row_particles, 50);
  EXPECT_NEAR(s.near_wall_row_pressure, kRho0 * kG * 0.99, kRoundOff * kRho0 * kG);
  EXPECT_NEAR(s.near_wall_row_expected, kRho0 * kG * 0.99, kRoundOff * kRho0 * kG);
  EXPECT_NEAR(s.near_wall_row_anomaly, 0.0, kRoundOff);
}

TEST(HydrostaticField, RaisedFirstRowShowsAsRowAnomalyOnly) {
  const Lattice exact(exact_hydrostatic);
  const Lattice raised([](double x, double y) { return exact_hydrostatic(x, y) * (y < kDx ? 1.3 : 1.0); });
  const auto a = hydrostatic_field(exact.view(), resting_input(exact.mass));
  const auto b = hydrostatic_field(raised.view(), resting_input(raised.mass));
  EXPECT_NEAR(b.near_wall_row_anomaly, 0.30, kRoundOff);
  // The interior fit excludes the row (clearance 0.01 < 2h): bit-for-bit the same particles and values.
  EXPECT_EQ(b.interior_samples, a.interior_samples);
  EXPECT_EQ(b.interior_intercept, a.interior_intercept);
  EXPECT_EQ(b.interior_slope, a.interior_slope);
  EXPECT_EQ(b.free_surface_height, a.free_surface_height);
}

TEST(HydrostaticField, SteeperProfileGivesTenPercentSlopeError) {
  const Lattice lat([](double x, double y) { return 1.1 * exact_hydrostatic(x, y); });
  const auto s = hydrostatic_field(lat.view(), resting_input(lat.mass));
  EXPECT_NEAR(s.slope_rel_error, 0.10, kRoundOff);
  EXPECT_NEAR(s.intercept_rel_error, 0.10, kRoundOff);  // p(0) = 1.1 ρ0 g η as well
  EXPECT_NEAR(s.near_wall_row_anomaly, 0.10, kRoundOff);
  EXPECT_NEAR(s.free_surface_height, 1.0, 1e-12);
}

TEST(HydrostaticField, TaitCompressibilityGivesTheDocumentedSmallExcess) {
  // Exact hydrostatics with the Tait EOS (γ = 7, c0 = 10 √(2 g H), H = 1): dp/dd = ρ(p) g with
  // ρ = ρ0 (1 + p/B)^(1/γ), B = ρ0 c0²/γ, p(0) = 0 at depth d = η − z. Separating variables:
  //   1 + p/B = [1 + (1 − 1/γ) ρ0 g d / B]^(γ/(γ−1)).
  // The second-order expansion in field_validation.cpp predicts, over interior depths d ∈ [0.07, 0.93]
  // (d̄ = 0.5, 44 rows 0.02 apart: var d = 0.02² (44² − 1)/12):
  //   slope excess     g d̄/c0²                     = 0.0025
  //   intercept excess (g/(2c0²))(2 d̄ − d̄² + var d) = 0.0025 (0.75 + var d) ≈ 0.00204
  // Third-order terms are O((g H/c0²)²) = 2.5e-5; tolerance 1e-4.
  const double gamma = 7.0, c0 = 10.0 * std::sqrt(2.0 * kG * 1.0), B = kRho0 * c0 * c0 / gamma;
  const Lattice lat([&](double, double y) {
    const double d = 1.0 - y;
    return B * (std::pow(1.0 + (1.0 - 1.0 / gamma) * kRho0 * kG * d / B, gamma / (gamma - 1.0)) - 1.0);
  });
  const auto s = hydrostatic_field(lat.view(), resting_input(lat.mass));
  const double gc = kG / (c0 * c0), var_d = kDx * kDx * (44.0 * 44.0 - 1.0) / 12.0;
  EXPECT_NEAR(s.slope_rel_error, gc * 0.5, 1e-4);
  EXPECT_NEAR(s.intercept_rel_error, 0.5 * gc * (0.75 + var_d), 1e-4);
  EXPECT_GT(s.slope_rel_error, 0.002);
  EXPECT_LT(s.slope_rel_error, 0.003);
}

TEST(HydrostaticField, WallLoadUsesTheGravityDirection) {
  const Lattice lat(exact_hydrostatic);
  auto in = resting_input(lat.mass);
  // Gravity tilted by 30°: the wall force that balances the weight is −M g, along −ĝ.
  const double angle = M_PI / 6;
  in.gx = kG * std::sin(angle);
  in.gy = -kG * std::cos(angle);
  in.wall_fx = -lat.mass * in.gx;
  in.wall_fy = -lat.mass * in.gy;
  EXPECT_NEAR(hydrostatic_field(lat.view(), in).wall_load_rel_error, 0.0, kRoundOff);
  in.wall_fx *= 1.02;
  in.wall_fy *= 1.02;
  EXPECT_NEAR(hydrostatic_field(lat.view(), in).wall_load_rel_error, 0.02, kRoundOff);
  // A force perpendicular to gravity carries nothing: −100 %.
  in.wall_fx = -lat.mass * in.gy;
  in.wall_fy = lat.mass * in.gx;
  EXPECT_NEAR(hydrostatic_field(lat.view(), in).wall_load_rel_error, -1.0, kRoundOff);
}

TEST(HydrostaticField, EmptyWindowGivesNaNsNotACrash) {
  const Lattice lat(exact_hydrostatic);
  auto in = resting_input(lat.mass);
  in.x_min = 5.0;
  in.x_max = 6.0;
  const auto s = hydrostatic_field(lat.view(), in);
  EXPECT_TRUE(std::isnan(s.free_surface_height));
  EXPECT_TRUE(std::isnan(s.interior_intercept));
  EXPECT_TRUE(std::isnan(s.interior_slope));
  EXPECT_TRUE(std::isnan(s.intercept_rel_error));
  EXPECT_TRUE(std::isnan(s.slope_rel_error));
  EXPECT_TRUE(std::isnan(s.near_wall_row_pressure));
  EXPECT_TRUE(std::isnan(s.near_wall_row_anomaly));
  EXPECT_EQ(s.interior_samples, 0);
  EXPECT_EQ(s.near_wall_row_particles, 0);
  // The wall load is global (not windowed) and stays defined.
  EXPECT_NEAR(s.wall_load_rel_error, 0.0, kRoundOff);

  // No particles at all, and no mass: everything NaN.
  const std::vector<double> none;
  const auto e = hydrostatic_field(FluidFieldView(none, none, none, none), HydrostaticInput{});
  EXPECT_TRUE(std::isnan(e.free_surface_height));
  EXPECT_TRUE(std::isnan(e.wall_load_rel_error));
}

TEST(HydrostaticField, DegenerateFitsGiveNaN) {
  auto in = resting_input(1.0);
  in.x_min = 0.0;
  in.x_max = 2.0;
  // Three interior particles at one height (zero variance in z) and one at the top.
  {
    const std::vector<double> x = {0.9, 1.0, 1.1, 1.0}, y = {0.5, 0.5, 0.5, 0.9}, p = {1, 2, 3, 0}, c = {1, 1, 1, 1};
    const auto s = hydrostatic_field(FluidFieldView(x, y, p, c), in);
    EXPECT_NEAR(s.free_surface_height, 0.91, 1e-12);
    EXPECT_EQ(s.interior_samples, 3);
    EXPECT_TRUE(std::isnan(s.interior_slope));
    EXPECT_TRUE(std::isnan(s.slope_rel_error));
    EXPECT_TRUE(std::isnan(s.intercept_rel_error));
  }
  // Two interior particles: a line through them exists but is not a fit.
  {
    const std::vector<double> x = {1.0, 1.0, 1.0}, y = {0.3, 0.5, 0.9}, p = {1, 2, 0}, c = {1, 1, 1};
    const auto s = hydrostatic_field(FluidFieldView(x, y, p, c), in);
    EXPECT_EQ(s.interior_samples, 2);
    EXPECT_TRUE(std::isnan(s.interior_intercept));
  }
}

TEST(HydrostaticField, ViewRejectsArraysOfDifferentLength) {
  const std::vector<double> a = {0, 1}, b = {0};
  EXPECT_THROW(FluidFieldView(a, a, a, b), std::invalid_argument);
}

TEST(HydrostaticField, SummaryAveragesFiniteValuesAndWritesNull) {
  HydrostaticFieldSample s1, s2, s3;
  s1.free_surface_height = 1.0;
  s2.free_surface_height = 1.02;
  s1.interior_intercept = 9800;
  s2.interior_intercept = 9900;
  s1.expected_intercept = 9810;
  s2.expected_intercept = 10006.2;
  s1.intercept_rel_error = -0.001;
  s2.intercept_rel_error = -0.0106;
  s1.interior_slope = -9800;
  s2.interior_slope = -9820;
  s1.expected_slope = s2.expected_slope = -9810;
  s1.slope_rel_error = -0.001;
  s2.slope_rel_error = 0.001;
  s1.wall_load_rel_error = 0.01;
  s2.wall_load_rel_error = -0.01;
  s1.interior_samples = 100;
  s2.interior_samples = 200;  // s3: all NaN, 0 samples
  const auto j = summarise_hydrostatic({s1, s2, s3});
  EXPECT_DOUBLE_EQ(j.at("free_surface_height_m").get<double>(), 1.01);
  EXPECT_DOUBLE_EQ(j.at("interior_intercept_pa").get<double>(), 9850);
  EXPECT_DOUBLE_EQ(j.at("expected_intercept_pa").get<double>(), 0.5 * (9810 + 10006.2));
  EXPECT_DOUBLE_EQ(j.at("intercept_rel_error").get<double>(), 0.5 * (-0.001 - 0.0106));
  EXPECT_DOUBLE_EQ(j.at("interior_slope_pa_per_m").get<double>(), -9810);
  EXPECT_DOUBLE_EQ(j.at("expected_slope_pa_per_m").get<double>(), -9810);
  EXPECT_NEAR(j.at("slope_rel_error").get<double>(), 0.0, 1e-18);
  EXPECT_NEAR(j.at("wall_load_rel_error").get<double>(), 0.0, 1e-18);
  EXPECT_TRUE(j.at("near_wall_row_pressure_pa").is_null());
  EXPECT_TRUE(j.at("near_wall_row_expected_pa").is_null());
  EXPECT_TRUE(j.at("near_wall_row_anomaly").is_null());
  EXPECT_DOUBLE_EQ(j.at("interior_samples").get<double>(), 100.0);  // (100 + 200 + 0)/3
  EXPECT_EQ(j.at("samples").get<int>(), 3);
  EXPECT_EQ(j.size(), 13u);

  const auto empty = summarise_hydrostatic({});
  EXPECT_TRUE(empty.at("free_surface_height_m").is_null());
  EXPECT_TRUE(empty.at("interior_samples").is_null());
  EXPECT_EQ(empty.at("samples").get<int>(), 0);
}

// ---------------------------------------------------------------------------------------------
// B. Surge front
// ---------------------------------------------------------------------------------------------

TEST(FrontFit, LinearCurveAheadByPointThree) {
  // Simulation Z = 1 + 1.5 (T + 0.3): the experiment's line reached 0.3 earlier, i.e. ahead by 0.3.
  const Curve sim = sample_curve([](double t) { return 1.0 + 1.5 * (t + 0.3); }, 0.0, 4.0, 0.01);
  const Curve ref = reference_on([](double t) { return 1.0 + 1.5 * t; });
  const auto f = fit_front(sim, ref, 3.0);
  EXPECT_NEAR(f.time_shift, 0.3, 0.002);
  EXPECT_LT(f.rms_shifted, 1e-6);
  EXPECT_EQ(f.points, 14);          // T ≤ 3: 0.00 … 2.98
  EXPECT_EQ(f.points_shifted, 13);  // T = 0 shifts to −0.3, before the simulated curve starts
  EXPECT_NEAR(f.rms, 0.45, 1e-12);  // 1.5 × 0.3 at every point
  EXPECT_NEAR(f.max, 0.45, 1e-12);
  EXPECT_NEAR(f.slope_sim, 1.5, 1e-9);
  EXPECT_NEAR(f.slope_ref, 1.5, 1e-9);
  EXPECT_NEAR(f.slope_sim_at_ref, 1.5, 1e-9);
  EXPECT_DOUBLE_EQ(f.window_T_lo, 0.0);
  EXPECT_DOUBLE_EQ(f.window_T_hi, 2.98);
}

TEST(FrontFit, NonlinearCurveShiftIsRecovered) {
  // Z_ref = 1 + T²/2; the simulation is Z_ref(T + s0), sampled every δ = 0.02 in T (about the series
  // interval of the dam break: 0.005 s × √(2g/a) = 0.022). Tolerance, derived: the piecewise-linear
  // interpolant of a parabola errs by e_i ∈ [0, δ² Z''/8] = [0, 5e-5]; minimising Σ(Z'_i Δs + e_i)²
  // moves the optimum by Δs = −Σ Z'_i e_i / Σ Z'_i², |Δs| ≤ (δ²/8) Σ|Z'_i| / Σ Z'_i² with Z'_i = T_i;
  // plus the golden-section bracket (1e-9). Grid alone would give ±0.0025.
  for (const double s0 : {-0.2, 0.1234}) {
    const double delta = 0.02;
    const Curve sim = sample_curve([&](double t) { return 1.0 + 0.5 * (t + s0) * (t + s0); }, 0.0, 4.0, delta);
    const Curve ref = reference_on([](double t) { return 1.0 + 0.5 * t * t; });
    double sum_abs = 0, sum_sq = 0;
    for (const auto& [t, z] : ref)
      if (t <= 3.0 && t - s0 >= 0.0) {
        sum_abs += t;
        sum_sq += t * t;
      }
    const double tolerance = delta * delta / 8.0 * sum_abs / sum_sq + kShiftTolerance;
    const auto f = fit_front(sim, ref, 3.0);
    EXPECT_NEAR(f.time_shift, s0, tolerance) << "s0 = " << s0 << ", tolerance " << tolerance;
    EXPECT_LT(f.rms_shifted, delta * delta / 8.0) << "s0 = " << s0;
    EXPECT_GT(f.rms, 0.05) << "s0 = " << s0;
  }
}

TEST(FrontFit, SlopeAtReferenceAbscissaeRemovesTheSamplingDifference) {
  // Identical curves (no shift): on a curved Z(T) the least-squares slope depends on where the
  // abscissae lie, so slope_sim (uniform simulated samples) differs from slope_ref (the table's
  // T's), while slope_sim_at_ref (same T's) equals slope_ref up to the interpolation error.
  const auto z = [](double t) { return 1.0 + 0.5 * t * t; };
  const Curve sim = sample_curve(z, 0.0, 4.0, 0.001);
  const Curve ref = reference_on(z);
  const auto f = fit_front(sim, ref, 3.0);
  EXPECT_NEAR(f.time_shift, 0.0, 1e-6);
  EXPECT_NEAR(f.slope_sim_at_ref, f.slope_ref, 1e-6);
  EXPECT_NEAR(f.slope_sim, 1.49, 1e-3);  // uniform on [0, 2.98]: slope of T²/2 is (0 + 2.98)/2
  EXPECT_GT(std::abs(f.slope_sim - f.slope_ref), 0.01);
}

TEST(FrontFit, CompareCurveOfAnOffsetCurveIsTheOffset) {
  // The simulated curve is the reference line raised by 0.2 and sampled only on [0, 2]: every
  // usable point is off by exactly 0.2 (linear interpolation of a line is exact), and only the
  // reference points with T ≤ min(x_max, 2) are usable.
  const auto line = [](double t) { return 1.0 + 1.5 * t; };
  const Curve ref = reference_on(line);
  const Curve sim = sample_curve([&](double t) { return line(t) + 0.2; }, 0.0, 2.0, 0.01);
  for (const double x_max : {3.0, 1.0}) {
    int n = 0;
    for (const auto& [t, z] : ref) n += (t <= std::min(x_max, sim.back().first));
    const auto e = compare_curve(sim, ref, x_max);
    ASSERT_EQ(e.points, n);
    EXPECT_NEAR(e.rms, 0.2, 1e-12);
    EXPECT_NEAR(e.max, 0.2, 1e-12);
    const auto f = fit_front(sim, ref, x_max);  // the front's unshifted figures are this comparison
    EXPECT_EQ(f.rms, e.rms);
    EXPECT_EQ(f.points, e.points);
    // Shifted by the offset's time equivalent 0.2/1.5 the curves coincide.
    EXPECT_NEAR(compare_curve(sim, ref, x_max, 0.2 / 1.5).rms, 0.0, 1e-12);
  }
}

TEST(FrontFit, TooFewPointsOrNoCurveGiveNaN) {
  const Curve sim = sample_curve([](double t) { return 1.0 + t; }, 0.0, 4.0, 0.01);
  const Curve two = {{0.5, 1.5}, {1.0, 2.0}};
  const auto f = fit_front(sim, two, 3.0);
  EXPECT_EQ(f.points, 2);
  EXPECT_NEAR(f.rms, 0.0, 1e-12);
  EXPECT_TRUE(std::isnan(f.time_shift));
  EXPECT_TRUE(std::isnan(f.rms_shifted));
  EXPECT_EQ(f.points_shifted, 0);
  EXPECT_NEAR(f.slope_ref, 1.0, 1e-12);  // a slope needs two points, not three

  const auto none = fit_front({}, reference_on([](double t) { return t; }), 3.0);
  EXPECT_EQ(none.points, 0);
  EXPECT_TRUE(std::isnan(none.rms));
  EXPECT_TRUE(std::isnan(none.time_shift));
  EXPECT_TRUE(std::isnan(none.slope_sim));
  EXPECT_TRUE(std::isnan(none.window_T_lo));
}
