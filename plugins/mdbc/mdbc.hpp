#pragma once
/*---------------------------------------------------------------------------------------------------*\
  mdbc — modified dynamic boundary condition (English et al. 2022; DualSPHysics' mDBC)

Description
    Fixed boundary particles in layers behind the wall (as `dynamic`), in the fluid's continuity and
    momentum sums, whose density is not integrated but set before every evaluation from the fluid
    around a ghost node mirrored across the wall into the fluid (English et al. 2022):
      x_g = 2 x_c − x_b,   x_c the closest point of the wall curve (geometry/, CGAL)
    (a point mirror through the vertex behind a convex corner: DualSPHysics' corner rule). At x_g
    the density and its gradient are interpolated to first order by the kernel-corrected SPH
    interpolation of Liu & Liu (2006), V_f = m_f/ρ_f, d = x_f − x_g (solved with Eigen):
      ⎡ Σ V W        Σ V d_x W        Σ V d_y W      ⎤ ⎡ ρ_g    ⎤   ⎡ Σ m W    ⎤
      ⎢ Σ V ∂_xW     Σ V d_x ∂_xW     Σ V d_y ∂_xW   ⎥ ⎢ ∂_xρ_g ⎥ = ⎢ Σ m ∂_xW ⎥
      ⎣ Σ V ∂_yW     Σ V d_x ∂_yW     Σ V d_y ∂_yW   ⎦ ⎣ ∂_yρ_g ⎦   ⎣ Σ m ∂_yW ⎦
    and extrapolated linearly back to the boundary particle (English et al. 2022):
      ρ_b = ρ_g + (x_b − x_g)·∇ρ_g,     p_b = B[(ρ_b/ρ0)^γ − 1] + χ,   c_b = c(ρ_b)
    If |det A| < det_threshold (DualSPHysics: 10⁻³) the Shepard value ρ_b = Σ m W / Σ V W is used,
    as English et al. describe; without fluid neighbours ρ_b = ρ0. DualSPHysics mDBC2's kernel-sum
    and condition-number guards (JSphCpu_mdbc.cpp) are options, off by default. The boundary
    particles keep the wall's velocity in every pair term (the original mDBC, "vel = 0").
    `clamp_density` (default) applies DBC's clamp ρ_b ≥ ρ0 (DualSPHysics JSphCpu.cpp) after the
    extrapolation. Layer k lies (offset + k·layer_spacing)·dx behind the wall curve; `layers = 0`
    takes as many as the kernel support needs. The guards, the clamp, the placement and the
    measured figures: docs/plugins/mdbc.md.

Moving walls
    Boundary particles carried with the body by the core, their ghost nodes moved with it (as
    DualSPHysics' MoveMatBound does), the body's velocity in every term (English et al. 2022;
    DualSPHysics SlipMode 1). Wall bodies: the same layers inside each body, ghost nodes mirrored
    across that body's own wall (docs/plugins/mdbc.md "Moving walls").

Usage
    | parameter      | meaning                                                                                                                            | unit | default |
    |----------------|------------------------------------------------------------------------------------------------------------------------------------|------|---------|
    | layers         | boundary-particle layers; 0 = as many as the kernel support needs                                                                  | 1    | 0       |
    | offset         | distance of the first layer behind the wall curve                                                                                  | dx   | 0.5     |
    | layer_spacing  | distance between layers                                                                                                            | dx   | 1.0     |
    | spacing        | spacing of boundary particles along the wall                                                                                       | dx   | 1.0     |
    | det_threshold  | below this abs(det A) the ghost density falls back to Shepard (DualSPHysics: 1e-3)                                                 | 1    | 0.001   |
    | min_kernel_sum | below this Shepard sum (sum V W) the ghost density falls back to Shepard (DualSPHysics mDBC2: 0.1); 0 = off                        | 1    | 0.0     |
    | max_condition  | above this scaled condition number dx^2 |A|inf |A^-1|inf the ghost density falls back to Shepard (DualSPHysics mDBC2: 50); 0 = off | 1    | 0.0     |
    | clamp_density  | clamp the boundary density to >= rho0 after the extrapolation (DBC's clamp, DualSPHysics); false = the extrapolation as written    | bool | true    |

Example
    "boundary": {"name": "mdbc", "params": {"det_threshold": 1e-3}}
    "boundary": {"name": "mdbc", "params": {"max_condition": 50, "min_kernel_sum": 0.1}}   (mDBC2's guards)

Reference
    A. English, J. M. Domínguez, R. Vacondio, A. J. C. Crespo, P. K. Stansby, S. J. Lind,
    L. Chiapponi, M. Gómez-Gesteira, "Modified dynamic boundary conditions (mDBC) for
    general-purpose smoothed particle hydrodynamics (SPH): application to tank sloshing, dam break
    and fish pass problems", Computational Particle Mechanics 9:1–15, 2022,
    doi:10.1007/s40571-021-00403-3. The interpolation: M. B. Liu, G. R. Liu, "Restoring particle
    consistency in smoothed particle hydrodynamics", Applied Numerical Mathematics 56(1):19–36,
    2006, doi:10.1016/j.apnum.2005.02.012. The optional guards: DualSPHysics (github.com/DualSPHysics),
    src/source/JSphCpu_mdbc.cpp, InteractionMdbc2CorrectionT2 (mDBC2).
\*---------------------------------------------------------------------------------------------------*/
#include <vector>

