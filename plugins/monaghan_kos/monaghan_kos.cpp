#include "monaghan_kos.hpp"

#include "wallbench/plugins/common/container_frame.hpp"

namespace wallbench::plugins {

PluginInfo MonaghanKos::info() {
  PluginInfo info{
      "monaghan_kos",
      "1.1",
      "Monaghan-Kos repulsive boundary particles: f = n R(psi) P(xi) eps(z, u_perp) from one line of BPs on the wall (SPHysics form)",
      "J. J. Monaghan, A. Kos, Solitary waves on a Cretan beach, J. Waterway, Port, Coastal and Ocean Eng. 125(3):145-154, 1999; "
      "form of B. D. Rogers, R. A. Dalrymple, SPH modeling of tsunami waves, in Advanced Numerical Models for Simulating Tsunami "
      "Waves and Runup, World Scientific, 2008, as in the SPHysics v2.2 guide sec. 2.4, eqs. 2.12-2.18 (variants: SPHysics 2D "
      "monaghanBC_2D.f, celij_BC_Monaghan_2D.f)",
      {{"A_factor", 0.01, "1", "A = A_factor c_i^2 / h (SPHysics guide eq. 2.14)"},
       {"p_profile", "sphysics_pi", "-",
        "tangential profile: sphysics_pi = 1/2[1+cos(pi|xi|/db)], |xi| < db (dissertation 5.1.1, monaghanBC_2D.f; sums to 1 "
        "between neighbours); published_2pi = 1/2[1+cos(2 pi xi/db)], |xi| <= db/2 (SPHysics guide eq. 2.15, zero midway between BPs)"},
       {"eps_u_factor", 20.0, "1", "eps(u_perp) = factor |u_perp|/c0 when approaching (guide eq. 2.18: 20; monaghanBC_2D.f: 40)"},
       {"eps_z_min", 0.02, "1", "eps(z) above the still-water level (guide eq. 2.17)"},
       {"h_swl", 0.0, "m",
        "still-water level h0 above the container's lowest point (guide eq. 2.17); 0 = the fall height H (dam break: initial column "
        "height)"},
       {"offset", 0.0, "dx", "distance of the BP line behind the wall curve (SPHysics: BPs on the wall)"},
       {"spacing", 1.0, "dx", "BP spacing db along the wall (SPHysics: the fluid spacing)"},
       {"visc_wall", 0.0, "m^2/s", "SPHysics wall friction nu_wall (celij_BC_Monaghan_2D.f); 0 = off, free slip as published"}}};
  info.moving_walls = {true,
                       "evaluated in the container frame: boundary particles move with the wall, the approach factor uses the relative "
                       "normal velocity (v_i - v_b).n (SPHysics movingPaddle_2D.f, monaghanBC_2D.f); wall bodies: one BP line per body, "
                       "each acting in that body's frame",
                       ""};
  info.moving_walls.bodies = true;  // one BP line per body, each evaluated in that body's frame
  return info;
}

MonaghanKos::MonaghanKos(const ParameterSet& p)
    : A_factor_(p.number_in("A_factor", 0.0, 100.0)),
      eps_u_factor_(p.number_in("eps_u_factor", 0.0, 1000.0)),
      eps_z_min_(p.number_in("eps_z_min", 0.0, 1.0)),
      h_swl_param_(p.number_in("h_swl", 0.0, 1e6)),
      offset_(p.number_in("offset", -0.49, 10.0)),
      spacing_(p.number_in("spacing", 0.1, 10.0)),
      visc_wall_(p.number_in("visc_wall", 0.0, 1e3)) {
  profile_name_ = p.choice("p_profile", {"published_2pi", "sphysics_pi"});
  profile_ = profile_name_ == "sphysics_pi" ? Profile::sphysics_pi : Profile::published_2pi;
}

void MonaghanKos::setup(const SetupContext& ctx, WallParticles& wall) {
  const auto& ph = ctx.physics;
  h_swl_ = common::height_or_fall_height(h_swl_param_, ph);
  // Reach: q = ψ/(2h) < 1 and |ξ| < Δb (the wider, π support); the friction uses the kernel support 2h.
  const double reach = std::hypot(2.0 * ph.h, spacing_ * ph.dx) * (1.0 + 1e-9);
  // One BP line per wall body: the container's on its curve, a body's on its faces (a solid view:
  // offset > 0 into the solid), in the body's own frame. ε(z) from each BP's elevation above the
  // container's lowest point along −g at t = 0, whichever body it is on.
  markers_.clear();
  eps_z_.clear();
  for_each_wall_body(ctx, [&](std::size_t body, const WallBody& w) {
    const geometry::Container& shape = body == 0 ? ctx.container : *w.shape;
    auto& m = markers_.emplace_back();
    m.place(shape, ph, offset_ * ph.dx, spacing_ * ph.dx, reach, ctx.container);
    auto& eps = eps_z_.emplace_back(m.size());
    for (std::size_t b = 0; b < m.size(); ++b) eps[b] = eps_depth(m.elevation[b] - h_swl_, h_swl_, eps_z_min_);
  });
  common::publish_bodies(markers_, wall, ph, ph.fluid_mass);
}

void MonaghanKos::fixed_wall_terms(const StepContext& ctx, const FluidParticles& fluid, WallTerms& out, std::size_t body) {
  const auto& ph = ctx.physics;
  const double h = ph.h, c0 = ph.eos.c0, inv_h = 1.0 / h;
  const double eta2 = (ph.eta_factor * h) * (ph.eta_factor * h), support = ph.kernel.support();
  const auto& m = markers_[body];
  const Profile prof = profile_;
  const double A_factor = A_factor_, eps_u = eps_u_factor_, nu = visc_wall_;
  const double* eps_z = eps_z_[body].data();
  ph.kernel.visit([&](const auto& kernel) {
    common::gather_wall_terms(fluid, m, out, [&](std::size_t i, std::uint32_t b, double dx, double dy, double r2, double& ax, double& ay) {
      const double vx = fluid.vx[i], vy = fluid.vy[i];
      // Repulsion (guide eq. 2.12): ψ, ξ relative to the BP's normal and tangent (monaghanBC_2D.f).
      const double psi = dx * m.nx[b] + dy * m.ny[b];
      if (psi > 0.0) {
        const double xi = dx * m.tx[b] + dy * m.ty[b];
        const double db = xi > 0.0 ? m.db_next[b] : m.db_prev[b];
        const double P = profile(prof, xi, db);
        if (P > 0.0) {
          const double ci = fluid.c[i];
          const double A = A_factor * ci * ci * inv_h;                    // eq. 2.14
          const double R = normal_profile(psi, h, A);                     // eq. 2.13
          const double u_perp = vx * m.nx[b] + vy * m.ny[b];              // v_BP = 0 (in its frame)
          const double eps = eps_z[b] + eps_velocity(u_perp, c0, eps_u);  // eqs. 2.16–2.18
          const double f = R * P * eps;
          ax += f * m.nx[b];
          ay += f * m.ny[b];
        }
      }
      // SPHysics wall friction (celij_BC_Monaghan_2D.f): V_a ν_wall (r_ab·∇W)/(r²+η²) v_ab, v_b = 0.
      if (nu > 0.0 && r2 > 0.0 && r2 < support * support) {
        const double r = std::sqrt(r2);
        const double coef = fluid.mass[i] / fluid.rho[i] * nu * (r * kernel.dw_dr(r)) / (r2 + eta2);
        ax += coef * vx;
        ay += coef * vy;
      }
    });
  });
}

nlohmann::json MonaghanKos::run_summary() const {
  nlohmann::json s = {{"p_profile", profile_name_},
                      {"h_swl_used", h_swl_},
                      {"eps_u_factor", eps_u_factor_},
                      {"note", "no force for psi <= 0 (as published): a particle that reaches the BP line is not pushed back"}};
  common::summarise_markers(markers_, s);
  return s;
}

// The fixed-wall terms of each body's BPs, in that body's frame (relative position and velocity).
void MonaghanKos::add_wall_terms(const StepContext& ctx, const FluidParticles& fluid, WallParticles&, WallTerms& out) {
  common::wall_terms_over_bodies(
      frame_, ctx, markers_.size(), fluid, out,
      [&](const StepContext& c, const FluidParticles& f, WallTerms& o, std::size_t body) { fixed_wall_terms(c, f, o, body); });
}

}  // namespace wallbench::plugins
