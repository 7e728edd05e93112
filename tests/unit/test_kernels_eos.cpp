// Kernels (normalisation, gradient) and the Tait EOS with its internal energy.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <limits>

#include "wallbench/eos.hpp"
#include "wallbench/kernels.hpp"

using namespace wallbench;

namespace {
template <class K>
double radial_integral(const K& k) {  // ∫ W dA = 2π ∫_0^{2h} W(r) r dr, composite Simpson
  const int n = 20000;
  const double b = k.support(), step = b / n;
  double s = 0;
  for (int i = 0; i <= n; ++i) {
    const double r = i * step, f = k.w(r) * r;
    s += (i == 0 || i == n) ? f : (i % 2 ? 4 * f : 2 * f);
  }
  return 2 * M_PI * s * step / 3;
}
template <class K>
double lattice_sum(const K& k, double dx) {  // Σ_j W(x_i − x_j) V_j on a square lattice, V = dx²
  double s = 0;
  const int reach = static_cast<int>(std::ceil(k.support() / dx)) + 1;
  for (int i = -reach; i <= reach; ++i)
    for (int j = -reach; j <= reach; ++j) s += k.w(dx * std::hypot(i, j)) * dx * dx;
  return s;
}
}  // namespace

TEST(Kernels, IntegrateToOneOverTheSupport) {
  // Exact normalisation constants: the quadrature error of Simpson with 20000 panels is ~1e-12.
  EXPECT_NEAR(radial_integral(CubicSplineKernel(0.026)), 1.0, 1e-9);
  EXPECT_NEAR(radial_integral(WendlandC2Kernel(0.026)), 1.0, 1e-9);
}

TEST(Kernels, LatticeSumIsNearOneAtTheDefaultSmoothingLength) {
  // The lattice sum is a quadrature of ∫W = 1. Its error is largest at small h/dx: Wendland C2
  // (support 2h) overshoots by ~1 % at h/dx = 1.3 (the dam-break default; 1.0105 computed
  // independently) and converges as h/dx grows; the cubic spline is within 0.1 % already.
  const double dx = 0.02;
  EXPECT_NEAR(lattice_sum(WendlandC2Kernel(1.3 * dx), dx), 1.0, 0.015);
  EXPECT_NEAR(lattice_sum(WendlandC2Kernel(2.0 * dx), dx), 1.0, 0.002);
  EXPECT_NEAR(lattice_sum(CubicSplineKernel(1.3 * dx), dx), 1.0, 0.001);
  EXPECT_NEAR(lattice_sum(CubicSplineKernel(2.0 * dx), dx), 1.0, 0.001);
  EXPECT_LT(std::abs(lattice_sum(WendlandC2Kernel(2.0 * dx), dx) - 1.0), std::abs(lattice_sum(WendlandC2Kernel(1.3 * dx), dx) - 1.0));
}

TEST(Kernels, DerivativeMatchesFiniteDifferenceAndVanishesAtSupport) {
  for (const Kernel k : {Kernel{Kernel::Type::cubic_spline, 0.03}, Kernel{Kernel::Type::wendland_c2, 0.03}}) {
    for (double q = 0.05; q < 1.99; q += 0.1) {
      const double r = q * k.h, e = 1e-7 * k.h;
      const double fd = (k.w(r + e) - k.w(r - e)) / (2 * e);
      EXPECT_NEAR(k.dw_dr(r), fd, 1e-6 * std::abs(k.w(0)) / k.h) << k.name() << " q=" << q;
    }
    for (double q = 0.05; q < 2.0; q += 0.1)
      EXPECT_NEAR(k.dw_dr_over_r(q * k.h), k.dw_dr(q * k.h) / (q * k.h), 1e-12 * std::abs(k.dw_dr_over_r(0.05 * k.h)));
    EXPECT_EQ(k.w(k.support()), 0.0);
    EXPECT_EQ(k.dw_dr(k.support()), 0.0);
    EXPECT_LE(k.dw_dr(0.5 * k.h), 0.0);
  }
}

