#pragma once
// What a run will cost, from the scenario alone, before anything is allocated: particles from the
// fluid blocks and the wall's length, steps from the time-step criteria at the start
// (docs/core.md "Time step"), memory from the measured bytes per particle (docs/performance.md).
// `wallbench run` refuses a scenario whose estimate exceeds the machine's available memory or the
// --max-particle-steps budget; `compare` orders its queue by particle_steps.
#include <cstdint>

#include "wallbench/scenario.hpp"

namespace wallbench {

struct RunEstimate {
  double fluid_particles = 0;  // lattice points of the blocks (clipped blocks hold fewer)
  double wall_particles = 0;   // perimeter/dx per layer, as many layers as the kernel support spans
  double time_step = 0;        // s: the criteria at rest with c = c0 and |v| = √(2 g H)
  double steps = 0;            // (settle minimum time + time.end) / time_step
  double particle_steps = 0;   // fluid_particles × steps
  double memory_mb = 0;        // resident memory expected at the peak
};

RunEstimate estimate_run(const Scenario& scenario);

// The memory this machine can give a new process now (MemAvailable), in MB; < 0 if unknown.
double available_memory_mb();

// Throws InputError (exit 2) when the estimate exceeds the available memory, or `max_particle_steps`
// (> 0), saying by how much and how to fix it. `where` names the scenario file.
void check_run_budget(const RunEstimate& estimate, double max_particle_steps, const std::string& where);

}  // namespace wallbench