#include <Eigen/Dense>

#include "wallbench/plugin_api.hpp"

namespace wallbench::plugins {

// The sums of the first-order corrected interpolation at one ghost node (the system above).
struct MdbcSums {
  Eigen::Matrix3d a = Eigen::Matrix3d::Zero();
  Eigen::Vector3d rhs = Eigen::Vector3d::Zero();
};

struct MdbcGhostValue {
  double rho;                // ρ at the ghost node
  Eigen::Vector2d gradient;  // ∇ρ at the ghost node (zero with the Shepard value)
  enum class Order { none, shepard, first } order;
};

// When the first-order value is trusted (English et al. 2022: |det A| >= det_threshold; the
// optional guards of DualSPHysics' mDBC2: enough kernel support, a bounded condition number).
struct MdbcGuards {
  double det_threshold = 1e-3;
  double min_kernel_sum = 0.0;  // 0: off
  double max_condition = 0.0;   // 0: off
  double dx = 0.0;              // the condition number's scale
};

// Solves the system (first order) or falls back to Shepard when a guard fails; no neighbours
// (Σ V W = 0): ρ0.
MdbcGhostValue mdbc_ghost_value(const MdbcSums& s, const MdbcGuards& guards, double rho0);

class ModifiedDynamicBoundary final : public BoundaryTreatment {
 public:
  explicit ModifiedDynamicBoundary(const ParameterSet& params);
  static PluginInfo info();

  unsigned stages() const override { return kStageWallParticles; }
  void setup(const SetupContext& ctx, WallParticles& wall) override;
  void refresh_wall_particles(const StepContext& ctx, const FluidParticles& fluid, WallParticles& wall) override;
  nlohmann::json run_summary() const override;

  const std::vector<double>& ghost_x() const { return gx_; }
  const std::vector<double>& ghost_y() const { return gy_; }
  // How the last refresh set each boundary particle's density (for tests and the summary).
  const std::vector<MdbcGhostValue::Order>& last_order() const { return order_; }

 private:
  int layers_param_, layers_ = 0;
  double offset_, layer_spacing_, spacing_;
  MdbcGuards guards_;
  bool clamp_;
  std::vector<double> gx_, gy_;  // ghost nodes (fixed walls: computed once in setup)
  std::vector<MdbcGhostValue::Order> order_;
  std::vector<double> ghost_body_;  // ghost nodes (x, y) at setup: the frame of each particle's body
};

}  // namespace wallbench::plugins
