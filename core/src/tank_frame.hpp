#pragma once
// The fluid as the container sees it, for what a run measures in the container's frame (series
// rows, wall-pressure sensors, the hydrostatic field).
#include "wallbench/neighbour_grid.hpp"
#include "wallbench/scenario.hpp"
#include "wallbench/simulation.hpp"

namespace wallbench {

// A moving tank's own frame, with a grid on those positions for the sensors; for a fixed tank, the
// simulation's own arrays (nothing copied).
struct TankFrame {
  explicit TankFrame(const Simulation& sim);
  const FluidParticles& fluid(const Simulation& sim) const { return moving ? own : sim.fluid(); }
  const NeighbourGrid& fluid_grid(const Simulation& sim) const { return moving ? grid : sim.fluid_grid(); }
  // A world vector in the container's axes.
  geometry::Point2 axes(const Simulation& sim, geometry::Point2 v) const { return moving ? sim.container_kinematics().unrotate(v) : v; }
  bool moving;
  FluidParticles own;
  NeighbourGrid grid;
};

// The probe's face average now (wallbench/pressure_sensor.hpp), on the wall where the scenario put
// it: a probe on a moving tank moves with it.
double sensor_reading(const Simulation& sim, const TankFrame& tank, const ProbeSpec& probe);

}  // namespace wallbench
