#pragma once
// The physics both wall fixtures (wall_force_fixture.hpp, wall_particle_fixture.hpp) test plugins
// at: a dam-break-like case at dx = 0.02, h = 1.3 dx, Wendland C2, c0 = 10√(2gH) for H = depth.
#include <cmath>

#include "wallbench/geometry/point.hpp"
#include "wallbench/particles.hpp"
#include "wallbench/physics.hpp"

namespace wallbench::test {

inline Physics wall_test_physics(double depth) {
  Physics ph;
  ph.dx = 0.02;
  ph.h = 1.3 * ph.dx;
  ph.kernel.type = Kernel::Type::wendland_c2;
  ph.kernel.h = ph.h;
  ph.gx = 0.0;
  ph.gy = -9.81;
  ph.max_fall_height = depth;
  ph.eos.rho0 = 1000.0;
  ph.eos.c0 = 10.0 * std::sqrt(2.0 * 9.81 * depth);
  ph.fluid_mass = ph.eos.rho0 * ph.dx * ph.dx;
  return ph;
}

// One fluid particle at p moving at v, at rest density (p = 0, c = c0, mass ρ0 dx²).
inline FluidParticles one_fluid_particle(const Physics& ph, geometry::Point2 p, geometry::Point2 v) {
  FluidParticles f;
  f.resize(1);
  f.x[0] = p.x;
  f.y[0] = p.y;
  f.vx[0] = v.x;
  f.vy[0] = v.y;
  f.rho[0] = ph.eos.rho0;
  f.p[0] = 0.0;
  f.c[0] = ph.eos.c0;
  f.mass[0] = ph.fluid_mass;
  f.id[0] = 0;
  return f;
}

}  // namespace wallbench::test
