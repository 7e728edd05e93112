#pragma once
// Measurements taken from the state for the series and the validation (DESIGN.md "Metrics").
#include <cmath>
#include <string>
#include <utility>
#include <vector>

#include "wallbench/simulation.hpp"

namespace wallbench::diagnostics {

// Fluid particles with at least this many fluid neighbours in the support count as "attached to
// the main body" (an isolated spray droplet has none or one).
inline constexpr int kAttachedNeighbours = 4;

// Surge front: largest x among attached fluid particles (m).
double front_x(const Simulation& sim);
// Residual column height at the back wall: highest attached particle with x < origin_x + 2h + dx
// (m, above the lowest point).
double residual_height(const Simulation& sim, double origin_x);
// Shepard-averaged fluid pressure within `radius` of `point` (NaN if no particle is there).
double probe_pressure(const Simulation& sim, double px, double py, double radius);
// Highest fluid particle above the container's lowest point, along −g (m): a jet thrown up a wall
// at release shows as a rise of it.
double fluid_top(const Simulation& sim);
// Largest fluid speed (m/s).
double max_speed(const Simulation& sim);

// RMS and max |sim − ref| of a simulated curve (x ascending) against reference points with x ≤ x_max,
// linearly interpolating the simulation; reference points outside the simulated range are skipped.
struct CurveError { double rms = NAN, max = NAN; int points = 0; };
CurveError compare_curve(const std::vector<std::pair<double, double>>& simulated,
                         const std::vector<std::pair<double, double>>& reference, double x_max);

}  // namespace wallbench::diagnostics
