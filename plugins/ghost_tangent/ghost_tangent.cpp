#include "ghost_tangent.hpp"

#include "wallbench/plugins/common/container_frame.hpp"

#include <omp.h>

#include <algorithm>
#include <cmath>

namespace wallbench::plugins {

namespace {
struct Ghost {
  double x, y, vx, vy, rho, p, c, mass, nx, ny;
  std::int64_t source;
};
struct Candidate {
  std::uint32_t b;
  double r2, d;
};
}  // namespace

PluginInfo GhostTangent::info() {
  PluginInfo info{
      "ghost_tangent",
      "1.2",
      "mirror (ghost) particles about the wall tangent of each boundary point, regenerated every evaluation; "
      "free/no slip; mass division of excess ghosts (MBT), or point-reflected corner ghosts",
      "M. Yildiz, R. A. Rook, A. Suleman, SPH with the multiple boundary tangent method, Int. J. Numer. Meth. Engng "
      "77(10):1416-1438, 2009, doi:10.1002/nme.2458; A. Colagrossi, M. Landrini, Numerical simulation of interfacial "
      "flows by smoothed particle hydrodynamics, J. Comput. Phys. 191(2):448-475, 2003, doi:10.1016/S0021-9991(03)00324-3 "
      "(mirror ghosts; corner point reflection); mass division as in the dissertation sec. 5.1.2 steps 1-3",
      {{"mode", "multiple_tangent", "-",
        "multiple_tangent (Yildiz et al. 2009: every boundary point mirrors the fluid in its support about its own tangent) or "
        "single_tangent (Colagrossi & Landrini 2003: tangent at the closest wall point)"},
       {"slip", "free_slip", "-", "free_slip: v_g = v - 2(v.n)n (normal velocity reversed, dissertation 5.1.2); no_slip: v_g = 2 v_w - v"},
       {"corner_treatment", "mass_division", "-",
        "mass_division: ghosts of one particle about one wall share its mass (m/N, dissertation 5.1.2 step 3); point_reflection: corner "
        "ghost 2x_c - x (Colagrossi & Landrini 2003); none: no division (over-counts, diagnostic)"},
       {"spacing", 1.0, "dx", "arc-length spacing of the boundary points"},
       {"group_angle_deg", 30.0, "deg",
        "boundary normals within this angle of a group's seed belong to the same wall (one image); = geometry's corner angle"},
       {"support_factor", 2.0, "h", "support radius of a boundary point (kernel support 2h)"},
       {"run_away", "reflect", "-",
        "reflect: a particle that ended a step outside is mirrored back through the wall, normal velocity reversed (the ghost swap; "
        "sph-blitz RunAwayCheck) - an isolated particle's own image cannot stop it since W'(0) = 0; none: the pure image method (particles "
        "can leave)"},
       {"restitution", 1.0, "-",
        "run_away = reflect: factor on the returned depth and normal velocity (1: the particle takes its image's state, energy-neutral)"}},
      // Mirroring about the local tangent assumes a locally convex wall: at a re-entrant corner
      // the images of the fluid on one side land in the fluid on the other side of the corner
      // (the dissertation's review: ghosts are "hard for complex geometry"; what the notch gave
      // before the refusal: docs/plugins/ghost_tangent.md "Re-entrant corners").
      {0.0, false,
       "mirror images about the wall tangent assume a locally convex wall; at a re-entrant corner the images of one "
       "side land in the fluid of the other"}};
  info.moving_walls = {true,
                       "ghosts mirrored in the container frame: image velocity = wall velocity at the image + the mirrored relative "
                       "velocity (Colagrossi & Landrini 2003 with the wall velocity)",
                       ""};
  // Wall bodies are refused: every corner of a solid body is re-entrant seen from the fluid.
  info.moving_walls.bodies_limitation =
      "every corner of a wall body is re-entrant seen from the fluid (270 deg for a plate or a box), where mirror images about the "
      "wall tangent of the fluid beside one face land in the fluid beyond the corner - the limit for which this plugin refuses "
      "re-entrant containers (the dissertation's review: ghosts are hard for complex geometry); its boundary points, mirrors and "
      "run-away return are also built on the container alone";
  return info;
}

GhostTangent::GhostTangent(const ParameterSet& p)
    : multiple_(p.choice("mode", {"multiple_tangent", "single_tangent"}) == "multiple_tangent"),
      no_slip_(p.choice("slip", {"free_slip", "no_slip"}) == "no_slip"),
      spacing_(p.number_in("spacing", 0.1, 5.0)),
      group_cos_(std::cos(p.number_in("group_angle_deg", 1.0, 89.0) * M_PI / 180.0)),
      support_factor_(p.number_in("support_factor", 0.5, 4.0)),
      run_away_(p.choice("run_away", {"reflect", "none"}) == "reflect", p.number_in("restitution", 0.0, 1.0)) {
  const std::string c = p.choice("corner_treatment", {"mass_division", "point_reflection", "none"});
  corner_ = c == "mass_division" ? Corner::mass_division : c == "point_reflection" ? Corner::point_reflection : Corner::none;
}

void GhostTangent::setup(const SetupContext& ctx, WallParticles& wall) {
  const auto& ph = ctx.physics;
  h_ = ph.h;
  dx_ = ph.dx;
  run_away_.reset(ctx.fluid, ph.dx);
  const auto samples = ctx.container.sample_by_arc_length(spacing_ * ph.dx);
  const auto corners = ctx.container.corners();
  const std::size_t n = samples.size();
  points_.clear();
  corner_points_.clear();
  for (std::size_t k = 0; k < n; ++k) {
    const auto& s = samples[k];
    BoundaryPoint b{s.point.x, s.point.y, s.normal.x, s.normal.y, false, 0, 0, 0, 0};
    for (const auto& c : corners)
      if ((c.point - s.point).norm() < 1e-9 * (1.0 + c.point.norm())) b.corner = true;
    if (b.corner) {
      // Next to a corner the samples carry their segment's own normal (geometry/ wall_sampling).
      const auto& a = samples[(k + n - 1) % n];
      const auto& c = samples[(k + 1) % n];
      b.ax = a.normal.x;
      b.ay = a.normal.y;
      b.bx = c.normal.x;
      b.by = c.normal.y;
      corner_points_.push_back(points_.size());
    }
    points_.push_back(b);
  }
  px_.resize(points_.size());
  py_.resize(points_.size());
  for (std::size_t k = 0; k < points_.size(); ++k) {
    px_[k] = points_[k].x;
    py_[k] = points_[k].y;
  }
  grid_.build(px_.data(), py_.data(), points_.size(), support_factor_ * h_);
  wall.joins_sums = true;
  wall.wants_density_rate = false;
  wall.positions_change = true;
  generate(ctx.container, ctx.fluid, wall);
}

void GhostTangent::fixed_wall_refresh(const StepContext& ctx, const FluidParticles& fluid, WallParticles& wall) {
  generate(ctx.container, fluid, wall);
}

void GhostTangent::generate(const geometry::Container& container, const FluidParticles& f, WallParticles& wall) {
  const std::size_t n = f.size();
  const double radius = support_factor_ * h_;
  const double merge_tol2 = (1e-6 * dx_) * (1e-6 * dx_);
  const int nthreads = omp_get_max_threads();
  std::vector<std::vector<Ghost>> buffers(nthreads);
  double images_max = 0.0;

#pragma omp parallel reduction(max : images_max)
  {
    auto& out = buffers[omp_get_thread_num()];
    std::vector<Candidate> cand;
    std::vector<char> taken;
    std::vector<std::uint32_t> group;
    std::vector<Ghost> local;
#pragma omp for schedule(static)
    for (std::size_t i = 0; i < n; ++i) {
      const double xi = f.x[i], yi = f.y[i], vxi = f.vx[i], vyi = f.vy[i], mi = f.mass[i];
      cand.clear();
      grid_.for_each_neighbour(xi, yi, px_.data(), py_.data(), radius, [&](std::uint32_t b, double dx, double dy, double r2) {
        const auto& B = points_[b];
        const double d = dx * B.nx + dy * B.ny;  // distance of i from b's tangent line
        if (d > 0.0) cand.push_back({b, r2, d});
      });
      if (cand.empty()) continue;
      std::sort(cand.begin(), cand.end(),
                [](const Candidate& a, const Candidate& b) { return a.r2 < b.r2 || (a.r2 == b.r2 && a.b < b.b); });

      auto emit = [&](double gx, double gy, double gvx, double gvy, double mass, double nx, double ny) {
        local.push_back({gx, gy, gvx, gvy, f.rho[i], f.p[i], f.c[i], mass, nx, ny, static_cast<std::int64_t>(i)});
      };
      // Mirror about the tangent line through (bx, by) with normal (nx, ny) (Colagrossi & Landrini 2003).
      auto mirror = [&](double d, double nx, double ny, double mass) {
        const double gx = xi - 2.0 * d * nx, gy = yi - 2.0 * d * ny;
        double gvx, gvy;
        if (no_slip_) {
          gvx = -vxi;
          gvy = -vyi;
        }  // v_g = 2 v_w − v, v_w = 0
        else {
          const double vn = vxi * nx + vyi * ny;
          gvx = vxi - 2.0 * vn * nx;
          gvy = vyi - 2.0 * vn * ny;
        }
        // Coincident images (same tangent line) merged: N particles of m/N ≡ one of mass m in every sum.
        for (std::size_t g = local.size(); g-- > 0;) {
          auto& o = local[g];
          const double ex = o.x - gx, ey = o.y - gy;
          if (ex * ex + ey * ey <= merge_tol2) {
            o.mass += mass;
            return;
          }
        }
        emit(gx, gy, gvx, gvy, mass, nx, ny);
      };

      local.clear();
      // Corner ghosts by point reflection (Colagrossi & Landrini 2003): x_g = 2 x_c − x_i.
      if (corner_ == Corner::point_reflection) {
        for (const auto& c : cand) {
          const auto& B = points_[c.b];
          if (!B.corner) continue;
          double gvx = -vxi, gvy = -vyi;
          if (!no_slip_) {  // two successive wall reflections R_a R_b v
            double ux = vxi, uy = vyi, vn = ux * B.bx + uy * B.by;
            ux -= 2.0 * vn * B.bx;
            uy -= 2.0 * vn * B.by;
            vn = ux * B.ax + uy * B.ay;
            gvx = ux - 2.0 * vn * B.ax;
            gvy = uy - 2.0 * vn * B.ay;
          }
          emit(2.0 * B.x - xi, 2.0 * B.y - yi, gvx, gvy, mi, B.nx, B.ny);
        }
        cand.erase(std::remove_if(cand.begin(), cand.end(), [&](const Candidate& c) { return points_[c.b].corner; }), cand.end());
      }
      taken.assign(cand.size(), 0);
      bool first_group = true;
      for (std::size_t k = 0; k < cand.size(); ++k) {
        if (taken[k]) continue;
        const auto& S = points_[cand[k].b];
        group.clear();
        for (std::size_t q = k; q < cand.size(); ++q) {
          if (taken[q]) continue;
          const auto& B = points_[cand[q].b];
          if (B.nx * S.nx + B.ny * S.ny >= group_cos_) {
            taken[q] = 1;
            group.push_back(static_cast<std::uint32_t>(q));
          }
        }
        if (multiple_) {
          // Dissertation §5.1.2 step 3: the N ghosts of one particle about one wall share its mass.
          const double mass = corner_ == Corner::none ? mi : mi / static_cast<double>(group.size());
          for (std::uint32_t q : group) {
            const auto& B = points_[cand[q].b];
            mirror(cand[q].d, B.nx, B.ny, mass);
          }
        } else {
          if (first_group) {
            // Colagrossi & Landrini 2003: mirror about the tangent at the closest wall point.
            const auto wp = container.closest({xi, yi});
            if (wp.distance > 0.0 && wp.normal.x * S.nx + wp.normal.y * S.ny >= group_cos_)
              mirror(wp.distance, wp.normal.x, wp.normal.y, mi);
            else
              mirror(cand[k].d, S.nx, S.ny, mi);
          } else if (corner_ != Corner::none) {
            mirror(cand[k].d, S.nx, S.ny, mi);
          }
        }
        first_group = false;
      }
      double total = 0.0;
      for (const auto& g : local) total += g.mass;
      images_max = std::max(images_max, total / mi);
      out.insert(out.end(), local.begin(), local.end());
    }
  }

  std::size_t total = 0;
  for (const auto& b : buffers) total += b.size();
  wall.resize(total);
  std::size_t k = 0;
  for (const auto& b : buffers)
    for (const auto& g : b) {
      wall.x[k] = g.x;
      wall.y[k] = g.y;
      wall.vx[k] = g.vx;
      wall.vy[k] = g.vy;
      wall.rho[k] = g.rho;
      wall.p[k] = g.p;
      wall.c[k] = g.c;
      wall.mass[k] = g.mass;
      wall.nx[k] = g.nx;
      wall.ny[k] = g.ny;
      wall.drho[k] = 0.0;
      wall.layer[k] = -1;
      wall.source[k] = g.source;
      ++k;
    }
  max_ghosts_ = std::max(max_ghosts_, total);
  max_images_ = std::max(max_images_, images_max);
}

void GhostTangent::fixed_wall_constrain(const StepContext& ctx, FluidParticles& fluid) { run_away_.apply(ctx.container, fluid); }

nlohmann::json GhostTangent::save_state() const { return run_away_.state(); }

void GhostTangent::load_state(const nlohmann::json& state) { run_away_.restore(state); }

nlohmann::json GhostTangent::run_summary() const {
  nlohmann::json j = {{"boundary_points", points_.size()},
                      {"corner_points", corner_points_.size()},
                      {"max_ghosts", max_ghosts_},
                      {"max_images_per_particle", max_images_}};
  j.update(run_away_.summary());
  return j;
}

void GhostTangent::constrain(const StepContext& ctx, FluidParticles& fluid) {
  common::constraint_in_frame(frame_, ctx, fluid, [&](const StepContext& c, FluidParticles& f) { fixed_wall_constrain(c, f); });
}
void GhostTangent::refresh_wall_particles(const StepContext& ctx, const FluidParticles& fluid, WallParticles& wall) {
  common::wall_particles_in_frame(frame_, ctx, fluid, wall,
                                  [&](const StepContext& c, const FluidParticles& f, WallParticles& w) { fixed_wall_refresh(c, f, w); });
}

}  // namespace wallbench::plugins
