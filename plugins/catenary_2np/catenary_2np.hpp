#pragma once
/*---------------------------------------------------------------------------------------------------*\
  catenary_2np — the source dissertation's own wall: the analytic 2nP-catenary curve, with a
  repulsive term along its analytic normal and a purely geometric confinement

Description
    The wall is the analytic curve of the dissertation's §5.1.6 (its eq. 5.6, bottom shifted to 0 as
    in its worked example), in the well's frame (u = x/scale):
        f(x) = scale (cosh(β u^2n) − 1)/α,   f'(x) = (2nβ/α) u^(2n−1) sinh(β u^2n)      (eqs. 5.6, 5.11)
    closed by a straight lid at the truncation height H. Every geometric answer comes from the
    analytic curve, never from a polyline:
      - closest point: φ(x) = (x − p_x) + f'(x)(f(x) − p_y) = 0 solved by Newton's method safeguarded
        by bisection (rtsafe) on the well's local x, started from the closest point of the geometry's
        polyline (catenary_wall.hpp); converged to round-off of the scale. The lid is the segment y = H.
      - normal and tangent: the Frenet frame at the closest point (eqs. 5.14–5.15), s = f'(x):
            τ = (1, s)/√(1 + s²),   n = (−s, 1)/√(1 + s²)   (n points into the well).
      - wall markers (the dissertation's boundary points, written to the output with their analytic
        normals; they do not join the SPH sums) placed by the arc-length refill recurrence
            ξ_{k+1} = ξ_k + Δ/√(1 + f'(ξ_k)²),   ξ_1 = −w (the left end)                  (eq. 5.13)
        plus points every ≤ Δ along the lid.

    Two wall actions (the dissertation's condition is "purely geometric"; wallbench adds a
    repulsive term along the analytic normal):
    1. Repulsive term (stage "wall terms"), Monaghan's (2005) boundary-force profile applied to the
       distance y to the analytic wall along its analytic normal n:
            a_i = m_f Γ(ŷ) n,   Γ(ŷ) = (β_M/ŷ) F(ŷ/h),   β_M = strength · 0.02 c_i²,   ŷ = y + offset·dx
            F(q) = 2/3 (q ≤ 2/3), 2q(1 − 3q/4) (2/3 < q ≤ 1), ½(2 − q)² (1 < q ≤ 2), 0 beyond
       (Monaghan 2005, Rep. Prog. Phys. 68:1703, §6.2; as coded in PySPH MonaghanBoundaryForce).
       Monaghan's force per boundary particle k is m_k/(m_a + m_k) Γ(y) χ(x) n with the hat
       χ(x) = 1 − |x|/Δp; for a continuous wall the hats of neighbouring boundary particles sum to 1,
       so the wall's total is m_f Γ(y) n with m_f = m_k/(m_a + m_k) = ½ (boundary particles of the
       fluid's mass). Offset: Monaghan's boundary line is put offset·dx = dx/2 behind the analytic
       curve, where dynamic puts its first layer, so the fluid's first row (dx/2 inside the curve) is
       one spacing from it. Why: with the boundary line ON the curve (offset = 0) the start state
       sits at ŷ = dx/2, deep in the 1/ŷ branch, and the wall pushes the column off the walls: it
       does work on the fluid and spoils the surge front (measured: docs/plugins/catenary_2np.md).
       With the offset the force is also
       bounded inside the well (ŷ ≥ dx/2), so a particle the constraint returns close to the curve is
       not shot back into the fluid. No force at y ≤ 0 (that is the constraint's job). The force is a
       function of position only; the core books its power as wall work.
    2. Geometric confinement (stage "constraint", after every step): a fluid particle that is not
       strictly inside the analytic well (or, in the sliver between the analytic curve and the
       container's polyline, not strictly inside the container the core checks) is returned inside,
       as a point bouncing off the wall with restitution e over the step (a billiard):
            x' = c + max(e·|d|, δ_min) n,   v' = v − (1 + e)(v·n) n   if v·n < 0,
       c the closest wall point, d the penetration depth, n the inward normal there (Frenet on the
       curve, −ŷ on the lid: plain reflection about the lid). With e = 1 this is the mirror image of
       the overshoot (specular reflection: |v| kept, ΔK = 0). δ_min = min_depth·dx keeps a particle
       with e·|d| ≈ 0 strictly inside (the core counts a particle ON the curve as outside); 10⁻³ dx is
       far above the polyline's deviation from the curve (≤ 10⁻⁶ scale) and round-off, and far below
       the spacing, so the correction does not perturb the flow. The core measures the energy the
       correction changes (ΔK + ΔΦ) and books it as wall work; the plugin also tallies it in its
       run summary (with the number of corrections).
       The dissertation gives no restitution; the default e = 1 (elastic) is the specular reflection
       that the ghost-particle condition it reviews imposes (normal velocity reversed), and it keeps the
       constraint from dissipating energy; e = 0 (perfectly inelastic) is a parameter away.

    Step after a correction: the core re-evaluates the rates after a step whose constraint changed
    x or v, so the next half-kick pairs the pressure force and the density rate of the corrected
    state (with stale rates a corrected particle's half-kick makes ½dt m a_p·(v' − v) of energy
    that no ledger term books; docs/core.md "Time integration", after a correction).

    Container that is not a 2nP well (box, polygon, rotated): the plugin fits a 2nP well with the
    parameters alpha, beta, n (n = 36 default: almost a box) that has the width and the depth of the
    container's bounding rectangle in the well's frame (eq. 5.6 inverted at the lid):
        half_width(scale) = scale (acosh(1 + α D/scale)/β)^(1/2n) = W/2,   truncation_height = D.
    The frame: a container that is its own mirror image about a vertical axis (under gravity) gets
    the unrotated well, its axis along −g (the minimum-area rectangle would turn a 96-gon circle by
    half a facet, and may lie along a flank of a V); any other container the frame of its
    minimum-area bounding rectangle, turned so that its "up" is closest to −g (a tilted box is fitted
    in its own frame: the well is the box with its corners rounded, the same fit as the upright box,
    and gravity pulls the fluid into one rounded corner). If the fitted well would cut through the
    initial fluid (a column standing in a bottom corner of a box reaches outside the rounded corner
    at n = 36, and the constraint would hurl those particles inward at the first step), n is raised ×1.5 at a time until
    the fluid lies inside. The fitted well is used only if
      - it contains every initial fluid particle (at some n ≤ 5000), and
      - it lies inside the container: no point of its curve outside the container and no vertex of
        the container strictly inside it (tolerance: round-off of the scale), so no particle is ever
        held by the fitted curve outside the real wall;
    otherwise setup() refuses the container (UnsupportedContainer: which condition failed, by how
    much and where). A V (wedge), a circle, a container with a step or a notch are refused: a 2nP
    well of their width and depth does not fit in them, and a smaller one would hold the fluid away
    from the real wall. The run summary says what was fitted ("approximated_container": true,
    "fitted_shape", "fit_frame", n_requested, n_used, the particles outside at the requested n, and
    the largest distance of the container's wall from the fitted curve). It never falls back to
    another method. On a 2nP container alpha, beta, n are ignored and the container's own shape is used.

Moving walls
    The wall force and the arc-length refill run in the container's frame on relative positions and
    velocities (plugins/common/container_frame.hpp; nothing is integrated there, so no fictitious
    force enters); the 2nP well moves rigidly with the container.
    Wall bodies (a piston, a gate; plugin API 4) are refused (moving_walls.bodies = false): the
    wall is the 2nP curve fitted to the container (§5.1.6, eq. 5.6), a well holding the fluid from
    below; a solid standing in the fluid has no such form.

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

    Why "mirrored" is the default: the printed recurrence, marched end to end, takes each step with
    the slope at its left end; on the right branch |f'| grows along the step and the gaps exceed Δ,
    the more the steeper the flank (larger n) and the coarser Δ, while mirrored and exact keep every
    gap ≤ Δ (tests/unit/test_plugin_catenary_2np.cpp prints the largest gap/Δ, the run summary
    reports it; measured: docs/plugins/catenary_2np.md). On the left branch |f'| falls along the
    march, so the step uses the steepest slope of its interval and chord ≤ arc ≤ Δ; the well is
    symmetric, so marching the published recurrence from the dissertation's ξ_1 = left end to the
    axis and mirroring it is the same recurrence with every gap ≤ Δ. The exact chord variant
    (geometry/) is the third choice.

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
