#pragma once
// Runs a fixed-wall algorithm in a moving container's own frame (plugin API 4): the fluid is
// taken into the container's coordinates with its velocity relative to the wall's rigid motion,
//     x' = Rᵀ(x − c) + c₀,   v' = Rᵀ(v − v_w(x)),
// the plugin's fixed-wall code runs there on the container as the scenario wrote it, and what it
// produced goes back: wall particles x = R(x' − c₀) + c, v = R v' + v_w(x); accelerations R a';
// corrected positions and velocities as the particles. Nothing is integrated in the moving frame,
// so no fictitious force enters: each evaluation is an instantaneous function of the relative
// positions and velocities, which is the moving-wall form of the treatments that use it (relative
// normal velocity, relative position, mirrored relative velocity: Monaghan & Kos 1999 as SPHysics
// moves its boundary particles, Monaghan 2005, Monaghan 1994; Colagrossi & Landrini 2003 and
// Ferrari et al. 2009 mirrors with the wall's velocity; docs/writing-a-plugin.md "Moving walls").
// A mirror image's velocity is the wall's rigid velocity at the image plus the mirrored relative
// velocity: for a translating wall exactly the foot-point form u_g = u − 2((u − U)·n)n (free slip)
// and 2U − u (no slip); under rotation the no-slip image is again exact (the foot point is the
// midpoint), and the free-slip image's tangential part carries ω × (x_g − x_i), a term of order ωh.
// Gravity is turned into the container's axes (Physics::gx, gy); a fixed container passes through
// untouched (the same objects: results stay bit-identical).
#include <algorithm>
#include <cstddef>
#include <vector>

#include "wallbench/plugin_api.hpp"

namespace wallbench::plugins::common {

// After a constraint ran on `frame` (the fluid in a body's frame, `before` as it was): the
// particles it changed (position or velocity) go back to `world` through the body's kinematics k;
// the others are left bit-for-bit as they were.
inline void corrections_to_world(const BodyKinematics& k, const FluidParticles& frame, const FluidParticles& before,
                                 FluidParticles& world) {
  for (std::size_t i = 0; i < world.size(); ++i) {
    if (frame.x[i] == before.x[i] && frame.y[i] == before.y[i] && frame.vx[i] == before.vx[i] && frame.vy[i] == before.vy[i]) continue;
    const geometry::Point2 x = k.to_world({frame.x[i], frame.y[i]});
    const geometry::Point2 v = k.rotate({frame.vx[i], frame.vy[i]}) + k.velocity_at(x);
    world.x[i] = x.x;
    world.y[i] = x.y;
    world.vx[i] = v.x;
    world.vy[i] = v.y;
  }
}

class ContainerFrame {
 public:
  // Whether the stage must run in the container's frame (the container is moving at ctx.time).
  static bool needed(const StepContext& ctx) { return ctx.container_kinematics().moving; }

  // Takes `world` into the frame of ctx's container; returns the copy (kept until the next call).
  const FluidParticles& enter(const StepContext& ctx, const FluidParticles& world) {
    to_body_frame(ctx.container_kinematics(), world, frame_);
    return frame_;
  }
  FluidParticles& fluid() { return frame_; }

  // ctx in the frame: the container as the scenario wrote it, gravity in its axes, no fluid grid
  // (the core's grid is on the world positions; the plugins that use this adapter keep their own).
  StepContext context(const StepContext& ctx) {
    const BodyKinematics& k = ctx.container_kinematics();
    physics_ = ctx.physics;
    const geometry::Point2 g = k.unrotate({ctx.physics.gx, ctx.physics.gy});
    physics_.gx = g.x;
    physics_.gy = g.y;
    return StepContext{*ctx.motion->bodies.front().shape, physics_, ctx.time, ctx.dt, ctx.step, nullptr, nullptr};
  }

