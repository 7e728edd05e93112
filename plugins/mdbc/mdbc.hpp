#pragma once
/*---------------------------------------------------------------------------------------------------*\
  mdbc — modified dynamic boundary condition (English et al. 2022; DualSPHysics' mDBC)

Description
    Fixed boundary particles in layers behind the wall (as `dynamic`), in the fluid's continuity and
    momentum sums, whose density is not integrated but set before every evaluation from the fluid
    around a ghost node mirrored across the wall into the fluid (plugin API 3: the refresh stage
    gets the core's fluid neighbour grid):
      x_g = 2 x_c − x_b,   x_c the closest point of the wall curve (geometry/, CGAL)
    — along the inward normal for a flat wall, a point mirror through the vertex behind a convex
    corner (DualSPHysics' corner rule). At x_g the density and its gradient are interpolated to first
    order by the kernel-corrected SPH interpolation of Liu & Liu (2006): the Taylor expansion
    ρ_f ≈ ρ_g + (x_f − x_g)·∇ρ_g, weighted by W_gf V_f and by ∇_gW_gf V_f (V_f = m_f/ρ_f), gives
      ⎡ Σ V W        Σ V d_x W        Σ V d_y W      ⎤ ⎡ ρ_g    ⎤   ⎡ Σ m W    ⎤
      ⎢ Σ V ∂_xW     Σ V d_x ∂_xW     Σ V d_y ∂_xW   ⎥ ⎢ ∂_xρ_g ⎥ = ⎢ Σ m ∂_xW ⎥ ,   d = x_f − x_g
      ⎣ Σ V ∂_yW     Σ V d_x ∂_yW     Σ V d_y ∂_yW   ⎦ ⎣ ∂_yρ_g ⎦   ⎣ Σ m ∂_yW ⎦
    (exact for a linear density field; solved with Eigen). Then the density is extrapolated
    linearly from the ghost node back to the boundary particle (English et al. 2022):
      ρ_b = ρ_g + (x_b − x_g)·∇ρ_g,     p_b = B[(ρ_b/ρ0)^γ − 1] + χ,   c_b = c(ρ_b)
    When the matrix is ill-conditioned (a ghost node near the free surface or with few neighbours),
    |det A| < det_threshold (DualSPHysics: 10⁻³; A is dimensionless, its diagonal ≈ 1 in the bulk),
    the zeroth-order Shepard value is used instead, ρ_b = Σ m W / Σ V W, as English et al. describe;
    without fluid neighbours ρ_b = ρ0. Two further guards of DualSPHysics' later mDBC2
    (JSphCpu_mdbc.cpp), off by default since the paper has only the determinant, send a ghost node
    to the Shepard value too: a nearly empty kernel (Σ V W < min_kernel_sum; mDBC2: 0.1) and a
    badly conditioned matrix (dx² ‖A‖∞ ‖A⁻¹‖∞ > max_condition; mDBC2: 50). The determinant alone
    passes a ghost node in a thin fluid wedge (the 20° contact line of experiments/tilted_tank.json)
    whose one-sided gradient, extrapolated over |x_b − x_g|, kicks the fluid there; measured in
    docs/plugins/mdbc.md. mDBC2's other changes (pressure cloning along the normal instead of the
    gradient, switching off an unsubmerged ghost, slip modes) are not implemented.
    The boundary particles do not move and their velocity is the wall's (0) in every pair term:
    this is the original mDBC ("vel = 0" in DualSPHysics), not the later no-slip/free-slip variants. `clamp_density` (on by default) applies the clamp ρ_b ≥ ρ0
    that DualSPHysics applies to its DBC boundary particles ("to prevent absorption of fluid
    particles by boundaries", JSphCpu.cpp) after the extrapolation: a fluid in tension next to
    the wall extrapolates ρ_b < ρ0, a negative wall pressure that pulls the fluid through the
    wall. Without it (false: the extrapolation as written; whether DualSPHysics clamps after its
    mDBC correction is not verified here) the coarse dam break lets 6 particles through the walls
    and a falling block in a box diverges (docs/plugins/mdbc.md).

    Placement: layer k at (offset + k·layer_spacing)·dx behind the container curve, sampled at equal
    arc length (spacing·dx) by geometry/, not staggered; with offset = 0.5 the wall curve lies dx/2
    in front of the first layer (DualSPHysics' boundary interface "at dp/2"). `layers = 0` takes
    ceil((2h/dx − offset)/layer_spacing) layers (3 for h = 1.3 dx).

Moving walls
    Boundary particles carried with the body by the core, their ghost nodes moved with it (x_b + n_b
    mapped by the motion, as DualSPHysics' MoveMatBound does); the particle keeps the body's
    velocity in every term: English et al. (2022)'s original mode, DualSPHysics SlipMode 1 ("DBC
    vel=0").
    Wall bodies (a piston, a gate; plugin API 4): the same layers inside each body's solid, each
    particle tagged with its body, so the core carries it with that body; its ghost node is mirrored
    across that body's own wall at setup and moved with that body (DualSPHysics applies mDBC to every
    boundary object alike). A body's corners are 270° seen from the fluid: the ghost nodes mirror
    across the faces, none into the quadrant beyond a corner.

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
