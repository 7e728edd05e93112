#pragma once
/*---------------------------------------------------------------------------------------------------*\
  lennard_jones — Lennard-Jones-type repulsive boundary particles (Monaghan 1994)

Description
    One line of fixed boundary particles b. Each repels a fluid particle a within r0 with the
    central acceleration (Monaghan 1994, J. Comput. Phys. 110:399, §"boundary forces"; Liu & Liu
    2003, eq. 4.93):
        f_ab = D [ (r0/r)^p1 − (r0/r)^p2 ] r_ab / r²     r ≤ r0
             = 0                                           r > r0
    r_ab = r_a − r_b (boundary → fluid), r = |r_ab|. The bracket vanishes at r = r0 and is positive
    for r < r0 (p1 > p2), so the force is purely repulsive and continuous at the cut-off. Note the
    division by r² (the Fortran's /rr**2), not the `/rr*rr` precedence bug of some C translations.
        Published (default): p1 = 12, p2 = 4 (Monaghan 1994; Liu & Liu 2003).
        Variants: (12, 6) GPUSPH defaults; (4, 2) SWIFT-fork / rainac-sphere / other codes.
        D = 5 g H (Monaghan 1994 for a dam break; GPUSPH 5·g·H_maxfall): D = 0 selects 5·|g|·H with
          H the scenario's fall height (highest initial fluid point above the lowest wall point).
        r0 = the initial particle spacing dx (parameter in units of dx).

    Placement: one line of boundary particles at spacing dx, `offset` = 0.5 dx behind the wall
    curve. With fluid particles starting dx/2 inside the curve, the first fluid row is then exactly
    r0 = dx from its nearest boundary particle, where the force is zero: the tank starts in
    equilibrium with respect to the wall (boundary-formulas §3; the dissertation's "start with no
    fluid particle too close to a wall"). With offset 0 the first row would start at r0/2 with
    D(2^12 − 2^4)/(r0/2) — an explosive start. The container curve (where penetration is counted)
    is then r0/2 in front of the boundary line, deep inside the repulsive range.

    Stiffness and time step (boundary-formulas §3 pitfall 4). Along r the force magnitude is
    g(r) = D[(r0/r)^p1 − (r0/r)^p2]/r, with stiffness k(r) = |g′(r)| = D[(p1+1)(r0/r)^p1 −
    (p2+1)(r0/r)^p2]/r². The core's force criterion dt ≤ 0.25√(h/|a|) includes this acceleration
    but does not bound the stiffness: near r0 the force vanishes while k = D(p1 − p2)/r0² does not,
    and for (12, 4), h = 1.3 dx it lets ω dt = 0.25√(h k/g) reach 1.2 at r = 0.7 r0 and exceed the
    leapfrog stability limit 2 for r < 0.26 r0. This plugin therefore declares
        dt ≤ dt_stiffness_factor / ω_max,   ω_a² = Σ_b k(r_ab),   dt_stiffness_factor = 0.1
    KDK leapfrog is stable for ω dt < 2, but its energy on an oscillator is off by a relative
    (ω dt)²/4 (the shadow-energy difference), and a particle that leaves the LJ range keeps an
    error of that order of its wall-interaction energy. At the acoustic CFL step a wall-adjacent
    particle is stable (ω dt well below 2), but the energy residual of a dam break falls when dt is
    reduced: it is integration error, not an inconsistency. ω dt ≤ 0.1 bounds the per-encounter
    error by 0.25 % and lowers the residual at the cost of more steps; factors 0.5 and 0.2 leave the
    bound inactive or nearly so (measured: docs/plugins/lennard_jones.md). Monaghan 1994
    gives no step rule for the wall force; this is a numerical-accuracy choice, not a physics
    constant, and dt_stiffness_factor = 0.5 is the pure stability guard.

    The force acts on the fluid only (no reaction on the fixed wall): the fluid's momentum changes by
    the wall impulse by design. It is conservative (potential Φ(r) = D[((r0/r)^p1 − 1)/p1 −
    ((r0/r)^p2 − 1)/p2]); the core books its power as wall work. No fluid–wall viscosity (free
    slip), as published; Monaghan 1994 lets the boundary particles into the viscous terms, which
    this core's non-summing markers do not do. Corners: the corner boundary particle sits on the
    mitred corner of the offset curve, at √2 r0 from the corner fluid particle; the force is central
    (along r_ab) so it needs no normal. The force is bumpy along the wall (between two boundary
    particles a fluid particle can come to √(r0² − (dx/2)²) = 0.87 r0 of the wall line before it
    feels anything) — the known drawback that Monaghan–Kos and Monaghan 2005 fix.

Measured
    With the defaults the hydrostatic tank and the dam break lose no particle and none crosses the
    wall; the row next to the wall reads high while the interior field is close to hydrostatic
    (measured: docs/plugins/lennard_jones.md).

Moving walls
    Evaluated in the container's frame (plugins/common/container_frame.hpp) on the position relative
    to the moved wall particles (Monaghan 1994); no velocity enters the force.
    Wall bodies (a piston, gate or flap; plugin_api.hpp WallBody): one boundary line per body,
    `offset` behind its faces inside the solid, placed from the body's shape and carried with it.
    Each body's particles act in that body's frame (container_frame.hpp BodyFrame: the position
    relative to that body), and the forces of all bodies add; the step bound sums ω_a² over the
    boundary particles of every body acting on a. D = 5 g H (H the scenario's fall height) and
    r0 = dx are the same for every body.

Usage
    | parameter           | meaning                                                                                                                                          | unit    | default |
    |---------------------|--------------------------------------------------------------------------------------------------------------------------------------------------|---------|---------|
    | D                   | strength, of the order of the largest velocity squared; 0 = 5 |g| H (Monaghan 1994 dam break)                                                    | m^2/s^2 | 0.0     |
    | p1                  | repulsive exponent (Monaghan 1994: 12; GPUSPH: 12; SWIFT fork: 4)                                                                                | 1       | 12.0    |
    | p2                  | attractive exponent (Monaghan 1994: 4; GPUSPH: 6; SWIFT fork: 2)                                                                                 | 1       | 4.0     |
    | r0                  | cut-off distance (Monaghan 1994: the initial particle spacing)                                                                                   | dx      | 1.0     |
    | offset              | distance of the boundary line behind the wall curve (0.5: first fluid row at r0, zero force at rest)                                             | dx      | 0.5     |
    | spacing             | boundary-particle spacing along the wall                                                                                                         | dx      | 1.0     |
    | dt_stiffness_factor | dt <= factor / omega, omega^2 = sum_b |dg/dr| (leapfrog stable below 2; 0.1 keeps its energy error (omega dt)^2/4 <= 0.25 %); 0 = no extra bound | 1       | 0.1     |

Example
    "boundary": {"name": "lennard_jones", "params": {"p1": 12, "p2": 6}}

Reference
    J. J. Monaghan, "Simulating free surface flows with SPH", Journal of Computational Physics
    110(2):399–406, 1994, doi:10.1006/jcph.1994.1034 (boundary force, D = 5gH, p1 = 12, p2 = 4);
    G. R. Liu, M. B. Liu, "Smoothed Particle Hydrodynamics: a meshfree particle method", World
    Scientific, 2003, eq. 4.93.
\*---------------------------------------------------------------------------------------------------*/
#include <algorithm>
#include <cmath>
#include <vector>