  // Wall particles [first, size) made in the frame, back to the world.
  static void wall_to_world(const StepContext& ctx, WallParticles& wall, std::size_t first = 0) {
    const BodyKinematics& k = ctx.container_kinematics();
    for (std::size_t b = first; b < wall.size(); ++b) {
      const geometry::Point2 x = k.to_world({wall.x[b], wall.y[b]});
      const geometry::Point2 u = k.velocity_at(x);
      const geometry::Point2 v = k.rotate({wall.vx[b], wall.vy[b]}) + u, vv = k.rotate({wall.vvx[b], wall.vvy[b]}) + u;
      const geometry::Point2 n = k.rotate({wall.nx[b], wall.ny[b]});
      wall.x[b] = x.x;
      wall.y[b] = x.y;
      wall.vx[b] = v.x;
      wall.vy[b] = v.y;
      wall.vvx[b] = vv.x;
      wall.vvy[b] = vv.y;
      wall.nx[b] = n.x;
      wall.ny[b] = n.y;
    }
  }

  // Accelerations added in the frame (out holds what was there before plus the frame's terms in
  // frame axes for [0, n)): the frame's part is turned into world axes.
  static void terms_to_world(const StepContext& ctx, const WallTerms& before, WallTerms& out) {
    const BodyKinematics& k = ctx.container_kinematics();
    for (std::size_t i = 0; i < out.ax.size(); ++i) {
      const geometry::Point2 a = k.rotate({out.ax[i] - before.ax[i], out.ay[i] - before.ay[i]});
      out.ax[i] = before.ax[i] + a.x;
      out.ay[i] = before.ay[i] + a.y;
    }
  }

  // After a constraint ran on fluid(): the particles it changed (position or velocity) go back to
  // `world`; the others are left bit-for-bit as they were.
  void corrections_to_world(const StepContext& ctx, const FluidParticles& before, FluidParticles& world) const {
    common::corrections_to_world(ctx.container_kinematics(), frame_, before, world);
  }

 private:
  FluidParticles frame_;
  Physics physics_;
};

// The stage shapes, run in the container's frame when it moves and as they are otherwise.
// stage(const StepContext&, const FluidParticles&, WallTerms&): accelerations back in world axes.
template <class Stage>
void wall_terms_in_frame(ContainerFrame& frame, const StepContext& ctx, const FluidParticles& fluid, WallTerms& out, Stage&& stage) {
  if (!ContainerFrame::needed(ctx)) return stage(ctx, fluid, out);
  const WallTerms before = out;
  const FluidParticles& f = frame.enter(ctx, fluid);
  stage(frame.context(ctx), f, out);
  ContainerFrame::terms_to_world(ctx, before, out);
}
// stage(const StepContext&, const FluidParticles&, WallParticles&): the particles it made go back.
template <class Stage>
void wall_particles_in_frame(ContainerFrame& frame, const StepContext& ctx, const FluidParticles& fluid, WallParticles& wall,
                             Stage&& stage) {
  if (!ContainerFrame::needed(ctx)) return stage(ctx, fluid, wall);
  const FluidParticles& f = frame.enter(ctx, fluid);
  stage(frame.context(ctx), f, wall);
  ContainerFrame::wall_to_world(ctx, wall);
}
// stage(const StepContext&, FluidParticles&): the particles it corrected go back.
template <class Stage>
void constraint_in_frame(ContainerFrame& frame, const StepContext& ctx, FluidParticles& fluid, Stage&& stage) {
  if (!ContainerFrame::needed(ctx)) return stage(ctx, fluid);
  frame.enter(ctx, fluid);
  const FluidParticles before = frame.fluid();
  stage(frame.context(ctx), frame.fluid());
  frame.corrections_to_world(ctx, before, fluid);
}
// stage(const StepContext&, const FluidParticles&) -> double: a bound on the step from the relative motion.
template <class Stage>
double time_step_in_frame(ContainerFrame& frame, const StepContext& ctx, const FluidParticles& fluid, Stage&& stage) {
  if (!ContainerFrame::needed(ctx)) return stage(ctx, fluid);
  const FluidParticles& f = frame.enter(ctx, fluid);
  return stage(frame.context(ctx), f);
}

// Any wall body's frame (API 4): the adapter above for body b of ctx.motion, bodies[0] the
// container and bodies[1...] the scenario's bodies (plugin_api.hpp WallBody), with that body's
// kinematics and its shape as the scenario wrote it (its pose at t = 0). The same transformation,
//     x' = Rᵀ(x − c) + c₀,   v' = Rᵀ(v − v_b(x)),   a = R a',
// so a fixed-wall law run there is evaluated on the position and velocity relative to that body,
// and no fictitious force enters. A plugin that keeps one set of markers per body sums, over the
// bodies, its fixed-wall stage against body b's markers in body b's frame. A body that does not
// move passes through: the container with the context as it is (the same objects: results stay
// bit-identical to ContainerFrame's and to a fixed wall's), a body with its shape as the context's
// container. A body index the context does not hold (a test's context without motion: the
// container alone) is at rest.
class BodyFrame {
 public:
  static const BodyKinematics& kinematics(const StepContext& ctx, std::size_t b) {
    static const BodyKinematics at_rest;
    if (b == 0) return ctx.container_kinematics();
    return ctx.motion && b < ctx.motion->bodies.size() ? ctx.motion->bodies[b].kinematics : at_rest;
  }
  // Body b's shape in its own frame (the container: ctx.container without motion).
  static const geometry::Container& shape(const StepContext& ctx, std::size_t b) {
    if (ctx.motion && b < ctx.motion->bodies.size()) return *ctx.motion->bodies[b].shape;
    return ctx.container;
  }
  // Whether body b is moving at ctx.time (the stage must then run in its frame).
  static bool needed(const StepContext& ctx, std::size_t b) { return kinematics(ctx, b).moving; }

