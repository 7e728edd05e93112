#include "adami_2012.hpp"

#include <algorithm>
#include <cmath>

#include "wallbench/plugins/common/wall_layers.hpp"

namespace wallbench::plugins {

AdamiWallState adami_wall_state(const AdamiSums& s, double gx, double gy, const TaitEOS& eos, bool clip_negative) {
  if (!(s.w > 1e-14)) return {eos.background, eos.rho0, eos.c0, 0.0, 0.0};  // PySPH's guard
  const double inv = 1.0 / s.w;
  double p = (s.pw + gx * s.rho_rx + gy * s.rho_ry) * inv;  // eq. 27; (gx, gy) = g − a_w
  if (clip_negative) p = std::max(p, 0.0);
  // Eq. 28: the Tait EOS inverted at p − χ. A tension below −B has no density; it is floored at
  // (1e-6)^(1/γ) ρ0 (never reached in the measured runs, docs/plugins/adami_2012.md).
  const double rho = eos.rho0 * std::pow(std::max((p - eos.background) / eos.B() + 1.0, 1e-6), 1.0 / eos.gamma);
  return {p, rho, eos.sound_speed(rho), s.vx * inv, s.vy * inv};  // ṽ_w: eq. 22
}

PluginInfo Adami2012::info() {
  PluginInfo info{
      "adami_2012",
      "1.0",
      "generalized wall: dummy particles with pressure extrapolated from the fluid (hydrostatic term), EOS-inverted density, no-slip dummy "
      "velocity",
      "S. Adami, X. Y. Hu, N. A. Adams, A generalized wall boundary condition for smoothed particle hydrodynamics, "
      "Journal of Computational Physics 231(21):7057-7075, 2012, doi:10.1016/j.jcp.2012.05.005 (eqs. 22, 23, 27, 28)",
      {{"layers", 0, "1", "wall-particle layers; 0 = as many as the kernel support needs (ceil((2h/dx - offset)/layer_spacing))"},
       {"offset", 0.5, "dx", "distance of the first layer behind the wall curve"},
       {"layer_spacing", 1.0, "dx", "distance between layers"},
       {"spacing", 1.0, "dx", "spacing of wall particles along the wall"},
       {"slip", "no_slip", "choice", "no_slip: viscous term with 2 v_w - v~_w (Adami et al. 2012 eq. 23); free_slip: no viscous term"},
       {"clip_negative_pressure", false, "bool", "clip the extrapolated wall pressure at 0 (TrixiParticles); off = eq. 27 as written"}}};
  info.moving_walls = {true,
                       "dummy particles carried with the body; eq. 27 with the wall acceleration, p_w = [sum p_f W + (g - a_w).sum rho_f "
                       "r_wf W]/sum W; continuity with v_w, viscosity with 2 v_w - v~_w (Adami et al. 2012, eqs. 22, 23, 27)",
                       ""};
  // Wall bodies (a piston, a gate): dummy layers inside each solid; a_w in eq. 27 and v_w in eq. 23
  // are the dummy particle's own body's (Adami et al. 2012, sec. 2.3: the wall's prescribed motion).
  info.moving_walls.bodies = true;
  return info;
}

Adami2012::Adami2012(const ParameterSet& p)
    : layers_param_(p.integer("layers")),
      offset_(p.number_in("offset", 0.0, 10.0)),
      layer_spacing_(p.number_in("layer_spacing", 0.1, 10.0)),
      spacing_(p.number_in("spacing", 0.1, 10.0)),
      no_slip_(p.choice("slip", {"no_slip", "free_slip"}) == "no_slip"),
      clip_(p.flag("clip_negative_pressure")) {
  if (layers_param_ < 0 || layers_param_ > 10)
    throw InputError(p.where() + "/layers", "must be between 0 and 10, got " + std::to_string(layers_param_),
                     "use 0 (as many as the kernel support needs)");
}

void Adami2012::setup(const SetupContext& ctx, WallParticles& wall) {
  wall.joins_sums = true;
  wall.wants_density_rate = false;
  wall.positions_change = false;
  // Continuity sees the wall's velocity (vx, vy = 0); the viscous term the dummy velocity (vvx, vvy).
  wall.viscosity = no_slip_ ? WallViscosity::own_velocity : WallViscosity::none;
  layers_ = layers_param_ > 0 ? layers_param_ : common::layers_for_support(ctx.physics, offset_, layer_spacing_);
  // The container's layers behind its wall, each wall body's inside its solid (API 4), each
  // particle tagged with its body.
  common::place_wall_layers_in_bodies(ctx, layers_, offset_, layer_spacing_, spacing_, wall);
}

void Adami2012::refresh_wall_particles(const StepContext& ctx, const FluidParticles& f, WallParticles& wall) {
  const auto& ph = ctx.physics;
  const NeighbourGrid& grid = *ctx.fluid_grid;  // API 3: current for `f` in this stage
  const double support = ph.kernel.support();
  const std::size_t nw = wall.size();
  const double* fx = f.x.data();
  const double* fy = f.y.data();
  const double* fvx = f.vx.data();
  const double* fvy = f.vy.data();
  const double* fp = f.p.data();
  const double* frho = f.rho.data();
  // The core carried the dummy particles with their bodies (API 4); a_w is each one's own body's.
  const WallMotion* motion = ctx.motion;
  const BodyKinematics& container = ctx.container_kinematics();
  const bool moving = motion ? motion->moving() : container.moving;
  ph.kernel.visit([&](const auto& kernel) {
#pragma omp parallel for schedule(static)
    for (std::size_t b = 0; b < nw; ++b) {
      AdamiSums s;
      grid.for_each_neighbour(wall.x[b], wall.y[b], fx, fy, support, [&](std::uint32_t j, double dx, double dy, double r2) {
        const double w = kernel.w(std::sqrt(r2));  // dx, dy = x_w − x_f = r_wf
        s.w += w;
        s.pw += fp[j] * w;
        s.rho_rx += frho[j] * dx * w;
        s.rho_ry += frho[j] * dy * w;
        s.vx += fvx[j] * w;
        s.vy += fvy[j] * w;
      });
      // Eq. 27 with the acceleration of the dummy particle's body there (a_w = 0 for a fixed wall).
      geometry::Point2 aw{};
      if (moving) {
        const BodyKinematics& k = motion ? motion->bodies[static_cast<std::size_t>(wall.body[b])].kinematics : container;
        if (k.moving) aw = k.acceleration_at({wall.x[b], wall.y[b]});
      }
      const AdamiWallState st = adami_wall_state(s, ph.gx - aw.x, ph.gy - aw.y, ph.eos, clip_);
      wall.p[b] = st.p;
      wall.rho[b] = st.rho;
      wall.c[b] = st.c;
      wall.vvx[b] = 2.0 * wall.vx[b] - st.vx;  // eq. 23, v_w = (vx, vy) as the core carried it
      wall.vvy[b] = 2.0 * wall.vy[b] - st.vy;
    }
  });
}

nlohmann::json Adami2012::run_summary() const {
  return {{"layers", layers_}, {"slip", no_slip_ ? "no_slip" : "free_slip"}, {"clip_negative_pressure", clip_}};
}

}  // namespace wallbench::plugins
