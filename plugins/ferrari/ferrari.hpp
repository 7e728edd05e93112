#pragma once
/*---------------------------------------------------------------------------------------------------*\
  ferrari — wall particles without force; each fluid particle point-mirrored through each wall particle

Description
    Wall particles (markers) sit on the wall curve at equal arc length (geometry/); they exert no
    force and do not join the core's sums (WallParticles.joins_sums = false). In the wall-terms stage
    each fluid particle i is mirrored point-symmetrically through every wall particle w with
    |x_i − x_w| < h in front of it (d = (x_i − x_w)·n_w > 0), and the ghost G(i,w) enters i's
    continuity and momentum sums like a neighbour (Ferrari, Dumbser, Toro & Armanini 2009;
    dissertation §5.1.3):
      x_G = 2 x_w − x_i,   ρ_G = ρ_i, p_G = p_i, c_G = c_i, m_G = ω_w m_i
      u_G = u_i − 2 (u_n,i − U_n,w) n_w,  u_n,i = u_i·n_w                  (free slip)
      dρ_i/dt += m_G (u_i − u_G)·∇_i W_iG
               + (m_G/ρ_G) c_iG (ρ_i − ρ_G) r̂_iG·∇_i W_iG,  c_iG = max(c_i, c_G)   (Rusanov density flux)
      du_i/dt += −m_G (p_i/ρ_i² + p_G/ρ_G² + Π_iG) ∇_i W_iG
    The Rusanov term vanishes here (ρ_G = ρ_i); Π_iG is the core's Monaghan viscosity with the
    ghost's velocity (artificial_viscosity = false: the paper's inviscid wall). The fluid–fluid
    Rusanov flux is not part of this plugin (the core has δ-SPH). The weight ω_w = 2Δs_w/dx
    (weighting = "mirrored_row", the default) makes the ghosts of i one mirrored row at the fluid's
    line density: the point reflection doubles distances along the wall; "per_wall_particle" and
    "one_image" are the literal readings. Not impermeable as d → 0 (the image force ∝ W′(2d) → 0):
    promises_non_penetration = false, and run_away = "reflect" is offered as a variant.
    The derivation of ω_w and of the first-row pressure, the construction's known properties, the
    [UNVERIFIED] points of the sources and how they are resolved, and the measured figures:
    docs/plugins/ferrari.md.

Moving walls
    Images in the container's frame (plugins/common/container_frame.hpp): u_G = 2v_w − u for a
    translating wall (Ferrari et al. 2009 with the wall's velocity). Wall bodies (plugin API 4): markers
    on each body, mirrored in that body's frame (docs/plugins/ferrari.md "Moving walls").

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