  // Takes `world` into body b's frame; returns the copy (kept until the next call).
  const FluidParticles& enter(const StepContext& ctx, std::size_t b, const FluidParticles& world) {
    to_body_frame(kinematics(ctx, b), world, frame_);
    return frame_;
  }
  FluidParticles& fluid() { return frame_; }

  // ctx in body b's frame: its shape as the context's container, gravity in its axes, no motion
  // (the body is at rest there). A moving body's has no fluid grid (the core's grid is on the world
  // positions; the plugins that use this adapter keep their own); a fixed one keeps ctx's. The
  // container at rest: ctx itself.
  StepContext context(const StepContext& ctx, std::size_t b) {
    const BodyKinematics& k = kinematics(ctx, b);
    if (!k.moving) {
      if (b == 0) return ctx;
      return StepContext{shape(ctx, b), ctx.physics, ctx.time, ctx.dt, ctx.step, ctx.fluid_grid, nullptr};
    }
    physics_ = ctx.physics;
    const geometry::Point2 g = k.unrotate({ctx.physics.gx, ctx.physics.gy});
    physics_.gx = g.x;
    physics_.gy = g.y;
    return StepContext{shape(ctx, b), physics_, ctx.time, ctx.dt, ctx.step, nullptr, nullptr};
  }

  // Zeroed terms for n fluid particles, for a stage run in a frame (kept until the next call).
  WallTerms& terms(std::size_t n) {
    terms_.resize_and_zero(n);
    return terms_;
  }
  // Terms a stage produced in body b's frame (frame axes) added to `out` in world axes.
  static void add_terms_to_world(const StepContext& ctx, std::size_t b, const WallTerms& in_frame, WallTerms& out) {
    const BodyKinematics& k = kinematics(ctx, b);
    for (std::size_t i = 0; i < out.ax.size(); ++i) {
      const geometry::Point2 a = k.rotate({in_frame.ax[i], in_frame.ay[i]});
      out.ax[i] += a.x;
      out.ay[i] += a.y;
    }
    for (std::size_t i = 0; i < out.drho.size(); ++i) out.drho[i] += in_frame.drho[i];
  }

