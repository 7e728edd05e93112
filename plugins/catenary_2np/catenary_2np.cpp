#include "catenary_2np.hpp"

#include "wallbench/plugins/common/container_frame.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "wallbench/errors.hpp"

#include "catenary_wall.hpp"

namespace wallbench::plugins {

using geometry::Point2;
namespace cw = catenary;

namespace {
constexpr double kUnknown = -std::numeric_limits<double>::infinity();  // no exact distance cached yet
}

struct Catenary2nP::Hit {
  Point2 point;     // closest wall point (world)
  Point2 normal;    // inward unit normal there (world)
  double distance;  // signed, > 0 strictly inside the analytic well
  bool inside;
  cw::Part part;
  int iterations;
};

PluginInfo Catenary2nP::info() {
  PluginInfo info{
      "catenary_2np",
      "1.0",
      "the dissertation's 2nP-catenary wall; default: Monaghan 2005 force along the analytic (Frenet) normal plus "
      "geometric confinement with restitution (strength = 0: the dissertation's purely geometric wall); eq. 5.13 refill markers",
      "Source dissertation, sec. 5.1.5-5.1.6, eqs. 5.6 (curve), 5.10-5.13 (arc-length refill), 5.14-5.15 (Frenet frame); "
      "repulsive profile J. J. Monaghan, Smoothed particle hydrodynamics, Rep. Prog. Phys. 68:1703-1759, 2005 "
      "(Gamma(y) = (beta/y) F(y/h), beta = 0.02 c^2)",
      {{"alpha", 1.0, "1", "alpha of eq. 5.6 for the well fitted to a non-2nP container (dissertation: 1)"},
       {"beta", 1.0, "1", "beta of eq. 5.6 for the fitted well (dissertation: 1)"},
       {"n", 36, "1",
        "n of eq. 5.6 for the fitted well (dissertation: 36 approximates a box); raised (x1.5 steps, reported as "
        "n_used) while the fitted well would cut through the initial fluid"},
       {"delta", 1.0, "dx", "Delta of eq. 5.13: arc spacing of the wall markers"},
       {"refill", "mirrored", "-",
        "marker recurrence: mirrored (eq. 5.13 from xi_1 = left end to the axis, mirrored; gaps <= Delta), "
        "published (eq. 5.13 end to end as printed), exact (chord = Delta)"},
       {"strength", 1.0, "1", "factor on Monaghan 2005's beta = 0.02 c^2 (0 = purely geometric condition)"},
       {"mass_factor", 0.5, "1", "m_k/(m_a+m_k) of Monaghan 2005 with boundary mass = fluid mass"},
       {"offset", 0.5, "dx", "Monaghan's boundary line sits this far behind the analytic wall (first fluid row one spacing from it)"},
       {"restitution", 1.0, "1", "normal-velocity restitution e of the geometric confinement (1 = specular reflection)"},
       {"min_depth", 0.001, "dx", "least depth inside the wall of a returned particle (strictly inside)"},
       {"force_cfl", 0.25, "1", "dt <= force_cfl sqrt(h/a) for the wall force at returned particles (Monaghan 1992)"}}};
  info.moving_walls = {true,
                       "the wall force and the arc-length refill in the container frame, on relative positions and velocities (the "
                       "dissertation's fixed-wall algorithm in the body frame)",
                       ""};
  // Wall bodies are refused: the wall is the one fitted 2nP curve of the container.
  info.moving_walls.bodies_limitation =
      "the wall is the dissertation's analytic 2nP-catenary curve (sec. 5.1.6, eq. 5.6) fitted to the container, a well holding the "
      "fluid from below; a body standing in the fluid (a piston, a gate) is a closed solid with the fluid outside it and has no such "
      "form, and the wall force, the arc-length refill and the confinement are defined against that one curve";
  return info;
}

Catenary2nP::Catenary2nP(const ParameterSet& p)
    : alpha_(p.number_in("alpha", 1e-6, 1e6)),
      beta_(p.number_in("beta", 1e-6, 1e6)),
      n_(p.integer("n")),
      delta_(p.number_in("delta", 0.05, 10.0)),
      refill_(p.choice("refill", {"mirrored", "published", "exact"})),
      strength_(p.number_in("strength", 0.0, 1e6)),
      mass_factor_(p.number_in("mass_factor", 0.0, 1.0)),
      offset_(p.number_in("offset", 0.0, 2.0)),
      restitution_(p.number_in("restitution", 0.0, 1.0)),
      min_depth_(p.number_in("min_depth", 1e-9, 0.5)),
      force_cfl_(p.number_in("force_cfl", 1e-3, 1.0)) {
  if (n_ < 1 || n_ > 200)
    throw InputError(p.where() + "/n", "must be an integer between 1 and 200, got " + std::to_string(n_),
                     "use 36 (an almost-box well) or 4 (a rounded well), as the dissertation does");
}

std::size_t Catenary2nP::slot(std::int64_t id) { return static_cast<std::size_t>(id); }

void Catenary2nP::setup(const SetupContext& ctx, WallParticles& wall) {
  const auto& ph = ctx.physics;
  dx_ = ph.dx;
  h_ = ph.h;
  range_ = std::max(0.0, ph.kernel.support() - offset_ * ph.dx);  // F(q) vanishes at q = (y + offset)/h ≥ 2
  container_kind_ = ctx.container.kind();
  setup_facts_ = nlohmann::json::object();
  if (auto s = ctx.container.catenary_shape()) {
    shape_ = *s;
    approximated_ = false;
  } else {
    // A fitted well whose rounded corners cut through the initial fluid would have the constraint
    // hurl those particles inward at the first step (with n = 36 on the 4 m dam-break tank, 108
    // particles up to 2.8 dx: the run blows up). So n is raised (×1.5 at a time, reported in the
    // summary) until every initial fluid particle lies inside the fitted well: the approximation
    // of "the same width and depth" must at least contain the fluid it is to hold.
    approximated_ = true;
    n_used_ = n_;
    auto outside_count = [&](const geometry::CatenaryWellShape& w) {
      const double hw = w.half_width();
      std::int64_t k = 0;
      for (std::size_t i = 0; i < ctx.fluid.size(); ++i)
        if (!cw::inside_local(w, w.to_local({ctx.fluid.x[i], ctx.fluid.y[i]}), hw)) ++k;
      return k;
    };
    const auto& verts = ctx.container.vertices();
    const auto hull = cw::convex_hull(verts);
    bool symmetric = false;
    const double frame = cw::fit_frame_angle(verts, {ph.gx, ph.gy}, &symmetric);
    shape_ = cw::fit_well_in_frame(hull, frame, alpha_, beta_, n_used_);
    initial_outside_at_requested_n_ = outside_count(shape_);
    std::int64_t outside = initial_outside_at_requested_n_;
    while (outside > 0 && n_used_ < kMaxFittedN) {
      n_used_ = std::min(kMaxFittedN, static_cast<int>(std::ceil(1.5 * n_used_)));
      shape_ = cw::fit_well_in_frame(hull, frame, alpha_, beta_, n_used_);
      outside = outside_count(shape_);
    }
    setup_facts_["fit_frame"] = symmetric ? "axis along gravity (container mirror-symmetric about it)" : "minimum-area bounding rectangle";
    const std::string where = "<plugin catenary_2np>: /container";
    const std::string fix = "use a 2nP-well container (type catenary_well), or another plugin (e.g. dynamic)";
    auto fmt = [](double v) {
      char b[32];
      std::snprintf(b, sizeof b, "%.3g", v);
      return std::string(b);
    };
    auto at = [&](geometry::Point2 p) { return "(" + fmt(p.x) + ", " + fmt(p.y) + ")"; };
    const std::string which = "the fitted 2nP well (n = " + std::to_string(n_used_) + ", rotation " + fmt(shape_.rotation_deg) + "°)";
    // 1. It must hold the initial fluid (else the constraint hurls the particles outside it inward).
    if (outside > 0)
      throw UnsupportedContainer(where,
                                 which + " leaves " + std::to_string(outside) + " of the " + std::to_string(ctx.fluid.size()) +
                                     " initial fluid particles outside it even at the largest n",
                                 fix);
    // 2. It must lie inside the container, so that no particle is ever held by the fitted curve
    //    outside the real wall: no point of the well's curve outside the container, and no vertex of
    //    the container strictly inside the well (a step or a corner reaching into it between the
    //    curve's polyline points). Tolerance: round-off of the scale.
    const double tol = 1e-9 * shape_.scale;
    const auto wp = geometry::Container::catenary_well(shape_);
    double worst = std::numeric_limits<double>::infinity();
    geometry::Point2 worst_at{};
    for (const auto& v : wp->vertices()) {
      const double d = ctx.container.signed_distance(v);
      if (d < worst) {
        worst = d;
        worst_at = v;
      }
    }
    if (worst < -tol)
      throw UnsupportedContainer(where,
                                 which + " reaches " + fmt(-worst) + " m outside the container at " + at(worst_at) +
                                     " (a 2nP well of the container's width and depth does not fit in it)",
                                 fix);
    double deepest = 0.0;
    geometry::Point2 deepest_at{};
    for (const auto& v : verts) {
      const geometry::Point2 l = shape_.to_local(v);
      if (!cw::inside_local(shape_, l, shape_.half_width())) continue;
      const double d = wp->signed_distance(v);
      if (d > deepest) {
        deepest = d;
        deepest_at = v;
      }
    }
    if (deepest > tol)
      throw UnsupportedContainer(where,
                                 "the container's wall reaches " + fmt(deepest) + " m into " + which + " at " + at(deepest_at) +
                                     " (a re-entrant corner or step inside the well)",
                                 fix);
    // How far the container's wall is from the fitted curve at most (the corners the well rounds off).
    double gap = 0.0;
    for (const auto& v : verts) gap = std::max(gap, std::abs(wp->signed_distance(v)));
    setup_facts_["fitted_well_max_gap_to_container_wall"] = gap;
  }
  half_width_ = shape_.half_width();
  well_ = geometry::Container::catenary_well(shape_);

  // Per-particle cache keyed by id.
  std::int64_t max_id = -1;
  for (auto id : ctx.fluid.id) max_id = std::max(max_id, id);
  last_d_.assign(static_cast<std::size_t>(max_id + 1), kUnknown);
  last_x_.assign(last_d_.size(), 0.0);
  last_y_.assign(last_d_.size(), 0.0);

  // Wall markers: eq. 5.13 on the curve, equal spacing ≤ Δ on the lid; analytic normals.
  wall.joins_sums = false;
  wall.wants_density_rate = false;
  wall.positions_change = false;
  const double spacing = delta_ * dx_;
  const auto xi = cw::refill(shape_, spacing, refill_);
  for (double x : xi) {
    const Point2 p = shape_.to_world({x, shape_.height(x)});
    const Point2 nn = shape_.rotate_to_world(shape_.normal_local(x));
    wall.push_back(p.x, p.y, 0.0, 0.0, ph.eos.rho0, 0.0, ph.eos.c0, ph.fluid_mass, nn.x, nn.y, 0, -1);
  }
  const double H = shape_.truncation_height;
  const int lid_segments = std::max(1, static_cast<int>(std::ceil(2.0 * half_width_ / spacing)));
  const Point2 lid_n = shape_.rotate_to_world({0.0, -1.0});
  for (int k = 1; k < lid_segments; ++k) {  // the two corners are the curve's ends
    const double x = half_width_ - 2.0 * half_width_ * k / lid_segments;
    const Point2 p = shape_.to_world({x, H});
    wall.push_back(p.x, p.y, 0.0, 0.0, ph.eos.rho0, 0.0, ph.eos.c0, ph.fluid_mass, lid_n.x, lid_n.y, 0, -1);
  }

  // Facts for the summary: the gaps each recurrence variant leaves (Euclidean, in units of Δ).
  nlohmann::json gaps = nlohmann::json::object();
  for (const char* v : {"mirrored", "published", "exact"}) gaps[v] = cw::max_gap(shape_, cw::refill(shape_, spacing, v)) / spacing;
  setup_facts_.update(nlohmann::json{{"markers_curve", xi.size()},
                                     {"markers_lid", lid_segments - 1},
                                     {"max_gap_over_delta", gaps},
                                     {"lid_spacing_over_delta", 2.0 * half_width_ / lid_segments / spacing}});

  if (approximated_) {
    // How well the fitted well matches the container: its vertices inside the container, and the
    // initial fluid particles that lie outside it (the constraint returns them at the first step).
    double worst = std::numeric_limits<double>::infinity();
    for (const auto& v : well_->vertices()) worst = std::min(worst, ctx.container.signed_distance(v));
    std::int64_t outside0 = 0;
    for (std::size_t i = 0; i < ctx.fluid.size(); ++i)
      if (!cw::inside_local(shape_, shape_.to_local({ctx.fluid.x[i], ctx.fluid.y[i]}), half_width_)) ++outside0;
    setup_facts_["fitted_well_inside_container"] = worst >= -1e-9 * shape_.scale;
    setup_facts_["fitted_well_min_signed_distance_in_container"] = worst;
    setup_facts_["initial_fluid_outside_fitted_well"] = outside0;
    setup_facts_["n_requested"] = n_;
    setup_facts_["n_used"] = n_used_;
    setup_facts_["initial_fluid_outside_at_requested_n"] = initial_outside_at_requested_n_;
  }
}

Catenary2nP::Hit Catenary2nP::nearest(Point2 p) const {
  const Point2 local = shape_.to_local(p);
  // Initial guess: the closest point of the polyline (its vertices lie on the curve).
  const Point2 guess = shape_.to_local(well_->closest(p).point);
  const auto r = cw::nearest_local(shape_, local, guess.x, half_width_);
  return {shape_.to_world(r.point), shape_.rotate_to_world(r.normal), r.distance, r.inside, r.part, r.iterations};
}

// Monaghan (2005) normal profile along the analytic normal: m_f (β_M/ŷ) F(ŷ/h), β_M = strength·0.02 c²,
// ŷ = y + offset·dx the distance to the boundary line behind the wall. Zero on or behind the wall (y ≤ 0).
double Catenary2nP::wall_acceleration(double y, double c) const {
  if (y <= 0.0 || y >= range_ || strength_ == 0.0) return 0.0;
  const double beta_m = strength_ * 0.02 * c * c;
  const double yh = y + offset_ * dx_;
  if (yh <= 0.0) return 0.0;
  return mass_factor_ * beta_m / yh * monaghan2005::F(yh / h_);
}

void Catenary2nP::fixed_wall_terms(const StepContext&, const FluidParticles& fluid, WallTerms& out) {
  const std::size_t n = fluid.size();
  double amax = max_wall_accel_;
  int itmax = newton_max_iterations_;
#pragma omp parallel for reduction(max : amax, itmax) schedule(dynamic, 256)
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t k = static_cast<std::size_t>(fluid.id[i]);
    const Point2 p{fluid.x[i], fluid.y[i]};
    // The distance function is 1-Lipschitz: d(p) ≥ d(p_last) − |p − p_last|.
    if (last_d_[k] != kUnknown && last_d_[k] - std::hypot(p.x - last_x_[k], p.y - last_y_[k]) >= range_) continue;
    const Hit hit = nearest(p);
    last_d_[k] = hit.distance;
    last_x_[k] = p.x;
    last_y_[k] = p.y;
    itmax = std::max(itmax, hit.iterations);
    if (!hit.inside) continue;
    const double a = wall_acceleration(hit.distance, fluid.c[i]);
    if (a == 0.0) continue;
    out.ax[i] += a * hit.normal.x;
    out.ay[i] += a * hit.normal.y;
    amax = std::max(amax, a);
  }
  max_wall_accel_ = amax;
  newton_max_iterations_ = itmax;
}

