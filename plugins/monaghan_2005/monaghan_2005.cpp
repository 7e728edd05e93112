#include "monaghan_2005.hpp"

#include "wallbench/plugins/common/container_frame.hpp"

#include <limits>

namespace wallbench::plugins {

PluginInfo Monaghan2005::info() {
  PluginInfo info{
      "monaghan_2005",
      "1.1",
      "Monaghan (2005) boundary force: f = m_k/(m_a+m_k) (beta/y) F(y/h) chi(x) n_k from one line of boundary particles",
      "J. J. Monaghan, Smoothed particle hydrodynamics, Rep. Prog. Phys. 68(8):1703-1759, 2005, doi:10.1088/0034-4885/68/8/R01 "
      "(boundary forces: Gamma(y) = (beta/y) F(q), beta = 0.02 c^2, chi(x) = 1 - |x|/dp); as implemented in PySPH "
      "pysph/sph/boundary_equations.py MonaghanBoundaryForce",
      {{"beta_factor", 0.02, "1", "beta = beta_factor c_a^2 (Monaghan 2005; PySPH MonaghanBoundaryForce)"},
       {"mass_ratio", 1.0, "1", "boundary-particle mass m_k in units of the fluid particle mass (same mass: factor 1/2)"},
       {"offset", 0.0, "dx", "distance of the boundary line behind the wall curve (0: on the wall)"},
       {"spacing", 1.0, "dx", "boundary-particle spacing dp along the wall (chi support)"},
       {"dt_stiffness_factor", 0.1, "1",
        "dt <= factor / omega, omega^2 = sum_k m_k/(m_a+m_k) chi |dGamma/dy| (the 1/y layer of Gamma; leapfrog stable below 2, 0.1 as "
        "lennard_jones); 0 = no extra bound (then a particle can step over the 1/y layer in one step)"}}};
  info.moving_walls = {
      true,
      "evaluated in the container frame: the positional force of the moved boundary particles and their rotated normals (Monaghan 2005); "
      "wall bodies: one boundary line per body, each acting in that body's frame",
      ""};
  info.moving_walls.bodies = true;  // one boundary line per body, each evaluated in that body's frame
  return info;
}

Monaghan2005::Monaghan2005(const ParameterSet& p)
    : beta_factor_(p.number_in("beta_factor", 0.0, 100.0)),
      mass_ratio_(p.number_in("mass_ratio", 1e-6, 1e6)),
      offset_(p.number_in("offset", -0.49, 10.0)),
      spacing_(p.number_in("spacing", 0.1, 10.0)),
      dt_factor_(p.number_in("dt_stiffness_factor", 0.0, 2.0)) {}

void Monaghan2005::setup(const SetupContext& ctx, WallParticles& wall) {
  const auto& ph = ctx.physics;
  // Reach: q = y/h ≤ 2 and |x| ≤ Δp.
  const double reach = std::hypot(2.0 * ph.h, spacing_ * ph.dx) * (1.0 + 1e-9);
  // One boundary line per wall body: the container's on its curve, a body's on its faces (a solid
  // view: offset > 0 into the solid), in the body's own frame. A body's corners are re-entrant
  // seen from the fluid (a plate's are 270°), so its corner particles take the rule above.
  markers_.clear();
  reentrant_.clear();
  reentrant_count_ = 0;
  for_each_wall_body(ctx, [&](std::size_t body, const WallBody& w) {
    const geometry::Container& shape = body == 0 ? ctx.container : *w.shape;
    auto& m = markers_.emplace_back();
    m.place(shape, ph, offset_ * ph.dx, spacing_ * ph.dx, reach, ctx.container);
    // Re-entrant corners of the sampled line (the corners sample_by_arc_length always samples).
    const auto moved = offset_ != 0.0 ? shape.offset(offset_ * ph.dx) : nullptr;
    const auto& line = moved ? *moved : shape;
    auto& reentrant = reentrant_.emplace_back(m.size(), 0);
    const std::size_t nb = m.size();
    for (const auto& c : line.corners()) {
      if (!c.reentrant() || nb < 3) continue;
      for (std::size_t b = 0; b < nb; ++b)
        if (std::hypot(m.x[b] - c.point.x, m.y[b] - c.point.y) < 1e-9 * ph.dx) {
          reentrant[b] = 1;
          ++reentrant_count_;
        }
    }
  });
  common::publish_bodies(markers_, wall, ph, mass_ratio_ * ph.fluid_mass);
}

// The geometry of boundary particle b for a fluid particle at r_ak = (dx, dy): normal distance y,
// tangential offset |x|, the spacing Δp on that side, and the direction of the force. false: no force.
// A flat-wall or convex-corner BP: y = r_ak·n_k, x = r_ak·t_k, along n_k (Monaghan 2005; PySPH), Δp on
// the side of x. A re-entrant corner BP (a step pointing into the fluid): its bisector tangent line
// runs through the fluid, so y = r_ak·n_k would be ~0 there and Γ ∝ 1/y singular inside the fluid.
// Instead y is the distance to the wall that the particle faces, as for every other BP: beside the
// previous (next) wall segment (its tangential coordinate points along that segment), y, x and the
// direction are that segment's (the normal and tangent of the neighbouring BP on it), so the hats of
// the corner BP and its neighbour still sum to 1 up to the corner; in the fan between the two
// segments the nearest wall point is the corner itself: y = |r_ak|, χ = 1, along r̂_ak. Behind both
// segments: no force (as y ≤ 0 elsewhere).
bool Monaghan2005::law_geometry(std::size_t body, std::uint32_t b, double dx, double dy, double& y, double& x, double& dp, double& ex,
                                double& ey) const {
  const auto& m = markers_[body];
  if (!reentrant_[body][b]) {
    y = dx * m.nx[b] + dy * m.ny[b];               // y = r_ak·n_k
    if (!(y > 0.0)) return false;                  // guard before β/y (PySPH pitfall)
    const double t = dx * m.tx[b] + dy * m.ty[b];  // x = r_ak·t_k
    x = std::abs(t);
    dp = t > 0.0 ? m.db_next[b] : m.db_prev[b];
    ex = m.nx[b];
    ey = m.ny[b];
    return true;
  }
  const std::size_t n = m.size();
  const std::size_t bp = (b + n - 1) % n, bn = (b + 1) % n;  // on the previous / next segment
  const double y1 = dx * m.nx[bp] + dy * m.ny[bp], y2 = dx * m.nx[bn] + dy * m.ny[bn];
  if (!(y1 > 0.0) && !(y2 > 0.0)) return false;
  const double u1 = dx * m.tx[bp] + dy * m.ty[bp], u2 = dx * m.tx[bn] + dy * m.ty[bn];
  if (u1 < 0.0 && y1 > 0.0) {  // beside the previous segment
    y = y1;
    x = -u1;
    dp = m.db_prev[b];
    ex = m.nx[bp];
    ey = m.ny[bp];
  } else if (u2 > 0.0 && y2 > 0.0) {  // beside the next segment
    y = y2;
    x = u2;
    dp = m.db_next[b];
    ex = m.nx[bn];
    ey = m.ny[bn];
  } else {  // the fan: the corner is the nearest wall point
    y = std::hypot(dx, dy);
    if (!(y > 0.0)) return false;
    x = 0.0;
    dp = m.db_next[b];
    ex = dx / y;
    ey = dy / y;
  }
  return true;
}

void Monaghan2005::fixed_wall_terms(const StepContext& ctx, const FluidParticles& fluid, WallTerms& out, std::size_t body) {
  const auto& ph = ctx.physics;
  const double h = ph.h, mk = mass_ratio_ * ph.fluid_mass, beta_factor = beta_factor_;
  const auto& m = markers_[body];
  common::gather_wall_terms(fluid, m, out, [&](std::size_t i, std::uint32_t b, double dx, double dy, double, double& ax, double& ay) {
    double y, x, dp, ex, ey;
    if (!law_geometry(body, b, dx, dy, y, x, dp, ex, ey)) return;
    const double c = chi(x, dp);
    if (c <= 0.0) return;
    const double ca = fluid.c[i];
    // f_a = [m_k/(m_a + m_k)] Γ(y) χ(x) n_k (Monaghan 2005; PySPH MonaghanBoundaryForce)
    const double G = Gamma(y, h, beta_factor * ca * ca);
    const double f = mk / (fluid.mass[i] + mk) * G * c;
    ax += f * ex;
    ay += f * ey;
  });
}

// The stiffness bound (see the header): ω_a² = Σ_k [m_k/(m_a + m_k)] χ(x) |dΓ/dy| over the boundary
// particles acting on a, |dΓ/dy| = (2/3) β/y² in the 1/y layer (monaghan_2005_profile.hpp, derived from
// Monaghan 2005's Γ); dt ≤ dt_stiffness_factor / max_a ω_a, as lennard_jones bounds its own law.
// One body's share, added to w2[i] (the sum runs over the boundary particles of every body).
void Monaghan2005::fixed_wall_stiffness(const StepContext& ctx, const FluidParticles& fluid, std::size_t body, double* w2) const {
  const double h = ctx.physics.h, mk = mass_ratio_ * ctx.physics.fluid_mass, beta_factor = beta_factor_;
  const auto& m = markers_[body];
  const std::size_t n = fluid.size();
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i) {
    double w2i = w2[i];
    const double ca = fluid.c[i], mf = mk / (fluid.mass[i] + mk);
    m.for_each_near(fluid.x[i], fluid.y[i], [&](std::uint32_t b, double dx, double dy, double) {
      double y, x, dp, ex, ey;
      if (!law_geometry(body, b, dx, dy, y, x, dp, ex, ey)) return;
      const double c = chi(x, dp);
      if (c <= 0.0) return;
      w2i += mf * c * monaghan2005::Gamma_stiffness(y, h, beta_factor * ca * ca);
    });
    w2[i] = w2i;
  }
}

