#pragma once
// Shared by the mirror-type wall treatments (ghost_tangent; ferrari as an option):
//
//   RunAwayReflection  after a step, a fluid particle that ended it outside the container is
//                      returned through the wall: its position mirrored about the tangent at the
//                      closest wall point (depth scaled by the restitution e) and its normal velocity
//                      reversed and scaled by e. Tangential velocity is kept.
//
// Why mirror walls need it. A mirror wall acts on a particle only through images of fluid
// particles. A particle that has lost its fluid neighbours (a splash droplet, the tip of a run-up
// jet) sees only its own image at distance 2d, and the image's pressure force is ∝ W′(2d), which
// vanishes as d → 0 for every smooth kernel (W′(0) = 0); with p < 0 (a stretched droplet) it even
// pulls the particle towards the wall. So the barrier the pure method offers an isolated particle is
// finite (the escapes under pure ghost_tangent: docs/plugins/ghost_tangent.md). Public ghost-particle codes pair the images with exactly this
// geometric return — sph-blitz (X. Y. Hu) `Boundary::RunAwayCheck` mirrors a real particle that left
// through a wall back inside; AQUAgpusph pairs its walls with an `ElasticBounce` stage.
//
// With e = 1 the correction is the mirror symmetry of the ghost method itself: the particle takes
// the position and the (free-slip) velocity of its own image, which the images already treat as
// equivalent, and its kinetic energy is unchanged (the core books the change of K + Φ as wall work).
//
// Only particles that may have crossed are tested: a particle's last measured clearance minus the
// distance it moved since bounds its clearance now (the same bound as the core's penetration check),
// kept per particle id because the core reorders particles.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include "wallbench/plugin_api.hpp"

namespace wallbench::plugins::common {

class RunAwayReflection {
 public:
  // enabled: run_away = "reflect" (the plugin then declares kStageConstraint);
  // e: restitution of the normal velocity and of the depth, in [0, 1].
  RunAwayReflection(bool enabled, double restitution) : enabled_(enabled), e_(restitution) {}
  bool enabled() const { return enabled_; }

  // Call from setup(): forgets every cached clearance. Fluid ids are fixed for a run (the core
  // neither adds nor renumbers particles), so the cache is sized once here. A returned particle is
  // put at least 1e-3 dx inside.
  void reset(const FluidParticles& fluid, double dx) {
    dx_ = dx;
    depth_min_ = 1e-3 * dx;
    std::int64_t max_id = -1;
    for (auto id : fluid.id) max_id = std::max(max_id, id);
    clearance_.assign(static_cast<std::size_t>(max_id + 1), -1.0);
    last_x_.assign(clearance_.size(), 0.0);
    last_y_.assign(clearance_.size(), 0.0);
  }

  // Call from constrain(): returns every particle that is outside `container`.
  void apply(const geometry::Container& container, FluidParticles& f) {
    const std::size_t n = f.size();
    std::int64_t count = 0;
    double deepest = max_depth_;
#pragma omp parallel for reduction(+ : count) reduction(max : deepest) schedule(static)
    for (std::size_t i = 0; i < n; ++i) {
      const auto k = static_cast<std::size_t>(f.id[i]);
      const double moved = std::hypot(f.x[i] - last_x_[k], f.y[i] - last_y_[k]);
      last_x_[k] = f.x[i];
      last_y_[k] = f.y[i];
      if (clearance_[k] > 0.0 && (clearance_[k] -= moved) > 0.0) continue;
      geometry::Point2 p{f.x[i], f.y[i]};
      if (!std::isfinite(p.x + p.y)) continue;  // the core reports a diverged state itself
      geometry::Point2 v{f.vx[i], f.vy[i]};
      bool returned = false;
      // Two passes settle a corner (mirrored through one wall, still behind the other).
      for (int pass = 0; pass < 4 && !container.inside(p); ++pass) {
        const auto w = container.closest(p);
        const double depth = std::max(0.0, -w.distance);
        deepest = std::max(deepest, depth);
        p = w.point + w.normal * std::max(e_ * depth, depth_min_);
        const double vn = v.dot(w.normal);
        if (vn < 0.0) v = v - w.normal * ((1.0 + e_) * vn);
        returned = true;
      }
      if (returned) {
        ++count;
        f.x[i] = p.x;
        f.y[i] = p.y;
        f.vx[i] = v.x;
        f.vy[i] = v.y;
        last_x_[k] = p.x;
        last_y_[k] = p.y;
        clearance_[k] = -1.0;  // re-measure next step
      } else {
        clearance_[k] = container.signed_distance(p);
      }
    }
    reflections_ += count;
    max_depth_ = deepest;
  }

  // For run_summary(): the mode, and with reflect how often and how deep particles were returned.
  nlohmann::json summary() const {
    nlohmann::json j = {{"run_away", enabled_ ? "reflect" : "none"}};
    if (enabled_) {
      j["run_away_reflections"] = reflections_;
      j["run_away_max_depth_over_dx"] = max_depth_ / dx_;
    }
    return j;
  }

  // Checkpoint: the counters (the clearance cache is rebuilt, it only saves work).
  nlohmann::json state() const { return {{"run_away", {{"reflections", reflections_}, {"max_depth", max_depth_}}}}; }
  void restore(const nlohmann::json& state) {
    if (!state.contains("run_away")) return;
    reflections_ = state.at("run_away").at("reflections").get<std::int64_t>();
    max_depth_ = state.at("run_away").at("max_depth").get<double>();
    std::fill(clearance_.begin(), clearance_.end(), -1.0);
  }

 private:
  bool enabled_;
  double e_, dx_ = 1.0, depth_min_ = 0.0;
  std::vector<double> clearance_, last_x_, last_y_;
  std::int64_t reflections_ = 0;
  double max_depth_ = 0.0;
};

}  // namespace wallbench::plugins::common