void Catenary2nP::fixed_wall_constrain(const StepContext& ctx, FluidParticles& fluid) {
  const std::size_t n = fluid.size();
  const double depth_min = min_depth_ * dx_;
  // Candidates: particles whose distance bound does not prove them well inside.
  std::vector<std::size_t> cand;
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t k = static_cast<std::size_t>(fluid.id[i]);
    if (last_d_[k] == kUnknown || last_d_[k] - std::hypot(fluid.x[i] - last_x_[k], fluid.y[i] - last_y_[k]) < 2.0 * depth_min)
      cand.push_back(i);
  }
  const double gx = ctx.physics.gx, gy = ctx.physics.gy;
  const double e = restitution_;
  double accel_after = 0.0;
  for (std::size_t i : cand) {
    const std::size_t k = static_cast<std::size_t>(fluid.id[i]);
    Point2 p{fluid.x[i], fluid.y[i]};
    Point2 v{fluid.vx[i], fluid.vy[i]};
    const Point2 p0 = p, v0 = v;
    bool corrected = false;
    Hit hit = nearest(p);
    // Corner cases (both the lid and the curve crossed) take two passes.
    for (int pass = 0; pass < 4; ++pass) {
      const bool needs = !hit.inside || (hit.distance < depth_min && !ctx.container.inside(p));
      if (!needs) break;
      const double depth = hit.inside ? 0.0 : -hit.distance;  // penetration depth |d|
      max_depth_ = std::max(max_depth_, depth);
      // Billiard with restitution e: the overshoot mirrored and scaled by e, at least δ_min inside.
      p = hit.point + hit.normal * std::max(e * depth, std::max(depth_min, hit.inside ? hit.distance : 0.0));
      const double vn = v.dot(hit.normal);
      if (vn < 0.0) v = v - hit.normal * ((1.0 + e) * vn);
      if (hit.part == cw::Part::lid) ++corrections_lid_;
      corrected = true;
      hit = nearest(p);
    }
    // The core counts penetration against its own container: for a 2nP container the polyline lies
    // inside the analytic curve by ≤ 1e-6 scale ≪ δ_min, so this never triggers there; for a fitted
    // well in a container that does not contain it, push along the normal and count it.
    if (corrected && !ctx.container.inside(p)) {
      const Point2 nn = hit.normal;
      double step = depth_min;
      for (int t = 0; t < 30 && !ctx.container.inside(p); ++t, step *= 2.0) p = p + nn * step;
      ++container_pushes_;
      hit = nearest(p);
    }
    if (!corrected) {
      last_d_[k] = hit.distance;
      last_x_[k] = p.x;
      last_y_[k] = p.y;
      continue;
    }
    if (!hit.inside) ++unresolved_;
    ++corrections_;
    const double m = fluid.mass[i];
    energy_changed_ += m * (0.5 * (v.dot(v) - v0.dot(v0)) - (gx * (p.x - p0.x) + gy * (p.y - p0.y)));
    fluid.x[i] = p.x;
    fluid.y[i] = p.y;
    fluid.vx[i] = v.x;
    fluid.vy[i] = v.y;
    last_d_[k] = hit.distance;
    last_x_[k] = p.x;
    last_y_[k] = p.y;
    accel_after = std::max(accel_after, wall_acceleration(hit.distance, fluid.c[i]));
  }
  accel_after_constraint_ = accel_after;
}

