#pragma once
/*---------------------------------------------------------------------------------------------------*\
  ferrari — wall particles without force; each fluid particle point-mirrored through each wall particle

Description
    Wall particles (markers) sit on the wall curve, sampled at equal arc length (geometry/); they exert
    no force of their own and do not join the core's sums (WallParticles.joins_sums = false, written to
    the output for display). In the wall-terms stage each fluid particle i is mirrored point-
    symmetrically through every wall particle w with |x_i − x_w| < h (the ghost then lies within i's
    kernel support 2h), and the local ghost G(i,w) enters i's continuity and momentum sums like a
    neighbour (Ferrari, Dumbser, Toro & Armanini 2009; dissertation §5.1.3):
      x_G = 2 x_w − x_i                                   (point symmetry through the wall particle)
      ρ_G = ρ_i, p_G = p_i, c_G = c_i, m_G = ω_w m_i
      u_G = u_i − 2 (u_n,i − U_n,w) n_w,  u_n,i = u_i·n_w (normal velocity 2U_n,w − u_n,i, tangential
            kept: free slip; U_n,w = 0 for the fixed walls of this testbed)
      dρ_i/dt += m_G (u_i − u_G)·∇_i W_iG                                   (continuity, like a neighbour)
               + (m_G/ρ_G) c_iG (ρ_i − ρ_G) r̂_iG·∇_i W_iG,  c_iG = max(c_i, c_G)   (Rusanov density flux)
      du_i/dt += −m_G (p_i/ρ_i² + p_G/ρ_G² + Π_iG) ∇_i W_iG                  (momentum, like a neighbour)
    The Rusanov term is implemented as written but is identically zero here, because ρ_G = ρ_i: the
    wall enters the density equation only through the continuity term, 2 m_G (u_n,i − U_n,w) n_w·∇W,
    which raises ρ_i (and p_i) while i approaches the wall. Π_iG is the core's Monaghan artificial
    viscosity with the ghost's velocity (Ferrari et al. use none — their density flux replaces it; the
    core keeps Π for fluid–fluid pairs, so "like a neighbour" includes it here; artificial_viscosity =
    false gives the paper's inviscid wall). No stiff force, no tuned constant, no time-step limit.
    The fluid–fluid Rusanov (Ferrari) density flux is NOT part of this plugin: it is a core matter
    (the core has δ-SPH density diffusion, off by default). This plugin adds the wall part only.

    The weight ω_w (over-counting). Several wall particles create ghosts of the same i; the sources do
    not say how they are weighted ([UNVERIFIED] in the reference note). What "one full mirrored image"
    means for a point mirror: through wall particles spaced Δs along a flat wall, the ghosts 2x_w − x_i
    of i form ONE row at i's mirror depth, but with spacing 2Δs (the point reflection x_w ↦ 2x_w − x_i
    doubles distances along the wall: Jacobian 2). A mirrored row at the fluid's line density 1/dx
    therefore needs ω_w = 2Δs_w/dx (weighting = "mirrored_row", default; Δs_w = half the distance to
    the two neighbouring wall particles). With this weight the kernel sum of a first-row particle,
    fluid plus ghosts, is close to the interior value, and the ghosts supply most or all of the normal
    kernel-gradient deficit Σ_j V_j ∇W_ij of the truncated lattice, which is what holds a resting fluid
    (a constant pressure then exerts ~no net force on i) (measured: docs/plugins/ferrari.md). At a
    corner the markers of both walls contribute their rows and the corner marker's ghost is
    Colagrossi's point-reflected corner image, so nothing is counted twice. The literal reading
    "m_G = m_i per wall particle at spacing dx" (weighting = "per_wall_particle", ω = Δs_w/dx)
    supplies only ≈ half the deficit, too little to hold a hydrostatic tank: the fluid falls through
    its bottom (measured: docs/plugins/ferrari.md); "one_image" (ω_w = Δs_w W(2r_iw)/Σ_w' Δs_w'
    W(2r_iw') over the markers of one wall, normals within group_angle_deg: one ghost's mass per
    wall) is weaker still. Wall particles whose tangent line i is behind (d = (x_i − x_w)·n_w ≤ 0)
    make no ghost: its mirror would lie inside the fluid and push i further out.

    Known properties of the published construction (bounds: tests/conformance/bounds.json; measured:
    docs/plugins/ferrari.md):
    - The row next to the wall reads high, by a fraction independent of resolution, while the
      interior field is close to ρ0 g η. The wall force that holds a resting
      column acts on the first row only (its ghosts are within reach, d < h) and is 2 m_i p_i/ρ_i² S per
      particle, S = Σ_G ω ∂W/∂n over its one ghost row at distance dx. Supporting the column's weight
      ρ g H dx per particle column needs p_1 = ρ g H / (2 dx³ S). For Wendland C2, h = 1.3 dx, a first-
      row particle at dx/2 has 2 dx³ S = 0.74 midway between markers, 0.93 above one, 0.835 averaged
      along the wall (lattice sums over the ghost row: spacing 2Δs, ω = 2), i.e. p_1 =
      1.35 / 1.08 / 1.20 ρ g H. The deficit is the mirror rows of the deeper fluid rows, which this
      wall leaves out by construction (its contribution "depends only on the fluid particle's own
      position", dissertation §5.1.3): a fixed fraction of the kernel, so it does not shrink with dx
      (measured: docs/plugins/ferrari.md).
    - Not impermeable near d → 0. The image force on i is ∝ W′(2d) → 0 at the wall, while i's fluid
      neighbours still push it, so a particle close to the wall can be pushed through it by its
      neighbours (measured: docs/plugins/ferrari.md). The dissertation's
      summary table claims impermeability for Lennard-Jones, ghosts and the catenary, not for this
      method, and Ferrari et al. (abstract) claim freedom from pressure oscillations and from a
      time-step limit; so the harness records its escapes (promises_non_penetration = false) and
      run_away = "reflect" is offered as a variant, not the default.
    - Attractive under tension. p_G = p_i, so with p_i < 0 (a splash or a jet leaving a corner, Tait
      pressure below zero) the image term −m_G 2p_i/ρ_i² ∇_iW_iG pulls i towards the wall, again
      with nothing left to stop it at d → 0. Seen where a floor jet turns up a wall (box corners, the
      notch) and in thin sliding films whose pressure oscillates about zero.
    - Density barrier only against the wall's normal motion. The ghost velocity keeps u_t (free
      slip), so the continuity term sees u_i − u_G = 2(u_n,i − U_n,w) n_w, while the ghost itself
      moves at −u_i (x_G = 2x_w − x_i): a particle sliding along the wall over the wall particles
      gets no compression from it, and the fluid-side expansion of a particle that leaves its
      neighbours towards the wall cancels the image compression; a slow film creeps through.
    These are independent of the container's orientation (the plugin is rotation invariant: a box
    rotated with its fluid and gravity gives the same particles, times and depths) and of the step
    (a smaller CFL number does not remove them): properties of the construction, not of the
    sampling or the integration.

    Placement: offset 0 (on the curve): "wall particles sit on the solid surface" [UNVERIFIED]; the
    fluid starts at dx/2 from them, the nearest point of the ghost row is then dx from i. Works on any
    container: only the sampled points and their normals are used.

    [UNVERIFIED] in boundary-formulas.md §5 and how resolved here: (1) the exact boundary terms —
    implemented as the point-mirror rule above (matches the dissertation's description and the
    public Q&A formula x_G = 2x_w − x_i, u_nG = 2U_nw − u_n); (2) the Rusanov normalisation — the
    (m_j/ρ_j) c_ij (ρ_i − ρ_j) r̂·∇W form with c_ij = max(c_i, c_j); it vanishes for ghosts anyway;
    (3) the weight of several ghosts of one particle — not in the sources; default ω = 2Δs_w/dx (one
    mirrored row, derived above), the literal full-mass-per-marker and the one-image rules as variants.

Moving walls
    Images in the container's frame (plugins/common/container_frame.hpp): point symmetry of the
    relative velocity, u_g = 2v_w − u for a translating wall (Ferrari et al. 2009 with the wall's
    velocity; exact under rotation too, the wall point being the midpoint).
    Wall bodies (a piston, a gate; plugin API 4): markers on each body's surface, tagged with the
    body (the core carries them); each fluid particle is point-mirrored through every body's markers
    in reach, in that body's frame as for the container (the construction uses only the markers and
    their normals, and a point mirror through a marker in front of the particle lies in the solid,
    at a body's 270° corners too). The run-away return, when on, is applied per body in its frame.

Usage
    | parameter            | meaning                                                                                                                                                                                                                                                                                                                       | unit | default      |
    |----------------------|-------------------------------------------------------------------------------------------------------------------------------------------------------------------------------------------------------------------------------------------------------------------------------------------------------------------------------|------|--------------|
    | weighting            | mirrored_row: ghost mass m_i*2ds_w/dx (the ghosts of i form one mirrored row at the fluid's spacing: Jacobian 2 of the point reflection); per_wall_particle: m_i*ds_w/dx (full mass per wall particle at the fluid spacing, the literal rule [UNVERIFIED]); one_image: kernel-weighted, normalised to one ghost mass per wall | -    | mirrored_row |
    | spacing              | arc-length spacing of the wall particles (paper: the fluid spacing [UNVERIFIED])                                                                                                                                                                                                                                              | dx   | 1.0          |
    | offset               | distance of the wall particles behind the wall curve (paper: on the solid surface)                                                                                                                                                                                                                                            | dx   | 0.0          |
    | artificial_viscosity | include the core's Monaghan viscosity Pi_iG in the ghost pair (the ghost acts like a neighbour); false: the paper's inviscid wall                                                                                                                                                                                             | bool | true         |
    | group_angle_deg      | one_image: wall-particle normals within this angle belong to one wall                                                                                                                                                                                                                                                         | deg  | 30.0         |
    | run_away             | none: the published wall alone (a particle pressed against the wall by its neighbours can pass: its own image's force ~ W'(2d) -> 0); reflect: also return a particle that ended a step outside through the wall, normal velocity reversed (plugins/common/run_away_reflection.hpp)                                           | -    | none         |
    | restitution          | run_away = reflect: factor on the returned depth and normal velocity                                                                                                                                                                                                                                                          | -    | 1.0          |

Example
    "boundary": {"name": "ferrari", "params": {"weighting": "one_image"}}

Reference
    M. Ferrari, M. Dumbser, E. F. Toro, A. Armanini, "A new 3D parallel SPH scheme for free surface
    flows", Computers & Fluids 38(6):1203–1217, 2009, doi:10.1016/j.compfluid.2008.11.012 (the wall
    treatment with locally point-mirrored particles and the Rusanov density flux; section on boundary
    conditions). Dissertation §5.1.3.
\*---------------------------------------------------------------------------------------------------*/
#include <string>
#include <vector>

