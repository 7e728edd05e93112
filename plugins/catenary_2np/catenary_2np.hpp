#pragma once
/*---------------------------------------------------------------------------------------------------*\
  catenary_2np — the source dissertation's own wall: the analytic 2nP-catenary curve, with a
  repulsive term along its analytic normal and a purely geometric confinement

Description
    The wall is the analytic curve of the dissertation's §5.1.6 (eq. 5.6, bottom shifted to 0), in
    the well's frame (u = x/scale), closed by a straight lid at the truncation height H:
        f(x) = scale (cosh(β u^2n) − 1)/α,   f'(x) = (2nβ/α) u^(2n−1) sinh(β u^2n)      (eqs. 5.6, 5.11)
    Every geometric answer comes from the analytic curve: the closest point by safeguarded Newton
    (rtsafe) on φ(x) = (x − p_x) + f'(x)(f(x) − p_y) = 0; the Frenet frame there, s = f'(x),
        τ = (1, s)/√(1 + s²),   n = (−s, 1)/√(1 + s²)                                 (eqs. 5.14–5.15)
    and wall markers (output only, not in the SPH sums) by the arc-length refill
        ξ_{k+1} = ξ_k + Δ/√(1 + f'(ξ_k)²),   ξ_1 = −w                                   (eq. 5.13)
    Two wall actions (the dissertation's condition is purely geometric; wallbench adds the first):
    1. Repulsion (wall terms) along the analytic normal, Monaghan's (2005, §6.2) boundary-force
       profile at the distance y to the curve, the boundary line offset·dx behind it:
            a_i = m_f Γ(ŷ) n,   Γ(ŷ) = (β_M/ŷ) F(ŷ/h),   β_M = strength · 0.02 c_i²,   ŷ = y + offset·dx
            F(q) = 2/3 (q ≤ 2/3), 2q(1 − 3q/4) (2/3 < q ≤ 1), ½(2 − q)² (1 < q ≤ 2), 0 beyond
       m_f = ½ (the hats of a continuous wall sum to 1); strength = 0 is the dissertation's wall.
    2. Geometric confinement (constraint): a particle not strictly inside is returned as a billiard
       bouncing off the wall with restitution e (e = 1: specular reflection, ΔK = 0):
            x' = c + max(e·|d|, δ_min) n,   v' = v − (1 + e)(v·n) n   if v·n < 0
       the energy it changes booked by the core as wall work.
    A container that is not a 2nP well gets a fitted well of its bounding rectangle's width and
    depth (alpha, beta, n; n raised ×1.5 while the well would cut the initial fluid), used only if it
    holds the fluid and lies inside the container; otherwise setup() refuses it (UnsupportedContainer).
    The choices in full (the offset, δ_min, e, the fit's frame and its tests, the refill variants)
    and the measured figures: docs/plugins/catenary_2np.md.

Moving walls
    The wall force and the refill run in the container's frame (plugins/common/container_frame.hpp);
    the 2nP well moves rigidly with the container. Wall bodies are refused (moving_walls.bodies =
    false): the wall is the 2nP curve fitted to the container (docs/plugins/catenary_2np.md).

Usage
    | parameter   | meaning                                                                                                                                                                   | unit | default  |
    |-------------|---------------------------------------------------------------------------------------------------------------------------------------------------------------------------|------|----------|
    | alpha       | alpha of eq. 5.6 for the well fitted to a non-2nP container (dissertation: 1)                                                                                             | 1    | 1.0      |
    | beta        | beta of eq. 5.6 for the fitted well (dissertation: 1)                                                                                                                     | 1    | 1.0      |
    | n           | n of eq. 5.6 for the fitted well (dissertation: 36 approximates a box); raised (x1.5 steps, reported as n_used) while the fitted well would cut through the initial fluid | 1    | 36       |
    | delta       | Delta of eq. 5.13: arc spacing of the wall markers                                                                                                                        | dx   | 1.0      |
    | refill      | marker recurrence: mirrored (eq. 5.13 from xi_1 = left end to the axis, mirrored; gaps <= Delta), published (eq. 5.13 end to end as printed), exact (chord = Delta)       | -    | mirrored |
    | strength    | factor on Monaghan 2005's beta = 0.02 c^2 (0 = purely geometric condition)                                                                                                | 1    | 1.0      |
    | mass_factor | m_k/(m_a+m_k) of Monaghan 2005 with boundary mass = fluid mass                                                                                                            | 1    | 0.5      |
    | offset      | Monaghan's boundary line sits this far behind the analytic wall (first fluid row one spacing from it)                                                                     | dx   | 0.5      |
    | restitution | normal-velocity restitution e of the geometric confinement (1 = specular reflection)                                                                                      | 1    | 1.0      |
    | min_depth   | least depth inside the wall of a returned particle (strictly inside)                                                                                                      | dx   | 0.001    |
    | force_cfl   | dt <= force_cfl sqrt(h/a) for the wall force at returned particles (Monaghan 1992)                                                                                        | 1    | 0.25     |

Example
    "boundary": {"name": "catenary_2np", "params": {"restitution": 0.5, "strength": 1.0}}

Reference
    The source dissertation (Portuguese master's dissertation on SPH wall boundary conditions),
    §5.1.5 "Puramente Geométrica" and §5.1.6 "2nP-Catenária", eqs. 5.6 (curve), 5.7–5.12 (arc element,
    δx = Δ/√(1 + f'²), f' for n = 4), 5.13 (refill recurrence, ξ_1 = −1.049), 5.14–5.15 (Frenet
    tangent and normal); after Barbosa et al. (2017). Minimum-area bounding rectangle (a side on a hull
    edge): H. Freeman, R. Shapira, Comm. ACM 18:409–413, 1975; convex hull: A. M. Andrew, Inf. Proc.
    Lett. 9:216–219, 1979. SPH energy identity of the pressure and continuity terms: Monaghan 2005, §3. Repulsive profile: J. J. Monaghan, "Smoothed
    particle hydrodynamics", Rep. Prog. Phys. 68:1703–1759, 2005 (boundary force Γ(y) = (β/y)F(y/h),
    β = 0.02 c², mass factor m_k/(m_a + m_k)). Safeguarded Newton: W. H. Press et al., Numerical Recipes,
    §9.4 (rtsafe).
\*---------------------------------------------------------------------------------------------------*/
#include <cstdint>
#include <string>
#include <vector>

