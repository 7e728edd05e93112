#include "tank_frame.hpp"

#include "wallbench/pressure_sensor.hpp"

namespace wallbench {

TankFrame::TankFrame(const Simulation& sim) : moving(sim.walls_move()) {
  if (!moving) return;
  sim.fluid_in_container_frame(own);
  grid.build(own.x.data(), own.y.data(), own.size(), 0.5 * sim.physics().kernel.support());
}

double sensor_reading(const Simulation& sim, const TankFrame& tank, const ProbeSpec& p) {
  const auto& f = tank.fluid(sim);
  const FluidArraysView view{f.x.data(), f.y.data(), f.mass.data(), f.rho.data(), f.p.data(), &tank.fluid_grid(sim)};
  return face_average(p, p.tangent, view, sim.physics().kernel.type).value;
}

}  // namespace wallbench
