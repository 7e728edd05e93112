#pragma once
/*---------------------------------------------------------------------------------------------------*\
  monaghan_kos — Monaghan & Kos repulsive boundary particles (SPHysics "Repulsive BC", iBC = 1)

Description
    One line of fixed boundary particles (BPs) on the wall, spaced like the fluid. Each BP pushes a
    water particle (WP) along the BP's normal with a force per unit mass (SPHysics v2.2 guide,
    eqs. 2.12–2.18, the Rogers & Dalrymple 2008 form of Monaghan & Kos 1999):
        f = n · R(ψ) · P(ξ) · ε(z, u⊥)                                  (2.12)
        ψ = (r_WP − r_BP)·n   (normal distance),  ξ = (r_WP − r_BP)·t  (tangential offset)
        q = ψ/(2h),  R(ψ) = A (1/√q)(1 − q)  for 0 < q < 1               (2.13)
        A = A_factor · c_i²/h,  A_factor = 0.01, c_i the WP's sound speed (2.14)
        P(ξ): sphysics_pi    ½[1 + cos(π|ξ|/Δb)]  for |ξ| < Δb    (DEFAULT: dissertation §5.1.1 and
                                                                   SPHysics monaghanBC_2D.f)
              published_2pi  ½[1 + cos(2πξ/Δb)]  for |ξ| ≤ Δb/2   (SPHysics guide eq. 2.15)
        ε(z, u⊥) = ε(z) + ε(u⊥)                                          (2.16)
        ε(z) = eps_z_min (z ≥ 0); |z/h0| + eps_z_min (−h0 ≤ z < 0); 1 (|z/h0| > 1)   (2.17)
        ε(u⊥) = 0 (u⊥ > 0); eps_u_factor |u⊥|/c0, capped at 1 (u⊥ ≤ 0)             (2.18)
        u⊥ = (v_WP − v_BP)·n  (v_BP = 0: fixed wall)
    z is the BP's elevation above the still-water level h0 = h_swl (0: the fall height H). The π
    profile is the default because only it sums to 1 between neighbouring BPs (the guide's printed
    2π vanishes midway between them, where a box's first row sits). No force for ψ ≤ 0, as
    published. The force acts on the fluid only; free slip unless visc_wall > 0, the SPHysics wall
    friction (celij_BC_Monaghan_2D.f):
        a_WP += V_WP ν_wall (r_ab·∇_a W_ab)/(r² + η²) v_ab,  V_WP = m/ρ, η = eta_factor·h
    The choice of profile, the variants not implemented, the time step, the corners and the
    measured figures: docs/plugins/monaghan_kos.md.

Moving walls
    Evaluated in the container's frame (plugins/common/container_frame.hpp): the BPs move and turn
    with the wall; u⊥ = (v_i − v_b)·n is the relative normal velocity (SPHysics 2D movingPaddle_2D.f
    and monaghanBC_2D.f). Wall bodies: one BP line per body, each acting in its body's frame
    (BodyFrame), the terms adding (docs/plugins/monaghan_kos.md "Moving walls").

Usage
    | parameter    | meaning                                                                                                                                                                                                                                         | unit  | default     |
    |--------------|-------------------------------------------------------------------------------------------------------------------------------------------------------------------------------------------------------------------------------------------------|-------|-------------|
    | A_factor     | A = A_factor c_i^2 / h (SPHysics guide eq. 2.14)                                                                                                                                                                                                | 1     | 0.01        |
    | p_profile    | tangential profile: sphysics_pi = 1/2[1+cos(pi|xi|/db)], |xi| < db (dissertation 5.1.1, monaghanBC_2D.f; sums to 1 between neighbours); published_2pi = 1/2[1+cos(2 pi xi/db)], |xi| <= db/2 (SPHysics guide eq. 2.15, zero midway between BPs) | -     | sphysics_pi |
    | eps_u_factor | eps(u_perp) = factor |u_perp|/c0 when approaching (guide eq. 2.18: 20; monaghanBC_2D.f: 40)                                                                                                                                                     | 1     | 20.0        |
    | eps_z_min    | eps(z) above the still-water level (guide eq. 2.17)                                                                                                                                                                                             | 1     | 0.02        |
    | h_swl        | still-water level h0 above the container's lowest point (guide eq. 2.17); 0 = the fall height H (dam break: initial column height)                                                                                                              | m     | 0.0         |
    | offset       | distance of the BP line behind the wall curve (SPHysics: BPs on the wall)                                                                                                                                                                       | dx    | 0.0         |
    | spacing      | BP spacing db along the wall (SPHysics: the fluid spacing)                                                                                                                                                                                      | dx    | 1.0         |
    | visc_wall    | SPHysics wall friction nu_wall (celij_BC_Monaghan_2D.f); 0 = off, free slip as published                                                                                                                                                        | m^2/s | 0.0         |

Example
    "boundary": {"name": "monaghan_kos", "params": {"p_profile": "sphysics_pi", "eps_u_factor": 40}}

Reference
    J. J. Monaghan, A. Kos, "Solitary waves on a Cretan beach", J. Waterway, Port, Coastal and Ocean
    Engineering 125(3):145–154, 1999. In the form of B. D. Rogers, R. A. Dalrymple, "SPH modeling of
    tsunami waves", Advanced Numerical Models for Simulating Tsunami Waves and Runup, World
    Scientific, 2008, as printed in the SPHysics v2.2 user guide (Gómez-Gesteira, Rogers, Crespo,
    Dalrymple, Narayanaswamy, Dominguez), §2.4, eqs. 2.12–2.18; code variant SPHysics 2D
    monaghanBC_2D.f, celij_BC_Monaghan_2D.f.
\*---------------------------------------------------------------------------------------------------*/
#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "wallbench/plugins/common/wall_markers.hpp"
#include "wallbench/plugin_api.hpp"
#include "wallbench/plugins/common/container_frame.hpp"

