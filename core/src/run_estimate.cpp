#include "wallbench/run_estimate.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <string>

#include <sys/resource.h>

#include "wallbench/errors.hpp"

namespace wallbench {

namespace {
// Resident bytes per particle at the peak: the bytes per fluid particle measured over the dam break
// from dx = a/25 to a/200 (docs/performance.md "What limits the speed now", Memory), rounded up,
// plus the checkpoint's in-memory tree (≈ 13 doubles per particle at 16 B each) while one is written.
constexpr double kBytesPerParticle = 450.0 + 13 * 16.0;
constexpr double kFixedMb = 60.0;  // the binary, its libraries, CGAL's geometry, the plugin
std::string human(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3g", v);
  return buf;
}
}  // namespace

RunEstimate estimate_run(const Scenario& s) {
  const auto& ph = s.physics;
  RunEstimate e;
  for (const auto& b : s.fluid)
    e.fluid_particles += std::floor((b.max.x - b.min.x) / ph.dx + 1e-9) * std::floor((b.max.y - b.min.y) / ph.dx + 1e-9);
  const double layers = std::ceil(ph.kernel.support() / ph.dx);
  e.wall_particles = s.container ? s.container->perimeter() / ph.dx * layers : 0.0;
  // The criteria of the core's time step at the start (the step only shrinks later if the flow
  // compresses the fluid or accelerates it beyond g; docs/core.md "Time step").
  const double g = std::max(ph.gravity_magnitude(), 1e-12);
  const double c = ph.eos.c0, speed = std::sqrt(2.0 * g * ph.max_fall_height);
  double dt = s.time.cfl_used * ph.h / (c + speed);
  dt = std::min(dt, s.time.cfl_used * ph.h / (c + 1.2 * ph.alpha * c));
  dt = std::min(dt, s.time.force_factor * std::sqrt(ph.h / g));
  e.time_step = dt;
  const double settle = s.settle.enabled ? s.settle.min_time : 0.0;
  e.steps = std::ceil((settle + s.time.end) / dt);
  e.particle_steps = e.fluid_particles * e.steps;
  e.memory_mb = kFixedMb + (e.fluid_particles + e.wall_particles) * kBytesPerParticle / 1048576.0;
  return e;
}

// The least of what the machine has free, what this process may address (ulimit -v) and what its
// control group may hold (a batch system's memory limit, cgroup v2).
double available_memory_mb() {
  double mb = -1.0;
  auto take = [&mb](double v) {
    if (v > 0 && (mb < 0 || v < mb)) mb = v;
  };
  std::ifstream meminfo("/proc/meminfo");
  std::string key, unit;
  double kb = 0;
  while (meminfo >> key >> kb >> unit)
    if (key == "MemAvailable:") {
      take(kb / 1024.0);
      break;
    }
  rlimit limit{};
  if (getrlimit(RLIMIT_AS, &limit) == 0 && limit.rlim_cur != RLIM_INFINITY) take(static_cast<double>(limit.rlim_cur) / 1048576.0);
  std::ifstream cgroup("/sys/fs/cgroup/memory.max");
  std::string max;
  if (cgroup >> max && max != "max") take(std::stod(max) / 1048576.0);
  return mb;
}

void check_run_budget(const RunEstimate& e, double max_particle_steps, const std::string& where) {
  const std::string size = human(e.fluid_particles) + " fluid and about " + human(e.wall_particles) + " wall particles";
  const double available = available_memory_mb();
  if (available > 0 && e.memory_mb > available)
    throw InputError(where,
                     "needs about " + human(e.memory_mb) + " MB (" + size + "), but this machine has " + human(available) + " MB available",
                     "coarsen resolution.dx (memory goes as 1/dx²) or run it on a machine with more memory");
  if (max_particle_steps > 0 && e.particle_steps > max_particle_steps)
    throw InputError(where,
                     "would take about " + human(e.particle_steps) + " particle-steps (" + human(e.fluid_particles) +
                         " fluid particles × " + human(e.steps) + " steps of " + human(e.time_step) +
                         " s), above the budget --max-particle-steps " + human(max_particle_steps),
                     "coarsen resolution.dx (work goes as 1/dx³), shorten time.end, or raise --max-particle-steps");
}

}  // namespace wallbench
