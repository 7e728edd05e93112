#pragma once
// Shared by the repulsive-force wall treatments (monaghan_kos, monaghan_2005, lennard_jones):
//
//   WallMarkers      one line of fixed boundary particles (BPs) sampled at equal arc length from
//                    the container curve (or a curve offset behind/in front of it), each with its
//                    inward normal n, tangent t (counter-clockwise, t = rot(−90°) n) and the
//                    distances Δb_prev / Δb_next to its neighbours along the line, plus a static
//                    NeighbourGrid over the markers built once at set-up.
//   gather_wall_terms  the per-fluid-particle gather loop (OpenMP, no scatter) that calls a
//                    plugin's inline force law for every marker within reach.
//   publish_bodies   one WallMarkers per wall body (the container and the scenario's bodies,
//                    plugin_api.hpp WallBody; a body's shape is a solid view, so the same
//                    placement puts its line on its faces) into the output, each with its body.
//
// The normals and tangents come from geometry/ (sample_by_arc_length): at a sharp corner the sample
// normal is the average of the two segment normals, i.e. the bisector — the same corner rule as
// SPHysics' updateNormals_2D.f (n from the chord r_next − r_prev). Nothing here assumes an
// axis-aligned wall.
//
// The markers do not join the SPH sums (WallParticles::joins_sums = false); they are copied into
// WallParticles only so that they are written to the output for display.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <vector>

#include "wallbench/plugin_api.hpp"

namespace wallbench::plugins::common {

struct WallMarkers {
  std::vector<double> x, y;              // position (m)
  std::vector<double> nx, ny;            // inward unit normal
  std::vector<double> tx, ty;            // unit tangent, counter-clockwise along the curve
  std::vector<double> db_prev, db_next;  // distance to the previous / next marker along the line (m)
  std::vector<double> elevation;         // height above the container's lowest point along −g (m)
  NeighbourGrid grid;
  double reach = 0.0;  // search radius the grid serves (m)

  std::size_t size() const { return x.size(); }

  // One line of markers at distance `offset` (m) behind the container curve (offset > 0: behind
  // the wall, as Container::offset; 0: on the curve; < 0: inside), sampled at arc-length spacing
  // <= `spacing` (m). `reach` is the largest marker–fluid distance the force law uses.
  void place(const geometry::Container& container, const Physics& ph, double offset, double spacing, double search_reach) {
    place(container, ph, offset, spacing, search_reach, container);
  }
  // The same line on `wall` (a container, or a wall body's shape: plugin_api.hpp WallBody), with
  // `elevation` measured from the lowest point of `datum` along −g (a body's markers: from the
  // container's, so that the elevation of a point is one thing whichever wall it is on).
  void place(const geometry::Container& wall, const Physics& ph, double offset, double spacing, double search_reach,
             const geometry::Container& datum) {
    const auto moved = offset != 0.0 ? wall.offset(offset) : nullptr;
    const geometry::Container& line = moved ? *moved : wall;
    const auto samples = line.sample_by_arc_length(spacing);
    const geometry::Point2 g{ph.gx, ph.gy};
    const double gmag = g.norm();
    const geometry::Point2 up = gmag > 0 ? g * (-1.0 / gmag) : geometry::Point2{0.0, 1.0};
    const double lowest = datum.lowest_height(g);
    const std::size_t n = samples.size();
    x.resize(n);
    y.resize(n);
    nx.resize(n);
    ny.resize(n);
    tx.resize(n);
    ty.resize(n);
    db_prev.resize(n);
    db_next.resize(n);
    elevation.resize(n);
    for (std::size_t b = 0; b < n; ++b) {
      const auto& s = samples[b];
      x[b] = s.point.x;
      y[b] = s.point.y;
      nx[b] = s.normal.x;
      ny[b] = s.normal.y;
      tx[b] = s.tangent.x;
      ty[b] = s.tangent.y;
      db_prev[b] = s.spacing_prev;
      db_next[b] = s.spacing_next;
      elevation[b] = up.dot(s.point) - lowest;
    }
    reach = search_reach;
    grid.build(x.data(), y.data(), n, reach);
  }

  // Largest gap between neighbouring markers (m).
  double max_spacing() const {
    double m = 0.0;
    for (std::size_t b = 0; b < size(); ++b) m = std::max({m, db_prev[b], db_next[b]});
    return m;
  }

  // Appends the markers to the core's wall particles as body `body`'s (the core carries them with
  // it), for output only; the flags are publish_bodies'.
  void append_to(WallParticles& wall, const Physics& ph, double marker_mass, std::int32_t body) const {
    for (std::size_t b = 0; b < size(); ++b)
      wall.push_back(x[b], y[b], 0.0, 0.0, ph.eos.rho0, 0.0, ph.eos.c0, marker_mass, nx[b], ny[b], 0, -1, body);
  }

  // f(b, dx, dy, r2) for every marker b within `reach` of (px, py); dx = px − x_b.
  template <class F>
  void for_each_near(double px, double py, F&& f) const {
    grid.for_each_neighbour(px, py, x.data(), y.data(), reach, std::forward<F>(f));
  }
};

// One marker set per wall body (index = the body's: 0 the container, plugin_api.hpp WallBody) into
// the core's wall particles, for output only, each marker with its body so that the core carries
// it.
inline void publish_bodies(const std::vector<WallMarkers>& bodies, WallParticles& wall, const Physics& ph, double marker_mass) {
  wall.clear();
  wall.joins_sums = false;
  wall.wants_density_rate = false;
  wall.positions_change = false;
  for (std::size_t k = 0; k < bodies.size(); ++k) bodies[k].append_to(wall, ph, marker_mass, static_cast<std::int32_t>(k));
}

// run_summary's facts of one marker set per body: their number, the largest gap between
// neighbours, and with bodies the number on each.
inline void summarise_markers(const std::vector<WallMarkers>& bodies, nlohmann::json& summary) {
  std::size_t count = 0;
  double spacing = 0.0;
  for (const auto& m : bodies) {
    count += m.size();
    spacing = std::max(spacing, m.max_spacing());
  }
  summary["boundary_particles"] = count;
  summary["max_bp_spacing"] = spacing;
  if (bodies.size() < 2) return;
  summary["boundary_particles_per_body"] = nlohmann::json::array();
  for (const auto& m : bodies) summary["boundary_particles_per_body"].push_back(m.size());
}

// For every fluid particle i (OpenMP over i, gather only), calls
//     law(i, b, dx, dy, r2, ax, ay)
// for each marker b within reach, where (dx, dy) = r_i − r_b and law adds to the accumulators
// ax, ay. The sums go to out.ax/out.ay (the core books their power as wall work).
template <class Law>
void gather_wall_terms(const FluidParticles& fluid, const WallMarkers& markers, WallTerms& out, Law&& law) {
  const std::size_t n = fluid.size();
  const double* __restrict px = fluid.x.data();
  const double* __restrict py = fluid.y.data();
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i) {
    double ax = 0.0, ay = 0.0;
    markers.for_each_near(px[i], py[i], [&](std::uint32_t b, double dx, double dy, double r2) { law(i, b, dx, dy, r2, ax, ay); });
    out.ax[i] += ax;
    out.ay[i] += ay;
  }
}

// The fall height H used by scale defaults (Monaghan 1994 D = 5gH; the still-water level of a
// dam break): the value given, or the scenario's highest initial fluid point when 0.
inline double height_or_fall_height(double given, const Physics& ph) { return given > 0.0 ? given : ph.max_fall_height; }

}  // namespace wallbench::plugins::common
