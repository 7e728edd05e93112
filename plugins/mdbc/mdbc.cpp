#include "mdbc.hpp"

#include <algorithm>
#include <cmath>

#include "wallbench/plugins/common/wall_layers.hpp"

namespace wallbench::plugins {

MdbcGhostValue mdbc_ghost_value(const MdbcSums& s, const MdbcGuards& guards, double rho0) {
  using Order = MdbcGhostValue::Order;
  if (!(s.a(0, 0) > 0.0)) return {rho0, Eigen::Vector2d::Zero(), Order::none};
  const MdbcGhostValue shepard{s.rhs(0) / s.a(0, 0), Eigen::Vector2d::Zero(), Order::shepard};
  // DualSPHysics' mDBC2 guard: a ghost node whose kernel is mostly empty takes the Shepard value.
  if (s.a(0, 0) < guards.min_kernel_sum) return shepard;
  if (!(std::abs(s.a.determinant()) >= guards.det_threshold)) return shepard;
  if (guards.max_condition > 0.0) {
    // The scaled infinity-norm condition number of DualSPHysics' mDBC2, dx² ‖A‖∞ ‖A⁻¹‖∞.
    const double condition =
        guards.dx * guards.dx * s.a.cwiseAbs().rowwise().sum().maxCoeff() * s.a.inverse().cwiseAbs().rowwise().sum().maxCoeff();
    if (!(condition <= guards.max_condition)) return shepard;
  }
  // First order (Liu & Liu 2006): the corrected interpolation of ρ and ∇ρ at the ghost node.
  const Eigen::Vector3d sol = s.a.partialPivLu().solve(s.rhs);
  if (!sol.allFinite()) return shepard;
  return {sol(0), sol.tail<2>(), Order::first};
}

PluginInfo ModifiedDynamicBoundary::info() {
  PluginInfo info{
      "mdbc",
      "1.1",
      "modified DBC: boundary particles whose density is extrapolated from a ghost node mirrored into the fluid (first-order "
      "corrected, Shepard fallback)",
      "A. English, J. M. Dominguez, R. Vacondio, A. J. C. Crespo, P. K. Stansby, S. J. Lind, L. Chiapponi, M. Gomez-Gesteira, "
      "Modified dynamic boundary conditions (mDBC) for general-purpose smoothed particle hydrodynamics (SPH): application to "
      "tank sloshing, dam break and fish pass problems, Computational Particle Mechanics 9:1-15, 2022, doi:10.1007/s40571-021-00403-3; "
      "interpolation: M. B. Liu, G. R. Liu, Restoring particle consistency in SPH, Applied Numerical Mathematics 56:19-36, 2006",
      {{"layers", 0, "1", "boundary-particle layers; 0 = as many as the kernel support needs"},
       {"offset", 0.5, "dx", "distance of the first layer behind the wall curve"},
       {"layer_spacing", 1.0, "dx", "distance between layers"},
       {"spacing", 1.0, "dx", "spacing of boundary particles along the wall"},
       {"det_threshold", 1e-3, "1", "below this abs(det A) the ghost density falls back to Shepard (DualSPHysics: 1e-3)"},
       {"min_kernel_sum", 0.0, "1",
        "below this Shepard sum (sum V W) the ghost density falls back to Shepard (DualSPHysics mDBC2: 0.1); 0 = off"},
       {"max_condition", 0.0, "1",
        "above this scaled condition number dx^2 |A|inf |A^-1|inf the ghost density falls back to Shepard (DualSPHysics mDBC2: 50); 0 "
        "= off"},
       {"clamp_density", true, "bool",
        "clamp the boundary density to >= rho0 after the extrapolation (DBC's clamp, DualSPHysics); false = the extrapolation as "
        "written"}}};
  info.moving_walls = {true,
                       "boundary particles and their ghost nodes carried with the body; the particle keeps the body velocity in every term "
                       "(English et al. 2022, DualSPHysics SlipMode 1 \"DBC vel=0\")",
                       ""};
  // Wall bodies (a piston, a gate): layers inside each solid, ghost nodes mirrored across and
  // carried with the particle's own body (DualSPHysics' mDBC applies to every boundary object).
  info.moving_walls.bodies = true;
  return info;
}

ModifiedDynamicBoundary::ModifiedDynamicBoundary(const ParameterSet& p)
    : layers_param_(p.integer("layers")),
      offset_(p.number_in("offset", 0.0, 10.0)),
      layer_spacing_(p.number_in("layer_spacing", 0.1, 10.0)),
      spacing_(p.number_in("spacing", 0.1, 10.0)),
      guards_{p.number_in("det_threshold", 0.0, 1.0), p.number_in("min_kernel_sum", 0.0, 1.0), p.number_in("max_condition", 0.0, 1e12),
              0.0},
      clamp_(p.flag("clamp_density")) {
  if (layers_param_ < 0 || layers_param_ > 10)
    throw InputError(p.where() + "/layers", "must be between 0 and 10, got " + std::to_string(layers_param_),
                     "use 0 (as many as the kernel support needs)");
}

void ModifiedDynamicBoundary::setup(const SetupContext& ctx, WallParticles& wall) {
  wall.joins_sums = true;
  wall.wants_density_rate = false;  // the density is set from the ghost node, not integrated
  wall.positions_change = false;
  wall.viscosity = WallViscosity::same_velocity;  // v_b = 0 in every term
  guards_.dx = ctx.physics.dx;
  layers_ = layers_param_ > 0 ? layers_param_ : common::layers_for_support(ctx.physics, offset_, layer_spacing_);
  // The container's layers behind its wall, each wall body's inside its solid (API 4), each
  // particle tagged with its body; its ghost node is mirrored across that body's own wall.
  common::place_wall_layers_in_bodies(ctx, layers_, offset_, layer_spacing_, spacing_, wall);
  std::vector<const geometry::Container*> shapes;
  for_each_wall_body(ctx, [&](std::size_t, const WallBody& w) { shapes.push_back(w.shape); });
  const std::size_t n = wall.size();
  gx_.resize(n);
  gy_.resize(n);
  order_.assign(n, MdbcGhostValue::Order::none);
  ghost_body_.clear();
  for (std::size_t b = 0; b < n; ++b) {
    const auto c = shapes.at(static_cast<std::size_t>(wall.body[b]))->closest({wall.x[b], wall.y[b]});
    gx_[b] = 2.0 * c.point.x - wall.x[b];
    gy_[b] = 2.0 * c.point.y - wall.y[b];
    ghost_body_.insert(ghost_body_.end(), {gx_[b], gy_[b]});  // carried with the body when it moves
    wall.nx[b] = c.normal.x;                                  // the normal of the mirror (the wall at the closest point)
    wall.ny[b] = c.normal.y;
  }
}

void ModifiedDynamicBoundary::refresh_wall_particles(const StepContext& ctx, const FluidParticles& f, WallParticles& wall) {
  const auto& ph = ctx.physics;
  const auto& eos = ph.eos;
  const NeighbourGrid& grid = *ctx.fluid_grid;  // API 3: current for `f` in this stage
  const double support = ph.kernel.support();
  const std::size_t nw = wall.size();
  const double* fx = f.x.data();
  const double* fy = f.y.data();
  const double* fm = f.mass.data();
  const double* frho = f.rho.data();
  // A moving wall carries its ghost nodes (DualSPHysics maps x_b + n_b with the motion): the
  // boundary particles themselves the core carried (API 4). Each node moves with its particle's
  // body; one at rest stands where setup put it.
  if (ctx.motion && ctx.motion->moving())
    for (std::size_t b = 0; b < nw; ++b) {
      const BodyKinematics& k = ctx.motion->bodies[static_cast<std::size_t>(wall.body[b])].kinematics;
      const geometry::Point2 g0{ghost_body_[2 * b], ghost_body_[2 * b + 1]};
      const geometry::Point2 g = k.moving ? k.to_world(g0) : g0;
      gx_[b] = g.x;
      gy_[b] = g.y;
    }
  ph.kernel.visit([&](const auto& kernel) {
#pragma omp parallel for schedule(static)
    for (std::size_t b = 0; b < nw; ++b) {
      MdbcSums s;
      grid.for_each_neighbour(gx_[b], gy_[b], fx, fy, support, [&](std::uint32_t j, double rx, double ry, double r2) {
        // rx, ry = x_g − x_f; d = x_f − x_g = −r; ∇_gW_gf = r W′/|r|.
        const double r = std::sqrt(r2);
        const double w = kernel.w(r), fr = r > 0.0 ? kernel.dw_dr_over_r(r) : 0.0;
        const double dxg = -rx, dyg = -ry, wx = rx * fr, wy = ry * fr;
        const double m = fm[j], v = m / frho[j];
        s.a(0, 0) += v * w;
        s.a(0, 1) += v * dxg * w;
        s.a(0, 2) += v * dyg * w;
        s.a(1, 0) += v * wx;
        s.a(1, 1) += v * dxg * wx;
        s.a(1, 2) += v * dyg * wx;
        s.a(2, 0) += v * wy;
        s.a(2, 1) += v * dxg * wy;
        s.a(2, 2) += v * dyg * wy;
        s.rhs(0) += m * w;
        s.rhs(1) += m * wx;
        s.rhs(2) += m * wy;
      });
      const MdbcGhostValue g = mdbc_ghost_value(s, guards_, eos.rho0);
      double rho = g.rho + (wall.x[b] - gx_[b]) * g.gradient(0) + (wall.y[b] - gy_[b]) * g.gradient(1);
      if (clamp_) rho = std::max(rho, eos.rho0);
      wall.rho[b] = rho;
      wall.p[b] = eos.pressure(rho);
      wall.c[b] = eos.sound_speed(rho);
      order_[b] = g.order;
    }
  });
}

nlohmann::json ModifiedDynamicBoundary::run_summary() const {
  std::int64_t first = 0, shepard = 0;
  for (const auto o : order_) {
    first += o == MdbcGhostValue::Order::first;
    shepard += o == MdbcGhostValue::Order::shepard;
  }
  return {{"layers", layers_},
          {"det_threshold", guards_.det_threshold},
          {"min_kernel_sum", guards_.min_kernel_sum},
          {"max_condition", guards_.max_condition},
          {"clamp_density", clamp_},
          {"last_refresh_first_order", first},
          {"last_refresh_shepard", shepard},
          {"last_refresh_no_neighbours", static_cast<std::int64_t>(order_.size()) - first - shepard}};
}

}  // namespace wallbench::plugins
