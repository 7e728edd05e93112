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
    a_w the wall's acceleration (0 for a fixed wall). χ is the background pressure of the equation
    of state, p = B[(ρ/ρ0)^γ − 1] + χ (the paper's EOS; the scenario's `physics.background_pressure`,
    default 0). A wall particle without fluid neighbours keeps p_w = χ, ρ_w = ρ0, ṽ_w = 0.
    Velocities, split by term (API 3, WallParticles::viscosity):
      continuity:  v_w = the wall's own velocity (0), as the paper prescribes
      viscous term, no slip:  2 v_wall − ṽ_w                              (eq. 23)
      free slip:   no viscous term against the wall
    The pair terms are the core's symmetric form with m_w = ρ0 dx², ρ_w, p_w and c_w = c(ρ_w), not
    the paper's momentum equation. Option `clip_negative_pressure` sets p_w ← max(p_w, 0) (as
    TrixiParticles does); off by default: the paper's formula as written. The pair terms, the
    placement and the measured figures with and without χ and the clip: docs/plugins/adami_2012.md.

Moving walls
    Dummy particles carried with the body by the core, v_w in continuity; eq. 27 with the wall's
    acceleration a_w = c̈ + α ẑ×r − ω² r at the dummy particle, exact from the motion law; eq. 23's
    no-slip velocity 2v_w − ṽ_w in the viscous term (Adami, Hu & Adams 2012, §2.3). Wall bodies: the
    same layers inside each body, a_w and v_w that body's (docs/plugins/adami_2012.md "Moving walls").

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
