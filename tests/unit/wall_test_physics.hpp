#pragma once
// The physics both wall fixtures (wall_force_fixture.hpp, wall_particle_fixture.hpp) test plugins
// at: a dam-break-like case at dx = 0.02, h = 1.3 dx, Wendland C2, c0 = 10√(2gH) for H = depth.
#include <cmath>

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

}  // namespace wallbench::test