// The wall force at a particle just returned near the wall was not in the core's force criterion of
// this step (its rates were evaluated before the correction): dt ≤ force_cfl √(h/a) (Monaghan 1992).
// (The core re-evaluates the rates after a step whose constraint changed anything, so the next
// half-kick sees the corrected state: docs/core.md "Time integration".)
double Catenary2nP::fixed_wall_time_step(const StepContext&, const FluidParticles&) const {
  if (accel_after_constraint_ > 0.0) return force_cfl_ * std::sqrt(h_ / accel_after_constraint_);
  return std::numeric_limits<double>::infinity();
}

nlohmann::json Catenary2nP::save_state() const {
  return {{"corrections", corrections_},
          {"corrections_lid", corrections_lid_},
          {"container_pushes", container_pushes_},
          {"unresolved", unresolved_},
          {"energy_changed", energy_changed_},
          {"max_depth", max_depth_},
          {"max_wall_accel", max_wall_accel_},
          {"accel_after_constraint", accel_after_constraint_},
          {"newton_max_iterations", newton_max_iterations_}};
}

void Catenary2nP::load_state(const nlohmann::json& s) {
  corrections_ = s.value("corrections", std::int64_t{0});
  corrections_lid_ = s.value("corrections_lid", std::int64_t{0});
  container_pushes_ = s.value("container_pushes", std::int64_t{0});
  unresolved_ = s.value("unresolved", std::int64_t{0});
  energy_changed_ = s.value("energy_changed", 0.0);
  max_depth_ = s.value("max_depth", 0.0);
  max_wall_accel_ = s.value("max_wall_accel", 0.0);
  accel_after_constraint_ = s.value("accel_after_constraint", 0.0);
  newton_max_iterations_ = s.value("newton_max_iterations", 0);
  // The distance cache is only a filter (it never changes a result): start it afresh.
  std::fill(last_d_.begin(), last_d_.end(), kUnknown);
}

