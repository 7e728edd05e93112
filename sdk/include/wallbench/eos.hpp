#pragma once
// Tait equation of state (Batchelor 1967; Monaghan 1994 for SPH): P = B[(ρ/ρ0)^γ − 1], B = c0²ρ0/γ,
// with the specific internal energy that makes it a barotropic fluid: de = (P/ρ²) dρ (first law,
// dissertation §2.3.6). Closed form, e(ρ0) = 0:
//     e(ρ) = B/ρ0 · [ (ρ/ρ0)^(γ−1)/(γ−1) + ρ0/ρ − γ/(γ−1) ]
// (check: de/dρ = B/ρ0 [ (ρ/ρ0)^(γ−2)/ρ0 − ρ0/ρ² ] = B[(ρ/ρ0)^γ − 1]/ρ² = P/ρ²).
// Optional background pressure χ (Adami, Hu & Adams 2012, eq. 28; `physics.background_pressure`,
// default 0): P = B[(ρ/ρ0)^γ − 1] + χ, and e(ρ) gains χ (1/ρ0 − 1/ρ) (de/dρ = χ/ρ²). With χ = 0
// every value is bit-identical to the form without it (x + 0 = x).
#include <cmath>

namespace wallbench {

struct TaitEOS {
  double rho0 = 1000.0;
  double c0 = 10.0;
  double gamma = 7.0;
  double background = 0.0;  // χ (Pa)
  double B() const { return c0 * c0 * rho0 / gamma; }

  double pressure(double rho) const {
    const double r = rho / rho0;
    return B() * (pow_gamma(r) - 1.0) + background;
  }
  // Local sound speed c = √(dP/dρ) = c0 (ρ/ρ0)^((γ−1)/2).
  double sound_speed(double rho) const {
    const double r = rho / rho0;
    if (gamma == 7.0) return c0 * r * r * r;  // the common case without pow()
    return c0 * std::pow(r, 0.5 * (gamma - 1.0));
  }
  // Specific internal energy e(ρ) with e(ρ0) = 0.
  double internal_energy(double rho) const {
    const double r = rho / rho0, g1 = gamma - 1.0;
    return B() / rho0 * (std::pow(r, g1) / g1 + 1.0 / r - gamma / g1) + background * (1.0 / rho0 - 1.0 / rho);
  }
  // Inverse of the Tait part: the density whose pressure above the background is p (so the
  // density of a full pressure P is density(P − χ); hydrostatic callers pass ρ0 g depth).
  double density(double p) const { return rho0 * std::pow(p / B() + 1.0, 1.0 / gamma); }

  // The same pressure and sound speed with the constants folded once (B, 1/ρ0), for the
  // integrator's per-particle loops: no division, and for γ = 7 (kSeven, chosen once per loop by
  // `seven`) no pow(), so the loops vectorise. They agree with pressure() and sound_speed() to a
  // few ulp (ρ·(1/ρ0) for ρ/ρ0).
  struct Folded {
    double B, inv_rho0, c0, gamma;
    bool seven;
    double background;
    template <bool kSeven>
    double pressure(double rho) const {
      const double r = rho * inv_rho0;
      if constexpr (kSeven) {
        const double r2 = r * r, r3 = r2 * r;
        return B * (r3 * r3 * r - 1.0) + background;
      }
      return B * (std::pow(r, gamma) - 1.0) + background;
    }
    template <bool kSeven>
    double sound_speed(double rho) const {
      const double r = rho * inv_rho0;
      if constexpr (kSeven) return c0 * r * r * r;
      return c0 * std::pow(r, 0.5 * (gamma - 1.0));
    }
  };
  Folded folded() const { return Folded{B(), 1.0 / rho0, c0, gamma, gamma == 7.0, background}; }

 private:
  double pow_gamma(double r) const {
    if (gamma == 7.0) {
      const double r2 = r * r, r3 = r2 * r;
      return r3 * r3 * r;
    }
    return std::pow(r, gamma);
  }
};

}  // namespace wallbench
