// Refining the 2nP-catenary curve y = scale (cosh(β u^2n) − 1)/α (eq. 5.6) into a polyline.
//
// Sampling at equal x fails exactly where the dissertation says (its fig. 20): for n = 36 the wall
// near |u| = 1 rises ~1 m over ~0.01 m of x. So the vertices are equidistributed in a monitor that
// combines arc length and tangent turning,
//     dM = ds / L_max + |dφ| / φ_max,      φ = atan(f'(x))  (the Frenet angle of eqs. 5.14–5.15),
// i.e. one vertex per unit of M: every segment is shorter than L_max AND its tangent turns less than
// φ_max. On the flat bottom and the straight upper walls that is uniform arc-length spacing; in the
// tight bend between them (curvature up to ~10²/scale for n = 36) the spacing shrinks so the polyline
// normals stay within φ_max/2 of the analytic ones. Chord deviation ≤ L·φ_max/8 ≈ 1e-6·scale, far
// below scale/2000.
//
// M is integrated on a dense, adaptively bisected set of x (bisected until each piece is 1/16 of
// the targets), then inverted by linear interpolation. Only the right half is computed and mirrored,
// so the polyline is exactly symmetric about the axis (symmetric scenarios stay symmetric).
#include "catenary_polyline.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

namespace wallbench::geometry::detail {

namespace {

struct Node {
  double x, m;  // local x and monitor value
};

}  // namespace

std::vector<Point2> catenary_polyline(const CatenaryWellShape& w, const CatenaryRefinement& r) {
  const double x_end = w.half_width();
  const double H = w.truncation_height;
  const double l_max = std::min(w.scale * r.max_segment_over_scale, H / 200.0);
  auto point = [&](double x) { return Point2{x, w.height(x)}; };
  auto angle = [&](double x) { return std::atan(w.slope(x)); };
  auto dm = [&](double a, double b) { return (point(b) - point(a)).norm() / l_max + std::abs(angle(b) - angle(a)) / r.max_turn_rad; };

  // Dense monitor on [0, x_end] by adaptive bisection (depth-first, left to right).
  std::vector<Node> dense{{0.0, 0.0}};
  std::vector<std::pair<double, double>> stack{{0.0, x_end}};
  while (!stack.empty()) {
    auto [a, b] = stack.back();
    stack.pop_back();
    const double inc = dm(a, b);
    if (inc > 1.0 / 16.0 && b - a > 1e-14 * w.scale) {
      const double mid = 0.5 * (a + b);
      stack.push_back({mid, b});  // right half processed after the left half
      stack.push_back({a, mid});
    } else {
      dense.push_back({b, dense.back().m + inc});
    }
  }

  // One half gets N segments; the whole curve 2N, plus the lid.
  const double m_total = dense.back().m;
  const int n_half = std::clamp(static_cast<int>(std::ceil(m_total)), 4, (r.max_vertices - 1) / 2);
  std::vector<double> xs(n_half + 1);
  xs[0] = 0.0;
  xs[n_half] = x_end;
  std::size_t k = 0;
  for (int j = 1; j < n_half; ++j) {
    const double target = m_total * j / n_half;
    while (dense[k + 1].m < target) ++k;
    const double f = (target - dense[k].m) / (dense[k + 1].m - dense[k].m);
    xs[j] = dense[k].x + f * (dense[k + 1].x - dense[k].x);
  }

  // Local frame, CCW from the bottom centre: right branch up, lid, left branch down.
  std::vector<Point2> local;
  local.reserve(2 * n_half);
  for (int j = 0; j < n_half; ++j) local.push_back(point(xs[j]));
  local.push_back({x_end, H});
  local.push_back({-x_end, H});
  for (int j = n_half - 1; j >= 1; --j) local.push_back({-xs[j], local[j].y});

  std::vector<Point2> world;
  world.reserve(local.size());
  for (const auto& p : local) world.push_back(w.to_world(p));
  return world;
}

}  // namespace wallbench::geometry::detail