nlohmann::json Catenary2nP::run_summary() const {
  nlohmann::json shape = {{"alpha", shape_.alpha},
                          {"beta", shape_.beta},
                          {"n", shape_.n},
                          {"scale", shape_.scale},
                          {"truncation_height", shape_.truncation_height},
                          {"center_x", shape_.center_x},
                          {"bottom_y", shape_.bottom_y},
                          {"rotation_deg", shape_.rotation_deg},
                          {"half_width", half_width_}};
  nlohmann::json j = {{"approximated_container", approximated_},
                      {"container_kind", container_kind_},
                      {"refill", refill_},
                      {"restitution", restitution_},
                      {"constraint_corrections", corrections_},
                      {"constraint_corrections_lid", corrections_lid_},
                      {"constraint_energy_changed", energy_changed_},
                      {"constraint_max_depth", max_depth_},
                      {"constraint_container_pushes", container_pushes_},
                      {"constraint_unresolved", unresolved_},
                      {"wall_accel_max", max_wall_accel_},
                      {"newton_max_iterations", newton_max_iterations_}};
  j[approximated_ ? "fitted_shape" : "shape"] = shape;
  if (approximated_)
    j["note"] = "the container is not a 2nP well: the wall is a fitted 2nP well of the same width and depth (alpha, beta, n parameters)";
  j.update(setup_facts_);
  return j;
}

void Catenary2nP::add_wall_terms(const StepContext& ctx, const FluidParticles& fluid, WallParticles&, WallTerms& out) {
  common::wall_terms_in_frame(frame_, ctx, fluid, out,
                              [&](const StepContext& c, const FluidParticles& f, WallTerms& o) { fixed_wall_terms(c, f, o); });
}
double Catenary2nP::max_time_step(const StepContext& ctx, const FluidParticles& fluid) const {
  return common::time_step_in_frame(frame_, ctx, fluid,
                                    [&](const StepContext& c, const FluidParticles& f) { return fixed_wall_time_step(c, f); });
}
void Catenary2nP::constrain(const StepContext& ctx, FluidParticles& fluid) {
  common::constraint_in_frame(frame_, ctx, fluid, [&](const StepContext& c, FluidParticles& f) { fixed_wall_constrain(c, f); });
}

}  // namespace wallbench::plugins