#include "wallbench/plugins/common/wall_markers.hpp"
#include "wallbench/plugin_api.hpp"
#include "wallbench/plugins/common/container_frame.hpp"

namespace wallbench::plugins {

class LennardJones final : public BoundaryTreatment {
 public:
  explicit LennardJones(const ParameterSet& params);
  static PluginInfo info();

  unsigned stages() const override { return kStageWallTerms | (dt_factor_ > 0.0 ? kStageTimeStep : 0u); }
  void setup(const SetupContext& ctx, WallParticles& wall) override;
  void add_wall_terms(const StepContext& ctx, const FluidParticles& fluid, WallParticles& wall, WallTerms& out) override;
  double max_time_step(const StepContext& ctx, const FluidParticles& fluid) const override;
  // The run's largest ω·dt (a summary figure) is the only state beyond the markers.
  nlohmann::json save_state() const override { return {{"max_omega_dt", max_omega_dt_}}; }
  void load_state(const nlohmann::json& state) override { max_omega_dt_ = state.at("max_omega_dt"); }
  nlohmann::json run_summary() const override;

  // g(r)/r: the factor multiplying r_ab, D[(r0/r)^p1 − (r0/r)^p2]/r² for 0 < r ≤ r0, else 0.
  static double factor(double r, double r0, double D, double p1, double p2) {
    if (!(r > 0.0) || r > r0) return 0.0;
    const double s = r0 / r;
    return D * (std::pow(s, p1) - std::pow(s, p2)) / (r * r);
  }
  // k(r) = |dg/dr| = D[(p1+1)(r0/r)^p1 − (p2+1)(r0/r)^p2]/r² for 0 < r ≤ r0, else 0.
  static double stiffness(double r, double r0, double D, double p1, double p2) {
    if (!(r > 0.0) || r > r0) return 0.0;
    const double s = r0 / r;
    return std::abs(D * ((p1 + 1.0) * std::pow(s, p1) - (p2 + 1.0) * std::pow(s, p2)) / (r * r));
  }

 private:
  double D_param_, p1_, p2_, r0_dx_, offset_, spacing_, dt_factor_;
  double D_ = 0.0, r0_ = 0.0;          // resolved
  mutable double max_omega_dt_ = 0.0;  // largest ω_max·dt of the core's criteria (diagnostic)
  // Per wall body (0: the container, then the scenario's bodies): its boundary line in its own frame.
  std::vector<common::WallMarkers> markers_;
  mutable std::vector<double> w2_;  // ω_a² per fluid particle, summed over the bodies
  // The fixed-wall terms and stiffness of one body's boundary particles; a moving body runs them in
  // its frame (common/container_frame.hpp BodyFrame).
  void fixed_wall_terms(const StepContext& ctx, const FluidParticles& fluid, WallTerms& out, std::size_t body);
  void fixed_wall_stiffness(const FluidParticles& fluid, std::size_t body, double* w2) const;
  mutable common::BodyFrame frame_;  // a moving body's frame (common/container_frame.hpp)
};

}  // namespace wallbench::plugins
