#pragma once
/*---------------------------------------------------------------------------------------------------*\
  ghost_tangent — mirror (ghost) particles about the wall tangent, regenerated every evaluation

Description
    Before every evaluation of the rates each fluid particle i near the wall is mirrored about the
    wall's tangent line; the images ("ghosts") join the fluid's continuity and momentum sums like
    neighbours (WallParticles.joins_sums = true), so a particle next to the wall sees a mirrored,
    complete kernel support. The wall is boundary points at equal arc length (spacing·dx), each with
    its tangent and inward normal n_b: the "multiple boundary tangent" of Yildiz, Rook & Suleman
    (2009). For every b with |x_i − x_b| < 2h and d_b = (x_i − x_b)·n_b > 0 (dissertation §5.1.2):
      x_g = x_i − 2 d_b n_b                              (mirror about the tangent; Colagrossi & Landrini 2003)
      ρ_g = ρ_i,  p_g = p_i,  c_g = c_i,  m_g = m_i · w   (dissertation §5.1.2: "the same properties")
      free slip (default): v_g = v_i − 2 (v_i·n_b) n_b     (normal velocity reversed; dissertation §5.1.2)
      no slip:            v_g = 2 v_w − v_i
    The weight w divides the mass among the ghosts of one particle about one wall (m_i/N for a group
    of N whose normals lie within group_angle_deg; dissertation §5.1.2 step 3, after Yildiz et al.
    2009), so a flat wall gives one image and a corner the point-reflected lattice of Colagrossi &
    Landrini; corner_treatment = "point_reflection" uses their corner ghost 2x_c − x_i instead.
    mode = "single_tangent" mirrors about the closest wall point's tangent (Colagrossi & Landrini 2003).
    A particle that ended a step outside is returned as its own image (run_away = "reflect", the
    default: an isolated particle's image force ∝ W′(2d) vanishes at the wall). Re-entrant corners
    are refused (tangent mirrors would land in the fluid). The grouping, the corners, the run-away
    return and its sources, and the measured figures: docs/plugins/ghost_tangent.md.

Moving walls
    Ghosts mirrored in the container's frame (plugins/common/container_frame.hpp): for a translating
    wall u_g = u − 2((u − U)·n)n (free slip) and 2U − u (no slip), Colagrossi & Landrini (2003) with
    the wall's velocity. Wall bodies are refused (moving_walls.bodies = false): a body's corners are
    re-entrant seen from the fluid (docs/plugins/ghost_tangent.md "Moving walls").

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
