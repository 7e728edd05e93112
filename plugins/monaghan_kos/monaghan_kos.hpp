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
    Δb is the BP spacing on the side of ξ (Δb_next for ξ > 0, Δb_prev otherwise), as in
    monaghanBC_2D.f. z is the elevation of the BP above the still-water level h0 = h_swl, measured
    from the container's lowest point along −g (the guide does not say whose z; the code uses
    z_BP, which keeps ε(z) a fixed property of each BP). h_swl = 0 selects the scenario's fall
    height H (the initial column height of a dam break, which has no still water; boundary-formulas
    §1.3 pitfall 2).

    Published form vs. variants. The sources disagree on P and the paper itself (Monaghan & Kos
    1999) could not be checked (boundary-formulas §10, open item 1). Two published texts exist:
    the source dissertation (§5.1.1, restating Monaghan & Kos) gives P(x) = ½[1 + cos(πx/Δp)] for
    x < Δp, and the SPHysics guide prints 2π (eq. 2.15) while saying P is "chosen so that a water
    particle experiences a constant repulsive force as it travels parallel to the wall". Only the π
    form has that property: P(ξ) + P(Δb − ξ) = 1 exactly [DERIVED, boundary-formulas §1.2]. The 2π
    form's support can only be |ξ| ≤ Δb/2 (beyond it the cosine rises back to 1), so the summed
    profile ½[1 + cos(2πξ/Δb)] VANISHES midway between two BPs — and on a box filled on the dx
    lattice every first-row particle sits exactly at such a midpoint. So the default is the π form
    of the dissertation and the SPHysics code (the form consistent with the stated intent of the
    published method); the guide's printed 2π is the variant "published_2pi", kept so that its
    failure can be measured (measured: docs/plugins/monaghan_kos.md).
      - ε(u⊥) factor: 20 (guide eq. 2.18, default) vs 40 (monaghanBC_2D.f).
      - Not implemented from the code (not in the published form): A's extra term for separating
        motion and the (10/coef)² scaling of A, dyn_head (zero for a fixed wall anyway), the
        angular-momentum-correction variant (monaghanBC_AngMomCorrection_2D.f).

    No force for ψ ≤ 0, as published: a WP that reaches the BP line is not pushed back, so with
    the BPs on the container curve (offset 0, SPHysics' layout) a particle counted as outside is
    lost for good (boundary-formulas §1.3 pitfall 3). R ∝ q^(−1/2) is mildly stiff; the core's
    force criterion dt ≤ 0.25√(h/|a|) (|a| includes this wall term) keeps ω dt = 0.25√(h|R′|/R)
    = 0.25√(h/(2ψ)) below 2 for ψ > h/128, so no extra time-step bound is declared.

    Corners: the corner BP carries the bisector normal (45° in a box); a WP in the corner is pushed
    along the diagonal by it and along the wall normals by the BPs next to it.

    Momentum: the force acts on the fluid only (no reaction on the fixed wall), so the fluid's
    momentum changes by the wall impulse by design. No fluid–wall viscosity (free slip) unless
    visc_wall > 0, the SPHysics wall friction (celij_BC_Monaghan_2D.f):
        a_WP += V_WP ν_wall (r_ab·∇_a W_ab)/(r² + η²) v_ab,  V_WP = m/ρ, η = eta_factor·h,
    summed over the BPs within the kernel support.

Measured
    With the default sphysics_pi profile the hydrostatic tank and the dam break lose no particle;
    with published_2pi both lose particles: the bottom row sits at the P = 0 midpoints and falls
    through. The row next to the wall reads high while the interior field is close to hydrostatic
    (measured: docs/plugins/monaghan_kos.md).

Moving walls
    Evaluated in the container's frame (plugins/common/container_frame.hpp): the BPs move and turn
    with the wall, and the approach factor uses the relative normal velocity u⊥ = (v_i − v_b)·n
    (SPHysics 2D movingPaddle_2D.f and monaghanBC_2D.f, which recompute n and t after each move).
    Wall bodies (a piston, gate or flap; plugin_api.hpp WallBody): one BP line per body on its
    faces (`offset` behind them is into the solid), placed from the body's shape and carried with
    it, as SPHysics moves a paddle's own BPs. Each body's BPs act with the fixed-wall law in that
    body's frame (container_frame.hpp BodyFrame: ψ, ξ and u⊥ relative to that body), and the terms
    of all bodies add. ε(z) of a body's BP takes z as for the container's: the BP's elevation above
    the container's lowest point along −g at t = 0, against the same h0, fixed with the BP. A body's
    corners are re-entrant seen from the fluid (a plate's are 270°); its corner BP carries the
    bisector normal as any corner BP does. A, h0 and c0 are the scenario's, the same for every body.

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
