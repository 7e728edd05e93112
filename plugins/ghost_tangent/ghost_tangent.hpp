#pragma once
/*---------------------------------------------------------------------------------------------------*\
  ghost_tangent — mirror (ghost) particles about the wall tangent, regenerated every evaluation

Description
    Before every evaluation of the rates, each fluid particle i near the wall is mirrored about the
    tangent line of the wall; the images ("ghosts") take part in the fluid's continuity and momentum
    sums like ordinary neighbours (WallParticles.joins_sums = true, positions_change = true), so a
    particle next to the wall sees a complete (mirrored) kernel support and the normal velocity is
    reversed at the wall. The wall is described by boundary points sampled on the container curve at
    equal arc length (spacing·dx, geometry/ sample_by_arc_length), each with its own tangent t_b and
    inward normal n_b — the "multiple boundary tangent" (MBT) idea of Yildiz, Rook & Suleman (2009).

    Ghost of fluid particle i about the tangent line of boundary point b (x_b, n_b), for every b with
    |x_i − x_b| < 2h (b's kernel support; dissertation §5.1.2 step 2) and d_b = (x_i − x_b)·n_b > 0:
      x_g = x_i − 2 d_b n_b                              (mirror about the tangent; boundary-formulas §4.1)
      ρ_g = ρ_i,  p_g = p_i,  c_g = c_i,  m_g = m_i · w   (copied; dissertation §5.1.2: "the same properties")
      free slip (default): v_g = v_i − 2 (v_i·n_b) n_b     (normal velocity reversed, tangential kept:
                          dissertation §5.1.2 "velocities in opposite senses … establishes the normal
                          velocity"; Colagrossi & Landrini 2003 use the free-slip mirror for the dam break)
      no slip:            v_g = 2 v_w − v_i = −v_i          (fixed wall, v_w = 0)

    Over-counting and corners (the weight w). In the multiple-tangent form every boundary point within
    2h of i makes a ghost of i; on a flat wall those ≈ 2·√(4h² − d²)/Δs ghosts all land on the SAME
    point, so without a correction the wall would carry ~5 images of each particle. The dissertation
    (§5.1.2 step 3, after Yildiz et al. 2009) divides "the masses of the ghost particles by the number of
    ghosts created in excess". We implement that literally, per group:
      - the ghosts of one fluid particle are grouped by the direction of their tangent: greedily, the
        nearest unassigned boundary point seeds a group and every boundary point whose normal is within
        group_angle_deg of the seed's normal joins it (one group = one wall, i.e. one image);
      - every ghost of a group of N gets m_i/N (corner_treatment = "mass_division", default).
    Ghosts of a group that land on the same point (flat wall) are emitted merged — N coincident
    particles of mass m/N enter every SPH sum exactly as one particle of mass m, so this is the same
    scheme at 1/N of the cost; on a curved wall the N images are distinct and each keeps m/N.
    Why this is right: a flat wall must give each fluid particle exactly one image (then the lattice
    next to the wall sees the full mirrored lattice, Σ_j V_j W_ij ≈ interior value, tested). At a sharp
    corner (turning > group_angle_deg) the two walls form two groups (two images) and the corner
    boundary point, whose normal is the bisector (geometry/), forms a third group: its image of the
    lattice point (a, b) in corner coordinates is (−b, −a), so the set of corner images is the
    point-reflected lattice of Colagrossi & Landrini — a 90° corner again sees a full neighbourhood
    (tested: Σ V W at the corner particle ≈ interior value).
    corner_treatment = "point_reflection": corner boundary points make no tangent mirror; instead each
    fluid particle within 2h of a corner x_c gets the point-reflected ghost x_g = 2x_c − x_i with full
    mass and v_g = R_a R_b v_i (both wall reflections; = −v_i at 90°) for free slip, −v_i for no slip
    (boundary-formulas §4.1, Colagrossi-style). The wall groups still use mass division.
    corner_treatment = "none": no division at all — every ghost carries m_i (over-counts; diagnostic).
    mode = "single_tangent": one ghost per group, mirrored about the tangent at the closest wall point
    (the first group uses the exact closest point from geometry/, Colagrossi & Landrini 2003; the other
    groups, present only near corners, use their nearest boundary point), mass m_i. With
    corner_treatment "none" only the closest wall is mirrored (pure single tangent).

    Which fluid particles: only those with a boundary point within 2h (the kernel support); found
    through a static grid of the boundary points (built once in setup), so refresh costs one 3×3-cell
    query per fluid particle plus O(ghosts). No fluid particle behind a tangent line (d_b ≤ 0) is
    mirrored about it. Works on any container (box, rotated box, polygon, catenary well): only the
    sampled points, their normals and geometry/ closest() are used. On a non-convex wall (re-entrant
    corner) tangent mirrors can land inside the fluid; the method is not meant for such walls.
    The ghosts' whole contribution (pressure, artificial viscosity Π_ij with the ghost velocity,
    continuity) is booked by the core as wall terms for the energy ledger.

    Run-away return (run_away = "reflect", default). Images hold a particle only through its
    neighbourhood: a particle that has lost its fluid neighbours (splash, the tip of a run-up jet)
    sees only its own image at 2d, whose force ∝ W′(2d) vanishes at the wall (W′(0) = 0 for every
    smooth kernel) and even attracts it when p < 0. With run_away = "none" such particles leave
    through the wall, keeping their normal speed once their image's force is gone (measured:
    docs/plugins/ghost_tangent.md). So after every step
    a particle that ended it outside is returned as its own image — position mirrored about the
    tangent at the closest wall point, normal velocity reversed, tangential kept (with restitution
    e = 1 the particle takes exactly its free-slip image's state, kinetic energy unchanged) — as
    public ghost-particle codes do (sph-blitz, X. Y. Hu: Boundary::RunAwayCheck; AQUAgpusph:
    ElasticBounce). The dissertation's summary table credits ghosts with preventing penetration
    ("impede penetração"); this is what keeps that promise for isolated particles. The change of
    K + Φ is booked as wall work by the core; the summary reports run_away_reflections and the
    deepest return (run_away_max_depth_over_dx); the returns are shallow, a small fraction of dx
    (measured: docs/plugins/ghost_tangent.md). run_away = "none" is the pure image method.

Moving walls
    Ghosts mirrored in the container's frame (plugins/common/container_frame.hpp): position about
    the wall line, velocity the wall's rigid velocity at the ghost plus the mirrored relative
    velocity — Colagrossi & Landrini (2003) with the wall's velocity: for a translating wall exactly
    u_g = u − 2((u − U)·n)n (free slip) and 2U − u (no slip); under rotation the free-slip image's
    tangential part carries ω×(x_g − x_i), of order ωh.
    Wall bodies (a piston, a gate; plugin API 4) are refused (moving_walls.bodies = false): every
    corner of a solid body is re-entrant seen from the fluid (270° for a plate or a box), where the
    tangent mirrors of the fluid beside one face land in the fluid beyond the corner — the limit for
    which this plugin refuses re-entrant containers (ContainerSupport above).

Usage
    | parameter        | meaning                                                                                                                                                                                                                                                                 | unit | default          |
    |------------------|-------------------------------------------------------------------------------------------------------------------------------------------------------------------------------------------------------------------------------------------------------------------------|------|------------------|
    | mode             | multiple_tangent (Yildiz et al. 2009: every boundary point mirrors the fluid in its support about its own tangent) or single_tangent (Colagrossi & Landrini 2003: tangent at the closest wall point)                                                                    | -    | multiple_tangent |
    | slip             | free_slip: v_g = v - 2(v.n)n (normal velocity reversed, dissertation 5.1.2); no_slip: v_g = 2 v_w - v                                                                                                                                                                   | -    | free_slip        |
    | corner_treatment | mass_division: ghosts of one particle about one wall share its mass (m/N, dissertation 5.1.2 step 3); point_reflection: corner ghost 2x_c - x (Colagrossi & Landrini 2003); none: no division (over-counts, diagnostic)                                                 | -    | mass_division    |
    | spacing          | arc-length spacing of the boundary points                                                                                                                                                                                                                               | dx   | 1.0              |
    | group_angle_deg  | boundary normals within this angle of a group's seed belong to the same wall (one image); = geometry's corner angle                                                                                                                                                     | deg  | 30.0             |
    | support_factor   | support radius of a boundary point (kernel support 2h)                                                                                                                                                                                                                  | h    | 2.0              |
    | run_away         | reflect: a particle that ended a step outside is mirrored back through the wall, normal velocity reversed (the ghost swap; sph-blitz RunAwayCheck) - an isolated particle's own image cannot stop it since W'(0) = 0; none: the pure image method (particles can leave) | -    | reflect          |
    | restitution      | run_away = reflect: factor on the returned depth and normal velocity (1: the particle takes its image's state, energy-neutral)                                                                                                                                          | -    | 1.0              |

Example
    "boundary": {"name": "ghost_tangent", "params": {"slip": "no_slip", "corner_treatment": "point_reflection"}}

Reference
    M. Yildiz, R. A. Rook, A. Suleman, "SPH with the multiple boundary tangent method", Int. J. Numer.
    Meth. Engng 77(10):1416–1438, 2009, doi:10.1002/nme.2458 (MBT; mass division at corners as
    described in the dissertation §5.1.2, steps 1–3). A. Colagrossi, M. Landrini, "Numerical
    simulation of interfacial flows by smoothed particle hydrodynamics", J. Comput. Phys.
    191(2):448–475, 2003, doi:10.1016/S0021-9991(03)00324-3 (mirror particles, point-reflected corner
    ghosts). [UNVERIFIED in the reference note: MBT's exact ghost-velocity and corner mass rule; the
    grouping rule above is our reading of the dissertation's step 3.]
\*---------------------------------------------------------------------------------------------------*/
#include <vector>

