#pragma once
/*---------------------------------------------------------------------------------------------------*\
  adami_2012 — generalized wall boundary condition (Adami, Hu & Adams 2012)

Description
    Fixed dummy wall particles, in as many layers behind the wall as the kernel support needs, that
    join the fluid's continuity and momentum sums. Before every evaluation of the rates each wall
    particle w takes its state from the fluid particles f around it (plugin API 3: the refresh
    stage gets the core's fluid neighbour grid, current for the fluid being evaluated):
      ṽ_w = Σ_f v_f W_wf / Σ_f W_wf                                      (Adami et al. 2012, eq. 22)
      p_w = [ Σ_f p_f W_wf + (g − a_w) · Σ_f ρ_f r_wf W_wf ] / Σ_f W_wf,   r_wf = x_w − x_f   (eq. 27)
      ρ_w = ρ0 [ (p_w − χ)/B + 1 ]^(1/γ)                                 (eq. 28, the Tait EOS inverted)
    a_w = 0 (the testbed's containers do not move). With g = (0, −g) a wall particle a depth d
    below a fluid particle has g·r_wf = g d: p_w = p_f + ρ_f g d, the hydrostatic value.
    χ is the background pressure of the equation of state, p = B[(ρ/ρ0)^γ − 1] + χ (the paper's
    EOS; the scenario's `physics.background_pressure`, default 0): it shifts every pressure the
    core computes, fluid and wall alike. A wall particle without fluid neighbours keeps p_w = χ,
    ρ_w = ρ0, ṽ_w = 0.
    Velocities, split by term (API 3, WallParticles::viscosity):
      continuity:  v_w = the wall's own velocity (0), as the paper prescribes
      viscous term, no slip:  2 v_wall − ṽ_w                              (eq. 23)
      free slip:   no viscous term against the wall
    The core's pair terms then use the wall particle's mass m_w = ρ0 dx² (the fluid's), ρ_w, p_w and
    c_w = c(ρ_w): momentum −m_w (p_i/ρ_i² + p_w/ρ_w² + Π_iw) ∇_iW_iw, continuity m_w v_iw·∇_iW_iw.
    That is the core's symmetric form, not the paper's momentum equation (inter-particle-averaged pressure,
    volumes V_i² + V_w²); the wall particles are what the paper prescribes, the pair terms are the
    core's, the same for every treatment. δ-SPH (if on) does not act between fluid and wall.
    Option `clip_negative_pressure` sets p_w ← max(p_w, 0) (what TrixiParticles calls
    clip_negative_pressure, "to avoid sticking artifacts at the boundary"); off by default: the
    paper's formula as written. Measured figures with and without χ and the clip:
    docs/plugins/adami_2012.md.

    Placement: layer k at (offset + k·layer_spacing)·dx behind the container curve, sampled at equal
    arc length (spacing·dx) by geometry/, not staggered (the paper's dummy particles continue the
    fluid lattice); `layers = 0` takes ceil((2h/dx − offset)/layer_spacing) layers, so that a fluid
    particle on the wall curve finds its whole support filled (3 for h = 1.3 dx).

Moving walls
    Dummy particles carried with the body by the core, v_w in continuity; eq. 27 with the wall's
    acceleration at the dummy particle, p_w = [Σ p_f W + (g − a_w)·Σ ρ_f r_wf W]/Σ W, a_w = c̈ + α
    ẑ×r − ω² r exact from the motion law; eq. 23's no-slip velocity 2v_w − ṽ_w in the viscous term
    (Adami, Hu & Adams 2012, §2.3).
    Wall bodies (a piston, a gate; plugin API 4): the same layers inside each body's solid, each
    dummy particle tagged with its body and carried with it; a_w in eq. 27 and v_w in eq. 23 are
    that body's at the dummy particle (the paper's wall of prescribed motion, per body).

Usage
    | parameter              | meaning                                                                                              | unit   | default |
    |------------------------|------------------------------------------------------------------------------------------------------|--------|---------|
    | layers                 | wall-particle layers; 0 = as many as the kernel support needs (ceil((2h/dx - offset)/layer_spacing)) | 1      | 0       |
    | offset                 | distance of the first layer behind the wall curve                                                    | dx     | 0.5     |
    | layer_spacing          | distance between layers                                                                              | dx     | 1.0     |
    | spacing                | spacing of wall particles along the wall                                                             | dx     | 1.0     |
    | slip                   | no_slip: viscous term with 2 v_w - v~_w (Adami et al. 2012 eq. 23); free_slip: no viscous term       | choice | no_slip |
    | clip_negative_pressure | clip the extrapolated wall pressure at 0 (TrixiParticles); off = eq. 27 as written                   | bool   | false   |

Example
    "physics":  {"background_pressure": 0},
    "boundary": {"name": "adami_2012", "params": {"slip": "free_slip"}}

Reference
    S. Adami, X. Y. Hu, N. A. Adams, "A generalized wall boundary condition for smoothed particle
    hydrodynamics", Journal of Computational Physics 231(21):7057–7075, 2012,
    doi:10.1016/j.jcp.2012.05.005 (eqs. 22, 23, 27, 28).
\*---------------------------------------------------------------------------------------------------*/
#include <string>

#include "wallbench/plugin_api.hpp"

namespace wallbench::plugins {

// The kernel-weighted sums of eq. 22 and 27 over the fluid neighbours of one wall particle.
struct AdamiSums {
  double w = 0.0;                     // Σ W_wf
  double pw = 0.0;                    // Σ p_f W_wf
  double rho_rx = 0.0, rho_ry = 0.0;  // Σ ρ_f r_wf W_wf
  double vx = 0.0, vy = 0.0;          // Σ v_f W_wf
};

struct AdamiWallState {
  double p, rho, c;  // pressure (eq. 27), density (eq. 28), sound speed c(ρ)
  double vx, vy;     // ṽ_w (eq. 22)
};

// Eq. 22, 27, 28 for a fixed wall (a_w = 0) from the sums; no neighbours: p = χ, ρ = ρ0, ṽ = 0.
AdamiWallState adami_wall_state(const AdamiSums& s, double gx, double gy, const TaitEOS& eos, bool clip_negative);

class Adami2012 final : public BoundaryTreatment {
 public:
  explicit Adami2012(const ParameterSet& params);
  static PluginInfo info();

  unsigned stages() const override { return kStageWallParticles; }
  void setup(const SetupContext& ctx, WallParticles& wall) override;
  void refresh_wall_particles(const StepContext& ctx, const FluidParticles& fluid, WallParticles& wall) override;
  nlohmann::json run_summary() const override;

 private:
  int layers_param_, layers_ = 0;
  double offset_, layer_spacing_, spacing_;
  bool no_slip_, clip_;
};

}  // namespace wallbench::plugins