namespace {
// ∇_aW(|x_a − x_b|) = x_ab W′(r)/r as the core's pair loop forms it (core/src/sph_rates.hpp): the
// separation x_a − x_b, r from r², the factor from dw_dr_over_r.
template <class K>
std::array<double, 2> analytic_gradient(const K& k, double xa, double ya, double xb, double yb) {
  const double dx = xa - xb, dy = ya - yb;
  const double fr = k.dw_dr_over_r(std::sqrt(dx * dx + dy * dy));
  return {dx * fr, dy * fr};
}

// The same gradient from W alone: central differences of W(|x_a − x_b|) moving particle a.
template <class K>
std::array<double, 2> central_difference_gradient(const K& k, double xa, double ya, double xb, double yb, double eps) {
  auto w_at = [&](double x, double y) { return k.w(std::hypot(x - xb, y - yb)); };
  return {(w_at(xa + eps, ya) - w_at(xa - eps, ya)) / (2 * eps), (w_at(xa, ya + eps) - w_at(xa, ya - eps)) / (2 * eps)};
}

// Error bound of central_difference_gradient at q = r/h. Along an axis e, f(s) = W(|x_ab + s e|) and
// |(f(ε) − f(−ε))/(2ε) − f′(0)| ≤ ε²/6 · max|f‴| on [−ε, ε] (Taylor with remainder; it needs only f″
// continuous, so it also holds for the cubic spline, whose W‴ jumps at q = 1). With c = r̂·e:
//   f‴ = W‴ c³ + 3 c(1 − c²)(W″ − W′/r)/r,   |c(1 − c²)| ≤ 2/(3√3).
// In q, W⁽ⁿ⁾ = norm φ⁽ⁿ⁾(q)/hⁿ, and |φ′(q)|/q ≤ Φ₂ because φ′(0) = 0, so |W″ − W′/r| ≤ 2 norm Φ₂/h² and
//   max|f‴| ≤ norm/h³ · (Φ₃ + (4/√3) Φ₂/q_min),   Φₙ = max|φ⁽ⁿ⁾| on [0, 2], q_min = q − ε/h.
//   Wendland C2:  φ″ = 5(1 − q/2)²(2q − 1), φ‴ = 15(1 − q/2)(1 − q)      → Φ₂ = 5, Φ₃ = 15
//   cubic spline: φ″ = 3q − 2 (q < 1), 2 − q (q < 2); φ‴ = 3, −1         → Φ₂ = 2, Φ₃ = 3
// Round-off: each of the two W values carries a few ulp of W ≤ norm (8 allowed), divided by 2ε.
double central_difference_error_bound(double norm, double h, double phi2_max, double phi3_max, double q, double eps) {
  const double q_min = q - eps / h;
  const double truncation = eps * eps / 6.0 * norm / (h * h * h) * (phi3_max + 4.0 / std::sqrt(3.0) * phi2_max / q_min);
  const double w_round_off = 8.0 * std::numeric_limits<double>::epsilon() * norm;
  return truncation + 2.0 * w_round_off / (2.0 * eps);
}

template <class K>
void check_gradient_antisymmetry_and_finite_difference(const K& k, double phi2_max, double phi3_max) {
  const double xi = 0.123, yi = 0.456, eps = 1e-4 * k.h;
  // Both branches of the cubic spline (q = 0.99 / 1.01 straddle its switch) and the edge of the support.
  for (double q : {0.3, 0.7, 0.99, 1.01, 1.5, 1.9}) {
    for (double angle : {0.4, 2.1, 3.9, 5.5}) {
      const double xj = xi + q * k.h * std::cos(angle), yj = yi + q * k.h * std::sin(angle);
      const auto grad_i_wij = analytic_gradient(k, xi, yi, xj, yj);
      const auto grad_j_wji = analytic_gradient(k, xj, yj, xi, yi);  // the pair seen from j
      // Bitwise opposite: what makes the core's F_ji = −F_ij exact (momentum conserved to round-off).
      EXPECT_EQ(grad_i_wij[0], -grad_j_wji[0]) << K::name << " q=" << q << " angle=" << angle;
      EXPECT_EQ(grad_i_wij[1], -grad_j_wji[1]) << K::name << " q=" << q << " angle=" << angle;
      // Independently of dw_dr_over_r: ∇_iW_ij from differences of W moving i, and −∇_jW_ji from
      // differences of W moving j.
      const double tol = central_difference_error_bound(k.norm, k.h, phi2_max, phi3_max, q, eps);
      const auto fd_i = central_difference_gradient(k, xi, yi, xj, yj, eps);
      const auto fd_j = central_difference_gradient(k, xj, yj, xi, yi, eps);
      for (int c = 0; c < 2; ++c) {
        EXPECT_NEAR(grad_i_wij[c], fd_i[c], tol) << K::name << " q=" << q << " angle=" << angle << " component " << c;
        EXPECT_NEAR(grad_i_wij[c], -fd_j[c], tol) << K::name << " q=" << q << " angle=" << angle << " component " << c;
      }
      // W decreases outward, so ∇_iW_ij points from i towards j: the pressure term pushes i away from j.
      EXPECT_LT(grad_i_wij[0] * (xi - xj) + grad_i_wij[1] * (yi - yj), 0.0) << K::name << " q=" << q;
    }
  }
}
}  // namespace

TEST(Kernels, GradientIsAntisymmetric) {
  check_gradient_antisymmetry_and_finite_difference(WendlandC2Kernel(0.026), 5.0, 15.0);
  check_gradient_antisymmetry_and_finite_difference(CubicSplineKernel(0.026), 2.0, 3.0);
}

TEST(TaitEOS, PressureDensityAndSoundSpeed) {
  const TaitEOS eos{1000.0, 62.6, 7.0};
  EXPECT_DOUBLE_EQ(eos.pressure(1000.0), 0.0);
  EXPECT_NEAR(eos.density(eos.pressure(1012.3)), 1012.3, 1e-9);
  // c² = dP/dρ
  const double rho = 1010.0, e = 1e-4;
  const double dpdrho = (eos.pressure(rho + e) - eos.pressure(rho - e)) / (2 * e);
  EXPECT_NEAR(eos.sound_speed(rho) * eos.sound_speed(rho), dpdrho, 1e-6 * dpdrho);
}

TEST(TaitEOS, InternalEnergyObeysTheFirstLaw) {
  // de/dρ = P/ρ² (dissertation §2.3.6), e(ρ0) = 0, e ≥ 0 on both sides of ρ0 (a minimum at ρ0).
  const TaitEOS eos{1000.0, 50.0, 7.0};
  EXPECT_NEAR(eos.internal_energy(1000.0), 0.0, 1e-12);
  for (double rho : {960.0, 990.0, 1001.0, 1030.0, 1100.0}) {
    const double e = 1e-3;
    const double dedrho = (eos.internal_energy(rho + e) - eos.internal_energy(rho - e)) / (2 * e);
    const double expected = eos.pressure(rho) / (rho * rho);
    EXPECT_NEAR(dedrho, expected, 1e-6 * std::abs(expected) + 1e-9) << "rho=" << rho;
    EXPECT_GE(eos.internal_energy(rho), 0.0);
  }
}
