#pragma once
// Shared by the wall-particle treatments that need the whole kernel support filled behind the wall
// (adami_2012, mdbc): layers of wall particles at the fluid's spacing, placed on curves offset
// behind the container curve (and inside each wall body) and sampled at equal arc length by
// geometry/ (as `dynamic` places its layers), each with the inward normal of its sample.
//
// Layer k lies at (offset + k·layer_spacing)·dx behind the wall curve. With offset = 0.5 the first
// layer is one spacing from the first fluid row (the fluid lattice starts dx/2 inside the wall),
// and the wall curve lies halfway between them: the "interface at dp/2" of DualSPHysics' mDBC and
// of Adami et al.'s dummy particles.
#include <cmath>

#include "wallbench/plugin_api.hpp"

namespace wallbench::plugins::common {

// Layers needed for the kernel support 2h of a fluid particle standing on the wall curve itself to
// reach no wall position left empty: the deepest layer at least 2h behind the curve is the first
// one past the support, so L = ceil((2h/dx − offset)/layer_spacing). h = 1.3 dx, offset 0.5: 3.
inline int layers_for_support(const Physics& ph, double offset, double layer_spacing) {
  const double need = (ph.kernel.support() / ph.dx - offset) / layer_spacing;
  return std::max(1, static_cast<int>(std::ceil(need - 1e-9)));
}

// Appends `layers` layers to `wall` (mass ρ0 dx², density ρ0, pressure 0, sound speed c0, velocity
// 0: a fixed wall), layer index k in `wall.layer`, each tagged with `body` (WallParticles::body:
// the core carries it with that body).
inline void place_wall_layers(const geometry::Container& container, const Physics& ph, int layers, double offset, double layer_spacing,
                              double spacing, WallParticles& wall, std::int32_t body = 0) {
  for (int k = 0; k < layers; ++k) {
    const double d = (offset + k * layer_spacing) * ph.dx;
    const auto curve = d > 0 ? container.offset(d) : nullptr;
    const auto& layer = curve ? *curve : container;
    for (const auto& s : layer.sample_by_arc_length(spacing * ph.dx))
      wall.push_back(s.point.x, s.point.y, 0.0, 0.0, ph.eos.rho0, ph.eos.pressure(ph.eos.rho0), ph.eos.c0, ph.fluid_mass, s.normal.x,
                     s.normal.y, k, -1, body);
  }
}

// The layers of every wall body of a set-up context (plugin API 4): the container's behind its
// wall, then each body's inside its solid (a body's shape is a Container::solid view, offset into
// the solid), each particle tagged with its body index. The container alone when ctx.motion is
// null; with the container alone the particles are place_wall_layers' on ctx.container.
inline void place_wall_layers_in_bodies(const SetupContext& ctx, int layers, double offset, double layer_spacing, double spacing,
                                        WallParticles& wall) {
  for_each_wall_body(ctx, [&](std::size_t b, const WallBody& w) {
    place_wall_layers(*w.shape, ctx.physics, layers, offset, layer_spacing, spacing, wall, static_cast<std::int32_t>(b));
  });
}

}  // namespace wallbench::plugins::common
