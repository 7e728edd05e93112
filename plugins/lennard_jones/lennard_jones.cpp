#include "lennard_jones.hpp"

#include "wallbench/plugins/common/container_frame.hpp"

namespace wallbench::plugins {

PluginInfo LennardJones::info() {
  PluginInfo info{
      "lennard_jones",
      "1.0",
      "Lennard-Jones boundary particles: f = D[(r0/r)^p1 - (r0/r)^p2] r_ab/r^2 for r <= r0 (Monaghan 1994)",
      "J. J. Monaghan, Simulating free surface flows with SPH, J. Comput. Phys. 110(2):399-406, 1994, doi:10.1006/jcph.1994.1034 "
      "(boundary force, D = 5gH, p1 = 12, p2 = 4); G. R. Liu, M. B. Liu, Smoothed Particle Hydrodynamics, World Scientific, 2003, eq. 4.93",
      {{"D", 0.0, "m^2/s^2", "strength, of the order of the largest velocity squared; 0 = 5 |g| H (Monaghan 1994 dam break)"},
       {"p1", 12.0, "1", "repulsive exponent (Monaghan 1994: 12; GPUSPH: 12; SWIFT fork: 4)"},
       {"p2", 4.0, "1", "attractive exponent (Monaghan 1994: 4; GPUSPH: 6; SWIFT fork: 2)"},
       {"r0", 1.0, "dx", "cut-off distance (Monaghan 1994: the initial particle spacing)"},
       {"offset", 0.5, "dx", "distance of the boundary line behind the wall curve (0.5: first fluid row at r0, zero force at rest)"},
       {"spacing", 1.0, "dx", "boundary-particle spacing along the wall"},
       {"dt_stiffness_factor", 0.1, "1",
        "dt <= factor / omega, omega^2 = sum_b |dg/dr| (leapfrog stable below 2; 0.1 keeps its energy error (omega dt)^2/4 <= 0.25 %); 0 = "
        "no extra bound"}}};
  info.moving_walls = {
      true,
      "evaluated in the container frame: the force of the moved wall particles on the relative position (Monaghan 1994); wall bodies: "
      "one boundary line per body, each acting in that body's frame",
      ""};
  info.moving_walls.bodies = true;  // one boundary line per body, each evaluated in that body's frame
  return info;
}

LennardJones::LennardJones(const ParameterSet& p)
    : D_param_(p.number_in("D", 0.0, 1e12)),
      p1_(p.number_in("p1", 1.0, 64.0)),
      p2_(p.number_in("p2", 0.5, 63.0)),
      r0_dx_(p.number_in("r0", 0.1, 10.0)),
      offset_(p.number_in("offset", -0.49, 10.0)),
      spacing_(p.number_in("spacing", 0.1, 10.0)),
      dt_factor_(p.number_in("dt_stiffness_factor", 0.0, 2.0)) {
  if (!(p1_ > p2_))
    throw InputError(p.where() + "/p1", "must be larger than p2 (got p1 = " + std::to_string(p1_) + ", p2 = " + std::to_string(p2_) + ")",
                     "use (12, 4) (Monaghan 1994), (12, 6) or (4, 2)");
}

void LennardJones::setup(const SetupContext& ctx, WallParticles& wall) {
  const auto& ph = ctx.physics;
  D_ = D_param_ > 0.0 ? D_param_ : 5.0 * ph.gravity_magnitude() * ph.max_fall_height;  // Monaghan 1994: D = 5gH
  r0_ = r0_dx_ * ph.dx;
  // One boundary line per wall body, `offset` behind its wall: behind the container's curve, inside
  // a body (a solid view: offset > 0 into the solid), in the body's own frame.
  markers_.clear();
  for_each_wall_body(ctx, [&](std::size_t body, const WallBody& w) {
    markers_.emplace_back().place(body == 0 ? ctx.container : *w.shape, ph, offset_ * ph.dx, spacing_ * ph.dx, r0_ * (1.0 + 1e-9),
                                  ctx.container);
  });
  common::publish_bodies(markers_, wall, ph, ph.fluid_mass);
}

void LennardJones::fixed_wall_terms(const StepContext&, const FluidParticles& fluid, WallTerms& out, std::size_t body) {
  const double r0 = r0_, D = D_, p1 = p1_, p2 = p2_;
  common::gather_wall_terms(fluid, markers_[body], out,
                            [&](std::size_t, std::uint32_t, double dx, double dy, double r2, double& ax, double& ay) {
                              const double f = factor(std::sqrt(r2), r0, D, p1, p2);  // D[(r0/r)^p1 − (r0/r)^p2]/r²
                              ax += f * dx;                                           // × r_ab
                              ay += f * dy;
                            });
}

// One body's share of ω_a² = Σ_b k(r_ab), added to w2[i] (the sum runs over every body's particles).
void LennardJones::fixed_wall_stiffness(const FluidParticles& fluid, std::size_t body, double* w2) const {
  const double r0 = r0_, D = D_, p1 = p1_, p2 = p2_;
  const auto& m = markers_[body];
  const std::size_t n = fluid.size();
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i) {
    double w2i = w2[i];
    m.for_each_near(fluid.x[i], fluid.y[i],
                    [&](std::uint32_t, double, double, double r2) { w2i += stiffness(std::sqrt(r2), r0, D, p1, p2); });
    w2[i] = w2i;
  }
}

nlohmann::json LennardJones::run_summary() const {
  nlohmann::json s = {{"D_used", D_}, {"r0_used", r0_}, {"p1", p1_}, {"p2", p2_}, {"max_omega_dt_before_bound", max_omega_dt_}};
  common::summarise_markers(markers_, s);
  return s;
}

// The fixed-wall force of each body's boundary particles, in that body's frame (relative position).
void LennardJones::add_wall_terms(const StepContext& ctx, const FluidParticles& fluid, WallParticles&, WallTerms& out) {
  common::wall_terms_over_bodies(
      frame_, ctx, markers_.size(), fluid, out,
      [&](const StepContext& c, const FluidParticles& f, WallTerms& o, std::size_t body) { fixed_wall_terms(c, f, o, body); });
}
// ω_a² summed over every body's boundary particles, each body's share in its frame (k(r) is a scalar
// of the relative position, so the shares add); the bound from its largest value.
double LennardJones::max_time_step(const StepContext& ctx, const FluidParticles& fluid) const {
  if (!(dt_factor_ > 0.0)) return std::numeric_limits<double>::infinity();
  const double w2max = common::largest_sum_over_bodies(
      frame_, ctx, markers_.size(), fluid, w2_,
      [&](const StepContext&, const FluidParticles& f, std::size_t body, double* w2) { fixed_wall_stiffness(f, body, w2); });
  // Diagnostic: the largest ω·dt the other criteria would have taken (ctx.dt = the core's choice so far).
  max_omega_dt_ = std::max(max_omega_dt_, std::sqrt(w2max) * ctx.dt);
  return w2max > 0.0 ? dt_factor_ / std::sqrt(w2max) : std::numeric_limits<double>::infinity();
}

}  // namespace wallbench::plugins
