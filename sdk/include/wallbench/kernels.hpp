#pragma once
// Smoothing kernels in 2D, R = r/h (support 2h for both).
//  - Cubic B-spline, Monaghan & Lattanzio (1985); dissertation eq. 4.30, α_d = 15/(7πh²).
//  - Wendland C2, Wendland (1995); 2D normalisation 7/(4πh²) on support 2h (as in DualSPHysics/PySPH).
// Each kernel is a small value type with inline w(r) and dw_dr(r) so that the core can be
// templated on it: no virtual call or branch on the kernel type inside a pair loop.
#include <algorithm>
#include <cmath>
#include <string>

#include "wallbench/lanes.hpp"

namespace wallbench {

struct CubicSplineKernel {
  static constexpr const char* name = "cubic_spline";
  double h, inv_h, norm;  // norm = 15/(7π h²)
  explicit CubicSplineKernel(double h_) : h(h_), inv_h(1.0 / h_), norm(15.0 / (7.0 * M_PI * h_ * h_)) {}
  double support() const { return 2.0 * h; }
  double w(double r) const {
    const double q = r * inv_h;
    if (q < 1.0) return norm * (2.0 / 3.0 - q * q + 0.5 * q * q * q);
    if (q < 2.0) {
      const double t = 2.0 - q;
      return norm * t * t * t / 6.0;
    }
    return 0.0;
  }
  // dW/dr
  double dw_dr(double r) const {
    const double q = r * inv_h;
    if (q < 1.0) return norm * inv_h * (-2.0 * q + 1.5 * q * q);
    if (q < 2.0) {
      const double t = 2.0 - q;
      return -norm * inv_h * 0.5 * t * t;
    }
    return 0.0;
  }
  // W′(r)/r, the factor of ∇_iW_ij = x_ij W′/r, for any r ≥ 0 (zero beyond the support), with
  // selects instead of branches, for a double or a group of lanes (lanes.hpp): the vectorised pair
  // loops also visit candidates outside the support.
  template <class T>
  T dw_dr_over_r(T r) const {
    const T q = r * inv_h;
    const double k = norm * inv_h * inv_h;
    const T inner = k * (-2.0 + 1.5 * q);
    const T t = lanes::max(2.0 - q, 0.0), outer = -k * 0.5 * t * t / lanes::max(q, 1.0);
    return lanes::select(q < 1.0, inner, outer);
  }
};

struct WendlandC2Kernel {
  static constexpr const char* name = "wendland_c2";
  double h, inv_h, norm;  // norm = 7/(4π h²); W = norm (1 − q/2)⁴ (2q + 1), q ∈ [0, 2]
  explicit WendlandC2Kernel(double h_) : h(h_), inv_h(1.0 / h_), norm(7.0 / (4.0 * M_PI * h_ * h_)) {}
  double support() const { return 2.0 * h; }
  double w(double r) const {
    const double q = r * inv_h;
    if (q >= 2.0) return 0.0;
    const double t = 1.0 - 0.5 * q, t2 = t * t;
    return norm * t2 * t2 * (2.0 * q + 1.0);
  }
  double dw_dr(double r) const {
    const double q = r * inv_h;
    if (q >= 2.0) return 0.0;
    const double t = 1.0 - 0.5 * q;
    return norm * inv_h * (-5.0 * q) * t * t * t;  // d/dq[(1−q/2)⁴(2q+1)] = −5q(1−q/2)³
  }
  // W′(r)/r = −5 norm/h² (1 − q/2)³ for any r ≥ 0 (zero beyond the support): no division and no
  // branch, for a double or a group of lanes (lanes.hpp): the vectorised pair loops also visit
  // candidates outside the support.
  template <class T>
  T dw_dr_over_r(T r) const {
    const T t = lanes::max(1.0 - 0.5 * (r * inv_h), 0.0);
    return -5.0 * norm * inv_h * inv_h * t * t * t;
  }
};

// Runtime description of the kernel chosen by the scenario, with the same inline interface. The
// branch on `type` is taken once per call, not per treatment; plugins that need W in their own
// pair loops (Ferrari's mirrored particles) can call this or switch once to the concrete type.
struct Kernel {
  enum class Type { cubic_spline, wendland_c2 } type = Type::wendland_c2;
  double h = 0.0;
  double support() const { return 2.0 * h; }
  double w(double r) const { return type == Type::cubic_spline ? CubicSplineKernel(h).w(r) : WendlandC2Kernel(h).w(r); }
  double dw_dr(double r) const { return type == Type::cubic_spline ? CubicSplineKernel(h).dw_dr(r) : WendlandC2Kernel(h).dw_dr(r); }
  double dw_dr_over_r(double r) const {
    return type == Type::cubic_spline ? CubicSplineKernel(h).dw_dr_over_r(r) : WendlandC2Kernel(h).dw_dr_over_r(r);
  }
  std::string name() const { return type == Type::cubic_spline ? "cubic_spline" : "wendland_c2"; }
  // Calls f(concrete_kernel) once, so a loop can be instantiated for the concrete kernel type.
  template <class F>
  decltype(auto) visit(F&& f) const {
    if (type == Type::cubic_spline) return f(CubicSplineKernel(h));
    return f(WendlandC2Kernel(h));
  }
};

}  // namespace wallbench
