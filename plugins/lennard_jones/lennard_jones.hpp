#pragma once
/*---------------------------------------------------------------------------------------------------*\
  lennard_jones — Lennard-Jones-type repulsive boundary particles (Monaghan 1994)

Description
    One line of fixed boundary particles b. Each repels a fluid particle a within r0 with the
    central acceleration (Monaghan 1994, J. Comput. Phys. 110:399, §"boundary forces"; Liu & Liu
    2003, eq. 4.93):
        f_ab = D [ (r0/r)^p1 − (r0/r)^p2 ] r_ab / r²     r ≤ r0
             = 0                                           r > r0
    r_ab = r_a − r_b (boundary → fluid), r = |r_ab|: purely repulsive for p1 > p2, continuous at the
    cut-off; the division is by r² (the Fortran's /rr**2).
        Published (default): p1 = 12, p2 = 4 (Monaghan 1994; Liu & Liu 2003). Variants: (12, 6)
          GPUSPH; (4, 2) SWIFT-fork and other codes.
        D = 5 g H (Monaghan 1994 for a dam break): D = 0 selects 5·|g|·H, H the scenario's fall height.
        r0 = the initial particle spacing dx.
    The boundary line sits offset = 0.5 dx behind the wall curve, so the first fluid row starts at
    r = r0, where the force is zero. The force is conservative, Φ(r) = D[((r0/r)^p1 − 1)/p1 −
    ((r0/r)^p2 − 1)/p2], acts on the fluid only, with no fluid–wall viscosity (free slip). The core's
    force criterion does not bound its stiffness k(r) = D[(p1+1)(r0/r)^p1 − (p2+1)(r0/r)^p2]/r², so
    the plugin declares dt ≤ dt_stiffness_factor/ω_max, ω_a² = Σ_b k(r_ab) (a numerical-accuracy
    choice: Monaghan 1994 gives no step rule for the wall force). The placement, the stiffness
    analysis, the corners, and the measured figures: docs/plugins/lennard_jones.md.

Moving walls
    Evaluated in the container's frame (plugins/common/container_frame.hpp) on the position relative
    to the moved wall particles; no velocity enters the force. Wall bodies: one boundary line per body,
    each acting in its body's frame (BodyFrame), the forces adding (docs/plugins/lennard_jones.md).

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