#include "wallbench/plugins/common/run_away_reflection.hpp"
#include "wallbench/plugin_api.hpp"
#include "wallbench/plugins/common/container_frame.hpp"

namespace wallbench::plugins {

class GhostTangent final : public BoundaryTreatment {
 public:
  explicit GhostTangent(const ParameterSet& params);
  static PluginInfo info();

  unsigned stages() const override { return kStageWallParticles | (run_away_.enabled() ? kStageConstraint : 0u); }
  void setup(const SetupContext& ctx, WallParticles& wall) override;
  void refresh_wall_particles(const StepContext& ctx, const FluidParticles& fluid, WallParticles& wall) override;
  void constrain(const StepContext& ctx, FluidParticles& fluid) override;
  nlohmann::json save_state() const override;
  void load_state(const nlohmann::json& state) override;
  nlohmann::json run_summary() const override;

  // One boundary point of the wall description.
  struct BoundaryPoint {
    double x, y, nx, ny;
    bool corner;            // a sharp-corner vertex (normal = bisector)
    double ax, ay, bx, by;  // corner only: the two adjacent wall normals
  };
  // Builds the ghosts of `fluid` (used by refresh; public for tests).
  void generate(const geometry::Container& container, const FluidParticles& fluid, WallParticles& wall);
  const std::vector<BoundaryPoint>& boundary_points() const { return points_; }

 private:
  bool multiple_, no_slip_;
  enum class Corner { mass_division, point_reflection, none } corner_;
  double spacing_, group_cos_, support_factor_;
  common::RunAwayReflection run_away_;
  double h_ = 0, dx_ = 0;
  std::vector<BoundaryPoint> points_;
  std::vector<double> px_, py_;
  std::vector<std::size_t> corner_points_;
  NeighbourGrid grid_;
  std::size_t max_ghosts_ = 0;
  double max_images_ = 0;  // largest total ghost mass / m_i over all particles (images per particle)
  void fixed_wall_constrain(const StepContext& ctx, FluidParticles& fluid);
  void fixed_wall_refresh(const StepContext& ctx, const FluidParticles& fluid, WallParticles& wall);
  mutable common::ContainerFrame frame_;  // a moving container's frame (common/container_frame.hpp)
};

}  // namespace wallbench::plugins
