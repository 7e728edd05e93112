#pragma once
/*---------------------------------------------------------------------------------------------------*\
  monaghan_2005 — Monaghan's (2005) boundary force: kernel-shaped normal profile, linear tangential
  profile, mass factor

Description
    One line of fixed boundary particles k on the wall. Each pushes a fluid particle a along the
    boundary particle's inward normal n_k with the acceleration (Monaghan 2005, boundary-force section; as implemented
    in PySPH pysph/sph/boundary_equations.py, MonaghanBoundaryForce):
        f_a = [m_k/(m_a + m_k)] Γ(y) χ(x) n_k
        y = r_ak·n_k (normal distance),  x = r_ak·t_k (tangential offset),  q = y/h
        Γ(y) = (β/y) F(q),  β = beta_factor · c_a²,  beta_factor = 0.02
        F(q) = 2/3             0 < q ≤ 2/3
               2q(1 − 3q/4)    2/3 < q ≤ 1
               ½(2 − q)²       1 < q ≤ 2
               0               otherwise
        χ(x) = 1 − |x|/Δp  for |x| ≤ Δp, else 0
    F is continuous (2/3 at q = 2/3, ½ at q = 1, 0 at q = 2) and χ is a hat function: two
    neighbouring boundary particles give χ(x) + χ(Δp − x) = 1, so a particle sliding parallel to
    the wall feels a constant force (the point of the method against Lennard-Jones). Δp is taken
    on the side of x (the spacing to the next boundary particle for x > 0, to the previous one
    otherwise) so that the hat functions still sum to 1 where the arc-length sampling makes the
    last gap of a side shorter; on uniform spacing it is PySPH's single `deltap`.

    y ≤ 0 (a particle on or behind the wall line) gets no force; y > 0 is tested before dividing by
    y (PySPH computes β/y first and gets 0·∞ = NaN at y = 0; boundary-formulas §2.1 pitfall).
    Time step. Γ = (2/3)β/y next to the wall (q ≤ 2/3) is a logarithmic potential, (2/3)β ln(y0/y):
    impermeable in continuous time, but with stiffness |dΓ/dy| = (2/3)β/y², ω = √((2/3)β/2)/y for one
    same-mass boundary particle. The core's force criterion dt ≤ 0.25√(h/|a|) gives only
    ω dt = 0.25√(h/y), above 2 for y < h/64, and it reads |a| of the previous step; a fast particle
    (a splash at a few m/s) therefore steps over the 1/y layer in one step and is not pushed back
    (y ≤ 0: no force). So the plugin bounds the step like lennard_jones:
        dt ≤ dt_stiffness_factor / max_a ω_a,   ω_a² = Σ_k [m_k/(m_a + m_k)] χ(x) |dΓ/dy|,
        dΓ/dy = β [F′(q)/(h y) − F(q)/y²]   (derived from Γ above; = −(2/3)β/y² for q ≤ 2/3)
    dt_stiffness_factor = 0.1 (leapfrog is stable below 2; 0.1 keeps the step's energy error
    (ω dt)²/4 ≤ 0.25 %). The step shrinks only while a particle is inside the 1/y layer
    (ω dt = 0.1 ⇒ dt ∝ y). Monaghan (2005) states no boundary-specific step; the bound is this
    plugin's, 0 switches it off (the core's criteria alone).

    Boundary particles are on the wall curve (offset 0) at the fluid spacing, with mass
    m_k = mass_ratio · m_fluid (same mass as the fluid by default, so m_k/(m_a + m_k) = ½).
    Corners: the corner particle carries the bisector normal of the two walls (geometry/'s sample
    normal, SPHysics' corner rule). At a convex corner (below 180° through the fluid) its tangent
    line lies outside the fluid, so y = r_ak·n_k > 0 is bounded below by the distance to the corner.
    At a re-entrant corner (a step pointing into the fluid) the bisector tangent line runs through
    the fluid: y = r_ak·n_k → 0 there and Γ ∝ 1/y would be singular inside the fluid (a particle
    lying on that line, e.g. the lattice site dx/2 beside the step and dx/2 below its top, is shot
    away). So a re-entrant corner particle measures y as every other one does, as the distance to
    the wall the fluid particle faces: beside one of its two wall segments it acts with that
    segment's normal, y and tangential offset (its hat and its neighbour's still sum to 1 up to
    the corner); in the fan between them the corner itself is the nearest wall point: y = |r_ak|,
    χ = 1, along r̂_ak; behind both segments, no force. (Monaghan 2005 gives the law for a wall's
    normal distance y; this is the nearest-wall-point reading of y at a convex solid corner.)
    Works on any container: normals and tangents come from the sampled curve.

    The force acts on the fluid only; the fixed wall takes no reaction, so the fluid's momentum
    changes by the wall impulse by design. No fluid–wall viscosity (free slip), as published.

Measured
    The figures this treatment measures (tank at rest, dam break, impacts, the geometry family) are
    recorded with their commands as per-plugin bounds in tests/conformance/bounds.json and in the
    README's comparison; they are not repeated here, where they would go stale
    (docs/plugins/monaghan_2005.md).

Moving walls
    Evaluated in the container's frame (plugins/common/container_frame.hpp): the force depends only
    on the position relative to the moved BPs and their turned normals (Monaghan 2005); no velocity
    enters it.
    Wall bodies (a piston, gate or flap; plugin_api.hpp WallBody): one boundary line per body on its
    faces, placed from the body's shape and carried with it. Each body's particles act with the
    fixed-wall law in that body's frame (container_frame.hpp BodyFrame: the position relative to
    that body), and the forces of all bodies add. A body's corners are re-entrant seen from the
    fluid (a plate's are 270°), so its corner particles take the nearest-wall-point rule above. The
    step bound sums ω_a² over the boundary particles of every body acting on a (a particle in a gap
    between two walls feels both). β = beta_factor c_a² is the fluid particle's, whichever body.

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