#include "wallbench/plugins/common/run_away_reflection.hpp"
#include "wallbench/plugin_api.hpp"
#include "wallbench/plugins/common/container_frame.hpp"

namespace wallbench::plugins {

class Ferrari final : public BoundaryTreatment {
 public:
  explicit Ferrari(const ParameterSet& params);
  static PluginInfo info();

  unsigned stages() const override { return kStageWallTerms | (run_away_.enabled() ? kStageConstraint : 0u); }
  void setup(const SetupContext& ctx, WallParticles& wall) override;
  void add_wall_terms(const StepContext& ctx, const FluidParticles& fluid, WallParticles& wall, WallTerms& out) override;
  void constrain(const StepContext& ctx, FluidParticles& fluid) override;
  nlohmann::json save_state() const override;
  void load_state(const nlohmann::json& state) override;
  nlohmann::json run_summary() const override;

  // The ghosts of one fluid particle at (x, y) (tests): position, weight ω.
  struct GhostView {
    double x, y, weight;
  };
  std::vector<GhostView> ghosts_of(double x, double y) const;

 private:
  // One wall body's wall particles in its own frame (where it stands at t = 0) and their grid.
  struct Markers {
    std::vector<double> x, y, nx, ny, ds;
    NeighbourGrid grid;
  };
  template <class K>
  void terms(const K& kernel, const Physics& ph, const Markers& m, const FluidParticles& f, WallTerms& out) const;

  bool one_image_;
  double row_factor_;
  bool viscosity_;
  double spacing_, offset_, group_cos_;
  common::RunAwayReflection run_away_;
  double dx_ = 0, h_ = 0;
  Kernel kernel_;
  std::vector<Markers> markers_;  // [0] the container's, [1...] each wall body's (API 4)
  // The fixed-wall terms; a moving container runs them in its frame (common/container_frame.hpp).
  void fixed_wall_terms(const StepContext& ctx, const FluidParticles& fluid, WallTerms& out);
  void fixed_wall_constrain(const StepContext& ctx, FluidParticles& fluid);
  mutable common::ContainerFrame frame_;  // a moving container's frame (common/container_frame.hpp)
  // Wall bodies (API 4): each one's terms and run-away return in its own frame.
  std::vector<common::RunAwayReflection> body_run_away_;  // [b − 1] for body b
  std::vector<std::string> body_names_;
  common::BodyFrame body_frame_;
};

}  // namespace wallbench::plugins
