#pragma once
/*---------------------------------------------------------------------------------------------------*\
  monaghan_2005 — Monaghan's (2005) boundary force: kernel-shaped normal profile, linear tangential
  profile, mass factor

Description
    One line of fixed boundary particles k on the wall. Each pushes a fluid particle a along the
    boundary particle's inward normal n_k with the acceleration (Monaghan 2005, boundary-force
    section; as implemented in PySPH pysph/sph/boundary_equations.py, MonaghanBoundaryForce):
        f_a = [m_k/(m_a + m_k)] Γ(y) χ(x) n_k
        y = r_ak·n_k (normal distance),  x = r_ak·t_k (tangential offset),  q = y/h
        Γ(y) = (β/y) F(q),  β = beta_factor · c_a²,  beta_factor = 0.02
        F(q) = 2/3             0 < q ≤ 2/3
               2q(1 − 3q/4)    2/3 < q ≤ 1
               ½(2 − q)²       1 < q ≤ 2
               0               otherwise
        χ(x) = 1 − |x|/Δp  for |x| ≤ Δp, else 0
    The hats of neighbouring boundary particles sum to 1, so a particle sliding along the wall feels
    a constant force (the point of the method against Lennard-Jones). y ≤ 0 gets no force. Boundary
    particles on the wall curve (offset 0) at the fluid spacing, m_k = mass_ratio · m_fluid (factor ½).
    The 1/y layer is stiff, so the plugin bounds the step as lennard_jones does (its own bound:
    Monaghan 2005 states none):
        dt ≤ dt_stiffness_factor / max_a ω_a,   ω_a² = Σ_k [m_k/(m_a + m_k)] χ(x) |dΓ/dy|
    The force acts on the fluid only; no fluid–wall viscosity (free slip), as published. Corners,
    re-entrant corners, the step bound's derivation, and where the figures are:
    docs/plugins/monaghan_2005.md.

Moving walls
    Evaluated in the container's frame (plugins/common/container_frame.hpp): the force depends only on
    the position relative to the moved boundary particles and their turned normals. Wall bodies: one
    boundary line per body, each acting in its body's frame (BodyFrame), the forces adding
    (docs/plugins/monaghan_2005.md).

Usage
    | parameter           | meaning                                                                                                                                                                                                                   | unit | default |
    |---------------------|---------------------------------------------------------------------------------------------------------------------------------------------------------------------------------------------------------------------------|------|---------|
    | beta_factor         | beta = beta_factor c_a^2 (Monaghan 2005; PySPH MonaghanBoundaryForce)                                                                                                                                                     | 1    | 0.02    |
    | mass_ratio          | boundary-particle mass m_k in units of the fluid particle mass (same mass: factor 1/2)                                                                                                                                    | 1    | 1.0     |
    | offset              | distance of the boundary line behind the wall curve (0: on the wall)                                                                                                                                                      | dx   | 0.0     |
    | spacing             | boundary-particle spacing dp along the wall (chi support)                                                                                                                                                                 | dx   | 1.0     |
    | dt_stiffness_factor | dt <= factor / omega, omega^2 = sum_k m_k/(m_a+m_k) chi |dGamma/dy| (the 1/y layer of Gamma; leapfrog stable below 2, 0.1 as lennard_jones); 0 = no extra bound (then a particle can step over the 1/y layer in one step) | 1    | 0.1     |

Example
    "boundary": {"name": "monaghan_2005", "params": {"beta_factor": 0.01}}

Reference
    J. J. Monaghan, "Smoothed particle hydrodynamics", Reports on Progress in Physics
    68(8):1703–1759, 2005, doi:10.1088/0034-4885/68/8/R01 (boundary forces; section number not verified here); as implemented
    in PySPH (P. Ramachandran et al., pysph/sph/boundary_equations.py, MonaghanBoundaryForce).
\*---------------------------------------------------------------------------------------------------*/
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include "wallbench/plugins/common/wall_markers.hpp"
#include "wallbench/plugins/common/monaghan_2005_profile.hpp"
#include "wallbench/plugin_api.hpp"
#include "wallbench/plugins/common/container_frame.hpp"

namespace wallbench::plugins {

class Monaghan2005 final : public BoundaryTreatment {
 public:
  explicit Monaghan2005(const ParameterSet& params);
  static PluginInfo info();

  unsigned stages() const override { return kStageWallTerms | (dt_factor_ > 0.0 ? kStageTimeStep : 0u); }
  void setup(const SetupContext& ctx, WallParticles& wall) override;
  void add_wall_terms(const StepContext& ctx, const FluidParticles& fluid, WallParticles& wall, WallTerms& out) override;
  double max_time_step(const StepContext& ctx, const FluidParticles& fluid) const override;
  // The run's largest ω·dt (a summary figure) is the only state beyond the markers.
  nlohmann::json save_state() const override { return {{"max_omega_dt", max_omega_dt_}}; }
  void load_state(const nlohmann::json& state) override { max_omega_dt_ = state.at("max_omega_dt"); }
  nlohmann::json run_summary() const override;

  // F(q) and Γ(y) of Monaghan (2005): plugins/common/monaghan_2005_profile.hpp.
  static double F(double q) { return monaghan2005::F(q); }
  static double Gamma(double y, double h, double beta) { return monaghan2005::Gamma(y, h, beta); }
  // χ(x) = 1 − |x|/Δp for |x| ≤ Δp.
  static double chi(double x, double dp) {
    const double a = std::abs(x);
    return a <= dp ? 1.0 - a / dp : 0.0;
  }

 private:
  bool law_geometry(std::size_t body, std::uint32_t b, double dx, double dy, double& y, double& x, double& dp, double& ex,
                    double& ey) const;

  double beta_factor_, mass_ratio_, offset_, spacing_, dt_factor_;
  // Per wall body (0: the container, then the scenario's bodies): its boundary line in its own
  // frame, and per boundary particle whether it is on a re-entrant corner.
  std::vector<common::WallMarkers> markers_;
  std::vector<std::vector<char>> reentrant_;
  std::size_t reentrant_count_ = 0;  // over all bodies
  mutable double max_omega_dt_ = 0.0;
  mutable std::vector<double> w2_;  // ω_a² per fluid particle, summed over the bodies
  // The fixed-wall terms and stiffness of one body's boundary particles; a moving body runs them in
  // its frame (common/container_frame.hpp BodyFrame).
  void fixed_wall_terms(const StepContext& ctx, const FluidParticles& fluid, WallTerms& out, std::size_t body);
  void fixed_wall_stiffness(const StepContext& ctx, const FluidParticles& fluid, std::size_t body, double* w2) const;
  mutable common::BodyFrame frame_;  // a moving body's frame (common/container_frame.hpp)
};

}  // namespace wallbench::plugins
