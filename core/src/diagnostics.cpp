#include "wallbench/diagnostics.hpp"

#include <algorithm>
#include <limits>

namespace wallbench::diagnostics {

double front_x(const Simulation& sim) {
  const auto& f = sim.fluid();
  const auto& count = sim.neighbour_counts();
  double front = -std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < f.size(); ++i)
    if (count[i] >= kAttachedNeighbours && !sim.is_outside(i)) front = std::max(front, f.x[i]);
  return front;
}

double residual_height(const Simulation& sim, double origin_x) {
  const auto& f = sim.fluid();
  const auto& count = sim.neighbour_counts();
  // Within the kernel support (plus a spacing) of the back wall: force methods hold the fluid up to
  // ~2h off the wall, and a narrower window would find no particle there.
  const double limit = origin_x + sim.physics().kernel.support() + sim.physics().dx;
  const double bottom = sim.scenario().container->lowest_height({sim.physics().gx, sim.physics().gy});
  double top = 0.0;
  for (std::size_t i = 0; i < f.size(); ++i)
    if (f.x[i] < limit && count[i] >= kAttachedNeighbours && !sim.is_outside(i)) top = std::max(top, f.y[i] - bottom);
  return top;
}

double probe_pressure(const Simulation& sim, double px, double py, double radius) {
  const auto& f = sim.fluid();
  const Kernel kernel{sim.physics().kernel.type, 0.5 * radius};
  double num = 0, den = 0;
  sim.fluid_grid().for_each_neighbour(px, py, f.x.data(), f.y.data(), radius, [&](std::uint32_t j, double, double, double r2) {
    const double w = kernel.w(std::sqrt(r2)) * f.mass[j] / f.rho[j];
    num += w * f.p[j];
    den += w;
  });
  return den > 0 ? num / den : NAN;
}

double fluid_top(const Simulation& sim) {
  const auto& f = sim.fluid();
  const auto& ph = sim.physics();
  const double g = ph.gravity_magnitude();
  if (g <= 0.0) return NAN;
  const double lowest = sim.scenario().container->lowest_height({ph.gx, ph.gy});
  double top = -INFINITY;
  for (std::size_t i = 0; i < f.size(); ++i)
    if (!sim.is_outside(i)) top = std::max(top, -(ph.gx * f.x[i] + ph.gy * f.y[i]) / g - lowest);
  return top;
}

double max_speed(const Simulation& sim) {
  const auto& f = sim.fluid();
  double v2 = 0;
  for (std::size_t i = 0; i < f.size(); ++i) v2 = std::max(v2, f.vx[i] * f.vx[i] + f.vy[i] * f.vy[i]);
  return std::sqrt(v2);
}

CurveError compare_curve(const std::vector<std::pair<double, double>>& sim,
                         const std::vector<std::pair<double, double>>& ref, double x_max) {
  CurveError e;
  if (sim.size() < 2) return e;
  double sum2 = 0, worst = 0;
  for (const auto& [x, y] : ref) {
    if (x > x_max || x < sim.front().first || x > sim.back().first) continue;
    auto hi = std::lower_bound(sim.begin(), sim.end(), x, [](const auto& a, double v) { return a.first < v; });
    if (hi == sim.end()) continue;
    double value = hi->second;
    if (hi != sim.begin() && hi->first != x) {
      const auto lo = hi - 1;
      const double w = (x - lo->first) / (hi->first - lo->first);
      value = lo->second + w * (hi->second - lo->second);
    }
    const double d = value - y;
    sum2 += d * d;
    worst = std::max(worst, std::abs(d));
    ++e.points;
  }
  if (e.points > 0) {
    e.rms = std::sqrt(sum2 / e.points);
    e.max = worst;
  }
  return e;
}

}  // namespace wallbench::diagnostics