nlohmann::json Monaghan2005::run_summary() const {
  nlohmann::json s = {{"beta_factor", beta_factor_},
                      {"mass_ratio", mass_ratio_},
                      {"reentrant_corner_bps", reentrant_count_},
                      {"dt_stiffness_factor", dt_factor_},
                      {"max_omega_dt_before_bound", max_omega_dt_}};
  common::summarise_markers(markers_, s);
  return s;
}

// The fixed-wall terms of each body's boundary particles, in that body's frame (relative position).
void Monaghan2005::add_wall_terms(const StepContext& ctx, const FluidParticles& fluid, WallParticles&, WallTerms& out) {
  common::wall_terms_over_bodies(
      frame_, ctx, markers_.size(), fluid, out,
      [&](const StepContext& c, const FluidParticles& f, WallTerms& o, std::size_t body) { fixed_wall_terms(c, f, o, body); });
}
// ω_a² summed over every body's boundary particles, each body's share in its frame (ω is a scalar
// of the relative position, so the shares add); the bound from its largest value.
double Monaghan2005::max_time_step(const StepContext& ctx, const FluidParticles& fluid) const {
  if (!(dt_factor_ > 0.0)) return std::numeric_limits<double>::infinity();
  const double w2max = common::largest_sum_over_bodies(
      frame_, ctx, markers_.size(), fluid, w2_,
      [&](const StepContext& c, const FluidParticles& f, std::size_t body, double* w2) { fixed_wall_stiffness(c, f, body, w2); });
  // Diagnostic: the largest ω·dt the core's own criteria would have taken (ctx.dt = its choice so far).
  max_omega_dt_ = std::max(max_omega_dt_, std::sqrt(w2max) * ctx.dt);
  return w2max > 0.0 ? dt_factor_ / std::sqrt(w2max) : std::numeric_limits<double>::infinity();
}

}  // namespace wallbench::plugins
