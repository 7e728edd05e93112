#include "ferrari.hpp"

#include "wallbench/plugins/common/container_frame.hpp"

#include <algorithm>
#include <cmath>

namespace wallbench::plugins {

namespace {
struct Near {
  std::uint32_t w;
  double rx, ry, r2;  // x_i − x_w
  double weight;
};
}  // namespace

PluginInfo Ferrari::info() {
  PluginInfo info{
      "ferrari",
      "1.1",
      "force-free wall particles; each fluid particle point-mirrored through each wall particle in reach, the local "
      "ghost entering its continuity (with the Rusanov density flux) and momentum sums; no stiff force, no tuned constant",
      "M. Ferrari, M. Dumbser, E. F. Toro, A. Armanini, A new 3D parallel SPH scheme for free surface flows, "
      "Computers & Fluids 38(6):1203-1217, 2009, doi:10.1016/j.compfluid.2008.11.012 (boundary conditions with locally "
      "point-mirrored particles x_G = 2x_w - x_i, u_nG = 2U_nw - u_ni; Rusanov density flux c_ij = max(c_i, c_j))",
      {{"weighting", "mirrored_row", "-",
        "mirrored_row: ghost mass m_i*2ds_w/dx (the ghosts of i form one mirrored row at the fluid's spacing: Jacobian 2 of the point "
        "reflection); per_wall_particle: m_i*ds_w/dx (full mass per wall particle at the fluid spacing, the literal rule "
        "[UNVERIFIED]); one_image: kernel-weighted, normalised to one ghost mass per wall"},
       {"spacing", 1.0, "dx", "arc-length spacing of the wall particles (paper: the fluid spacing [UNVERIFIED])"},
       {"offset", 0.0, "dx", "distance of the wall particles behind the wall curve (paper: on the solid surface)"},
       {"artificial_viscosity", true, "bool",
        "include the core's Monaghan viscosity Pi_iG in the ghost pair (the ghost acts like a neighbour); false: the paper's inviscid "
        "wall"},
       {"group_angle_deg", 30.0, "deg", "one_image: wall-particle normals within this angle belong to one wall"},
       {"run_away", "none", "-",
        "none: the published wall alone (a particle pressed against the wall by its neighbours can pass: its own image's force ~ "
        "W'(2d) -> 0); reflect: also return a particle that ended a step outside through the wall, normal velocity reversed "
        "(plugins/common/run_away_reflection.hpp)"},
       {"restitution", 1.0, "-", "run_away = reflect: factor on the returned depth and normal velocity"}}};
  info.moving_walls = {
      true,
      "point-symmetric images in the container frame: u_g = 2 v_w - u for a translating wall (Ferrari et al. 2009 with the wall velocity)",
      ""};
  // Wall bodies (a piston, a gate): markers on each body's surface, each fluid particle mirrored
  // through them in the body's frame (the construction uses only the markers and their normals).
  info.moving_walls.bodies = true;
  return info;
}

Ferrari::Ferrari(const ParameterSet& p)
    : one_image_(p.choice("weighting", {"mirrored_row", "per_wall_particle", "one_image"}) == "one_image"),
      row_factor_(p.text("weighting") == "mirrored_row" ? 2.0 : 1.0),
      viscosity_(p.flag("artificial_viscosity")),
      spacing_(p.number_in("spacing", 0.1, 5.0)),
      offset_(p.number_in("offset", 0.0, 2.0)),
      group_cos_(std::cos(p.number_in("group_angle_deg", 1.0, 89.0) * M_PI / 180.0)),
      run_away_(p.choice("run_away", {"none", "reflect"}) == "reflect", p.number_in("restitution", 0.0, 1.0)) {}

void Ferrari::setup(const SetupContext& ctx, WallParticles& wall) {
  const auto& ph = ctx.physics;
  dx_ = ph.dx;
  h_ = ph.h;
  kernel_ = ph.kernel;
  run_away_.reset(ctx.fluid, ph.dx);
  const double d = offset_ * ph.dx;
  markers_.clear();
  body_run_away_.clear();
  body_names_.clear();
  wall.clear();
  wall.joins_sums = false;  // markers: no force, no part in the core's sums
  wall.wants_density_rate = false;
  wall.positions_change = false;
  // The container's markers on its wall, then each wall body's on its surface (API 4: a body's
  // shape is a solid view, normals into the fluid, offset into the solid), tagged with the body.
  for_each_wall_body(ctx, [&](std::size_t b, const WallBody& body) {
    const auto curve = d > 0 ? body.shape->offset(d) : nullptr;
    const auto& line = curve ? *curve : *body.shape;
    Markers& m = markers_.emplace_back();
    for (const auto& s : line.sample_by_arc_length(spacing_ * ph.dx)) {
      m.x.push_back(s.point.x);
      m.y.push_back(s.point.y);
      m.nx.push_back(s.normal.x);
      m.ny.push_back(s.normal.y);
      m.ds.push_back(0.5 * (s.spacing_prev + s.spacing_next));
      wall.push_back(s.point.x, s.point.y, 0.0, 0.0, ph.eos.rho0, 0.0, ph.eos.c0, ph.fluid_mass, s.normal.x, s.normal.y, 0, -1,
                     static_cast<std::int32_t>(b));
    }
    if (b > 0) {
      body_run_away_.push_back(run_away_);
      body_run_away_.back().reset(ctx.fluid, ph.dx);
      body_names_.push_back(body.name);
    }
  });
  // Reach: the ghost 2x_w − x_i is within i's support 2h iff |x_i − x_w| < h.
  for (auto& m : markers_) m.grid.build(m.x.data(), m.y.data(), m.x.size(), h_);
}

// The wall particles in reach of (xi, yi) with the weight of their ghost (see the header).
#define FERRARI_GATHER(M, XI, YI, NEAR, TAKEN)                                                                          \
  NEAR.clear();                                                                                                         \
  M.grid.for_each_neighbour(XI, YI, M.x.data(), M.y.data(), h_, [&](std::uint32_t w, double rx, double ry, double r2) { \
    if (rx * M.nx[w] + ry * M.ny[w] > 0.0 && r2 > 0.0) NEAR.push_back({w, rx, ry, r2, row_factor_ * M.ds[w] / dx_});    \
  });                                                                                                                   \
  if (one_image_ && !NEAR.empty()) normalise(NEAR, TAKEN);

namespace {
template <class W>
void normalise_groups(std::vector<Near>& near, std::vector<char>& taken, const W& kernel_w, const double* nx, const double* ny,
                      double group_cos, double dx) {
  std::sort(near.begin(), near.end(), [](const Near& a, const Near& b) { return a.r2 < b.r2 || (a.r2 == b.r2 && a.w < b.w); });
  taken.assign(near.size(), 0);
  for (std::size_t k = 0; k < near.size(); ++k) {
    if (taken[k]) continue;
    const std::uint32_t s = near[k].w;
    double sum = 0.0;
    for (std::size_t q = k; q < near.size(); ++q) {
      if (taken[q]) continue;
      if (nx[near[q].w] * nx[s] + ny[near[q].w] * ny[s] >= group_cos) {
        taken[q] = 2;                                                  // in this group
        near[q].weight *= dx * kernel_w(2.0 * std::sqrt(near[q].r2));  // Δs_w W(2 r_iw)
        sum += near[q].weight;
      }
    }
    for (std::size_t q = k; q < near.size(); ++q)
      if (taken[q] == 2) {
        near[q].weight = sum > 0.0 ? near[q].weight / sum : 0.0;
        taken[q] = 1;
      }
  }
}
}  // namespace

std::vector<Ferrari::GhostView> Ferrari::ghosts_of(double xi, double yi) const {
  std::vector<GhostView> out;
  for (const Markers& m : markers_) {
    std::vector<Near> near;
    std::vector<char> taken;
    auto normalise = [&](std::vector<Near>& nr, std::vector<char>& tk) {
      normalise_groups(
          nr, tk, [&](double r) { return kernel_.w(r); }, m.nx.data(), m.ny.data(), group_cos_, dx_);
    };
    FERRARI_GATHER(m, xi, yi, near, taken)
    for (const auto& n : near) out.push_back({2.0 * m.x[n.w] - xi, 2.0 * m.y[n.w] - yi, n.weight});
  }
  return out;
}

template <class K>
void Ferrari::terms(const K& kernel, const Physics& ph, const Markers& m, const FluidParticles& f, WallTerms& out) const {
  const std::size_t n = f.size();
  const double h = ph.h, eta2 = (ph.eta_factor * h) * (ph.eta_factor * h), alpha = ph.alpha, beta = ph.beta;
#pragma omp parallel
  {
    std::vector<Near> near;
    std::vector<char> taken;
    auto normalise = [&](std::vector<Near>& nr, std::vector<char>& tk) {
      normalise_groups(
          nr, tk, [&](double r) { return kernel.w(r); }, m.nx.data(), m.ny.data(), group_cos_, dx_);
    };
#pragma omp for schedule(static)
    for (std::size_t i = 0; i < n; ++i) {
      const double xi = f.x[i], yi = f.y[i];
      FERRARI_GATHER(m, xi, yi, near, taken)
      if (near.empty()) continue;
      const double vxi = f.vx[i], vyi = f.vy[i], rhoi = f.rho[i], pi = f.p[i], ci = f.c[i], mi = f.mass[i];
      const double rhoG = rhoi, pG = pi, cG = ci;  // copied from i
      const double Unw = 0.0;                      // fixed wall: normal velocity of the wall particle
      double ax = 0, ay = 0, drho = 0;
      for (const auto& g : near) {
        if (g.weight <= 0.0) continue;
        const double nx = m.nx[g.w], ny = m.ny[g.w];
        // x_i − x_G = 2 (x_i − x_w)
        const double dx = 2.0 * g.rx, dy = 2.0 * g.ry, r = 2.0 * std::sqrt(g.r2);
        const double fr = kernel.dw_dr(r) / r;
        const double gx = dx * fr, gy = dy * fr;  // ∇_i W_iG
        const double un = vxi * nx + vyi * ny;
        const double vGx = vxi - 2.0 * (un - Unw) * nx, vGy = vyi - 2.0 * (un - Unw) * ny;  // u_nG = 2U_nw − u_n
        const double dvx = vxi - vGx, dvy = vyi - vGy;
        const double mG = g.weight * mi;
        drho += mG * (dvx * gx + dvy * gy);                                   // continuity
        const double cij = std::max(ci, cG);                                  // Rusanov signal speed
        drho += (mG / rhoG) * cij * (rhoi - rhoG) * (dx * gx + dy * gy) / r;  // ≡ 0 since ρ_G = ρ_i
        double pterm = pi / (rhoi * rhoi) + pG / (rhoG * rhoG);
        if (viscosity_) {
          const double vdotx = dvx * dx + dvy * dy;
          if (vdotx < 0.0) {
            const double mu = h * vdotx / (r * r + eta2);
            pterm += (-alpha * 0.5 * (ci + cG) * mu + beta * mu * mu) / (0.5 * (rhoi + rhoG));
          }
        }
        ax -= mG * pterm * gx;
        ay -= mG * pterm * gy;
      }
      out.ax[i] += ax;
      out.ay[i] += ay;
      out.drho[i] += drho;
    }
  }
}

void Ferrari::fixed_wall_terms(const StepContext& ctx, const FluidParticles& fluid, WallTerms& out) {
  ctx.physics.kernel.visit([&](const auto& kernel) { terms(kernel, ctx.physics, markers_.front(), fluid, out); });
}

void Ferrari::fixed_wall_constrain(const StepContext& ctx, FluidParticles& fluid) { run_away_.apply(ctx.container, fluid); }

nlohmann::json Ferrari::save_state() const {
  nlohmann::json j = run_away_.state();
  if (!body_run_away_.empty()) {
    j["bodies_run_away"] = nlohmann::json::array();
    for (const auto& r : body_run_away_) j["bodies_run_away"].push_back(r.state());
  }
  return j;
}

void Ferrari::load_state(const nlohmann::json& state) {
  run_away_.restore(state);
  if (state.contains("bodies_run_away"))
    for (std::size_t b = 0; b < body_run_away_.size() && b < state.at("bodies_run_away").size(); ++b)
      body_run_away_[b].restore(state.at("bodies_run_away").at(b));
}

nlohmann::json Ferrari::run_summary() const {
  std::size_t markers = 0;
  for (const auto& m : markers_) markers += m.x.size();
  nlohmann::json j = {{"wall_particles", markers},
                      {"weighting", one_image_           ? "one_image"
                                    : row_factor_ == 2.0 ? "mirrored_row"
                                                         : "per_wall_particle"}};
  j.update(run_away_.summary());
  if (run_away_.enabled())
    for (std::size_t b = 0; b < body_run_away_.size(); ++b) j["bodies"][body_names_[b]] = body_run_away_[b].summary();
  return j;
}

void Ferrari::add_wall_terms(const StepContext& ctx, const FluidParticles& fluid, WallParticles&, WallTerms& out) {
  common::wall_terms_in_frame(frame_, ctx, fluid, out,
                              [&](const StepContext& c, const FluidParticles& f, WallTerms& o) { fixed_wall_terms(c, f, o); });
  // Each wall body's in its own frame when it moves (relative positions and velocities).
  if (ctx.motion)
    for (std::size_t b = 1; b < markers_.size() && b < ctx.motion->bodies.size(); ++b)
      common::wall_terms_in_body_frame(body_frame_, ctx, b, fluid, out, [&](const StepContext& c, const FluidParticles& f, WallTerms& o) {
        c.physics.kernel.visit([&](const auto& kernel) { terms(kernel, c.physics, markers_[b], f, o); });
      });
}
void Ferrari::constrain(const StepContext& ctx, FluidParticles& fluid) {
  common::constraint_in_frame(frame_, ctx, fluid, [&](const StepContext& c, FluidParticles& f) { fixed_wall_constrain(c, f); });
  // Each wall body's run-away return (run_away = reflect) in its frame when it moves.
  if (ctx.motion)
    for (std::size_t b = 1; b < markers_.size() && b < ctx.motion->bodies.size(); ++b)
      common::constraint_in_body_frame(body_frame_, ctx, b, fluid,
                                       [&](const StepContext& c, FluidParticles& f) { body_run_away_[b - 1].apply(c.container, f); });
}

}  // namespace wallbench::plugins