namespace wallbench::plugins {

class MonaghanKos final : public BoundaryTreatment {
 public:
  enum class Profile { published_2pi, sphysics_pi };

  explicit MonaghanKos(const ParameterSet& params);
  static PluginInfo info();

  unsigned stages() const override { return kStageWallTerms; }
  void setup(const SetupContext& ctx, WallParticles& wall) override;
  void add_wall_terms(const StepContext& ctx, const FluidParticles& fluid, WallParticles& wall, WallTerms& out) override;
  nlohmann::json run_summary() const override;

  // The tangential profile P(ξ) (guide eq. 2.15 or monaghanBC_2D.f), Δb the spacing on ξ's side.
  static double profile(Profile p, double xi, double db) {
    const double a = xi < 0 ? -xi : xi;
    if (p == Profile::published_2pi) return a <= 0.5 * db ? 0.5 * (1.0 + std::cos(2.0 * M_PI * a / db)) : 0.0;
    return a < db ? 0.5 * (1.0 + std::cos(M_PI * a / db)) : 0.0;
  }
  // R(ψ) = A (1/√q)(1 − q), q = ψ/(2h), for 0 < q < 1 (guide eq. 2.13); 0 otherwise.
  static double normal_profile(double psi, double h, double A) {
    if (!(psi > 0.0)) return 0.0;
    const double q = psi / (2.0 * h);
    return q < 1.0 ? A * (1.0 - q) / std::sqrt(q) : 0.0;
  }
  // ε(z) of guide eq. 2.17, z = elevation − h0: eps_min above the still-water level h0, |z/h0| +
  // eps_min down to z = −h0, 1 below. As published ε jumps from 1 + eps_min to 1 at z = −h0 — and
  // with h0 the fall height above the lowest point, a flat tank bottom lies exactly there. Depths
  // within 1e-9 h0 of it count as on it, so round-off of the elevation (a turned tank: 10⁻¹⁶ m) cannot
  // put some bottom markers on one side of the jump and some on the other, which made a 30°-turned
  // run differ from the upright one by 0.9 dx.
  static double eps_depth(double z, double h0, double eps_min) {
    if (z >= 0.0) return eps_min;
    double d = -z / h0;
    if (std::abs(d - 1.0) <= 1e-9) d = 1.0;
    return d > 1.0 ? 1.0 : d + eps_min;
  }
  // ε(u⊥) of guide eq. 2.18.
  static double eps_velocity(double u_perp, double c0, double factor) {
    if (u_perp > 0.0) return 0.0;
    return std::min(1.0, factor * (-u_perp) / c0);
  }

 private:
  double A_factor_, eps_u_factor_, eps_z_min_, h_swl_param_, offset_, spacing_, visc_wall_;
  Profile profile_;
  std::string profile_name_;
  double h_swl_ = 0.0;  // resolved still-water level (m)
  // Per wall body (0: the container, then the scenario's bodies): its BP line in its own frame and
  // ε(z) per BP (fixed with the BP).
  std::vector<common::WallMarkers> markers_;
  std::vector<std::vector<double>> eps_z_;
  // The fixed-wall terms of one body's BPs; a moving body runs them in its frame
  // (common/container_frame.hpp BodyFrame).
  void fixed_wall_terms(const StepContext& ctx, const FluidParticles& fluid, WallTerms& out, std::size_t body);
  common::BodyFrame frame_;  // a moving body's frame (common/container_frame.hpp)
};

}  // namespace wallbench::plugins