 private:
  FluidParticles frame_;
  Physics physics_;
  WallTerms terms_;
};

// stage(const StepContext&, const FluidParticles&, WallTerms&) for body b: run in its frame when it
// moves, its accelerations added to `out` in world axes; otherwise on `out` directly.
template <class Stage>
void wall_terms_in_body_frame(BodyFrame& frame, const StepContext& ctx, std::size_t b, const FluidParticles& fluid, WallTerms& out,
                              Stage&& stage) {
  if (!BodyFrame::needed(ctx, b)) {
    if (b == 0) return stage(ctx, fluid, out);
    return stage(frame.context(ctx, b), fluid, out);
  }
  const FluidParticles& f = frame.enter(ctx, b, fluid);
  WallTerms& t = frame.terms(fluid.size());
  stage(frame.context(ctx, b), f, t);
  BodyFrame::add_terms_to_world(ctx, b, t, out);
}
// stage(const StepContext&, const FluidParticles&) for body b, in its frame when it moves: a figure
// of the relative motion (a bound on the step, or per-particle figures in the fluid's order, which
// the frame keeps); returns what stage returns.
template <class Stage>
auto in_body_frame(BodyFrame& frame, const StepContext& ctx, std::size_t b, const FluidParticles& fluid, Stage&& stage)
    -> decltype(stage(ctx, fluid)) {
  if (!BodyFrame::needed(ctx, b)) {
    if (b == 0) return stage(ctx, fluid);
    return stage(frame.context(ctx, b), fluid);
  }
  const FluidParticles& f = frame.enter(ctx, b, fluid);
  return stage(frame.context(ctx, b), f);
}

// wall_terms_in_body_frame for bodies 0 … count − 1: stage(ctx, fluid, out, body) adds body `body`'s
// fixed-wall terms (a plugin with one marker set per body).
template <class Stage>
void wall_terms_over_bodies(BodyFrame& frame, const StepContext& ctx, std::size_t count, const FluidParticles& fluid, WallTerms& out,
                            Stage&& stage) {
  for (std::size_t b = 0; b < count; ++b)
    wall_terms_in_body_frame(frame, ctx, b, fluid, out,
                             [&](const StepContext& c, const FluidParticles& f, WallTerms& o) { stage(c, f, o, b); });
}

// The largest over the fluid of a per-particle figure that adds over bodies 0 … count − 1 (a
// stiffness ω² that sums every boundary particle's share): share(ctx, fluid, body, sum) adds body
// `body`'s share, computed in its frame, into sum (the fluid's order). `sum` is the caller's buffer.
template <class Share>
double largest_sum_over_bodies(BodyFrame& frame, const StepContext& ctx, std::size_t count, const FluidParticles& fluid,
                               std::vector<double>& sum, Share&& share) {
  sum.assign(fluid.size(), 0.0);
  for (std::size_t b = 0; b < count; ++b)
    in_body_frame(frame, ctx, b, fluid, [&](const StepContext& c, const FluidParticles& f) { share(c, f, b, sum.data()); });
  double largest = 0.0;
  for (const double v : sum) largest = std::max(largest, v);
  return largest;
}

// stage(ctx, fluid) correcting the fluid against body b, in its frame when it moves: the particles
// it changed go back to the world (corrections_to_world), the others stay bit-for-bit.
template <class Stage>
void constraint_in_body_frame(BodyFrame& frame, const StepContext& ctx, std::size_t b, FluidParticles& fluid, Stage&& stage) {
  if (!BodyFrame::needed(ctx, b)) {
    if (b == 0) return stage(ctx, fluid);
    return stage(frame.context(ctx, b), fluid);
  }
  frame.enter(ctx, b, fluid);
  const FluidParticles before = frame.fluid();
  stage(frame.context(ctx, b), frame.fluid());
  corrections_to_world(BodyFrame::kinematics(ctx, b), frame.fluid(), before, fluid);
}

}  // namespace wallbench::plugins::common