#include "wallbench/plugin_api.hpp"
#include "wallbench/plugins/common/container_frame.hpp"

namespace wallbench::plugins {

class Catenary2nP final : public BoundaryTreatment {
 public:
  explicit Catenary2nP(const ParameterSet& params);
  static PluginInfo info();

  unsigned stages() const override { return kStageWallTerms | kStageConstraint | kStageTimeStep; }
  void setup(const SetupContext& ctx, WallParticles& wall) override;
  void add_wall_terms(const StepContext& ctx, const FluidParticles& fluid, WallParticles& wall, WallTerms& out) override;
  void constrain(const StepContext& ctx, FluidParticles& fluid) override;
  double max_time_step(const StepContext& ctx, const FluidParticles& fluid) const override;
  nlohmann::json save_state() const override;
  void load_state(const nlohmann::json& state) override;
  nlohmann::json run_summary() const override;

  // The well used as the wall (the container's own, or the fitted one).
  const geometry::CatenaryWellShape& shape() const { return shape_; }
  bool approximated() const { return approximated_; }

 private:
  static constexpr int kMaxFittedN = 5000;  // cap on the raised n of a fitted well
  int n_used_ = 0;                          // n actually used for a fitted well (>= n_)
  std::int64_t initial_outside_at_requested_n_ = 0;
  struct Hit;  // nearest wall point in world terms
  Hit nearest(geometry::Point2 p) const;
  double wall_acceleration(double distance, double c) const;
  std::size_t slot(std::int64_t id);

  // parameters
  double alpha_, beta_;
  int n_;
  double delta_;
  std::string refill_;
  double strength_, mass_factor_, offset_, restitution_, min_depth_, force_cfl_;

  // geometry
  geometry::CatenaryWellShape shape_;
  geometry::ContainerPtr well_;  // polyline of shape_ (initial guesses for the Newton projection)
  bool approximated_ = false;
  std::string container_kind_;
  double half_width_ = 0.0;
  double dx_ = 0.0, h_ = 0.0, range_ = 0.0;
  nlohmann::json setup_facts_ = nlohmann::json::object();

  // per-fluid-particle lower-bound cache, keyed by id: last exact distance and the position then
  std::vector<double> last_d_, last_x_, last_y_;

  // tallies
  std::int64_t corrections_ = 0, corrections_lid_ = 0, container_pushes_ = 0, unresolved_ = 0;
  double energy_changed_ = 0.0, max_depth_ = 0.0, max_wall_accel_ = 0.0;
  double accel_after_constraint_ = 0.0;
  int newton_max_iterations_ = 0;
  // The fixed-wall terms; a moving container runs them in its frame (common/container_frame.hpp).
  void fixed_wall_terms(const StepContext& ctx, const FluidParticles& fluid, WallTerms& out);
  double fixed_wall_time_step(const StepContext& ctx, const FluidParticles& fluid) const;
  void fixed_wall_constrain(const StepContext& ctx, FluidParticles& fluid);
  mutable common::ContainerFrame frame_;  // a moving container's frame (common/container_frame.hpp)
};

}  // namespace wallbench::plugins
