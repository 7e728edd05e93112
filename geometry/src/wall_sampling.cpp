// Wall sampling by equal arc length (what the walls need) and by equal Δx (what the dissertation's
// fig. 20 shows going wrong on steep walls; kept so tests can measure the gaps it leaves).
#include "wall_sampling.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "wallbench/errors.hpp"

namespace wallbench::geometry::detail {

namespace {

void check_spacing(double spacing, const char* where, double perimeter) {
  if (!(spacing > 0.0) || !std::isfinite(spacing))
    throw InputError(where, "spacing must be a positive number, got " + std::to_string(spacing),
                     "pass the wall particle spacing in metres (usually the particle spacing dx)");
  if (perimeter / spacing > 5e7)
    throw InputError(where, "spacing " + std::to_string(spacing) + " would give more than 5e7 wall points",
                     "use a spacing comparable to the particle spacing");
}

// Normal at a corner vertex: the bisector of its two segment normals (the segment's own normal if the
// corner is a needle, where the bisector vanishes).
Point2 bisector(const Polyline& pl, int vertex) {
  const Point2 sum = pl.normal[pl.prev(vertex)] + pl.normal[vertex];
  return sum.norm() > 1e-9 ? normalized(sum) : pl.normal[vertex];
}

WallSample make_sample(Point2 point, Point2 normal, double arc) { return {point, normal, {normal.y, -normal.x}, arc, 0.0, 0.0}; }

// Spacing along the curve between consecutive samples (sorted by arc length; the curve is closed).
void fill_spacings(std::vector<WallSample>& out, double perimeter) {
  const std::size_t n = out.size();
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t j = (i + 1) % n;
    double gap = out[j].arc_length - out[i].arc_length;
    if (j == 0) gap += perimeter;
    out[i].spacing_next = gap;
    out[j].spacing_prev = gap;
  }
}

}  // namespace

std::vector<int> corner_vertices(const Polyline& pl, double corner_angle_deg) {
  std::vector<int> c;
  for (int i = 0; i < pl.size(); ++i)
    if (std::abs(pl.turning_deg(i)) > corner_angle_deg) c.push_back(i);
  return c;
}

std::vector<WallSample> sample_by_arc_length(const Polyline& pl, double spacing, double corner_angle_deg) {
  check_spacing(spacing, "Container::sample_by_arc_length", pl.perimeter);
  const int m = pl.size();
  const std::vector<int> corners = corner_vertices(pl, corner_angle_deg);
  std::vector<char> is_corner(m, 0);
  for (int c : corners) is_corner[c] = 1;

  // Along a smooth piece the normal is interpolated between vertex normals (the bisectors), which
  // follows a refined curved wall far better than the piecewise-constant segment normals. A corner
  // end contributes its segment's own normal instead, so the walls of a box keep exact normals.
  // The blend is confined to w = min(len/2, spacing) from each end: on a finely divided curve
  // (segments shorter than the spacing) it runs bisector → segment normal → bisector along every
  // segment, while a long straight wall keeps its own exact normal beyond one spacing of a vertex
  // that turns by less than the corner angle. (Blending across a whole long segment tilted the
  // normal of a wedge's 1.3 m arm by up to 5.6° towards the 22.5° kink at its top, and the force
  // walls pushed the pool at rest along the wall.)
  auto normal_at = [&](int seg, double t) {
    const Point2 ns = pl.normal[seg];
    const Point2 n0 = is_corner[seg] ? ns : bisector(pl, seg);
    const int e = pl.next(seg);
    const Point2 n1 = is_corner[e] ? ns : bisector(pl, e);
    const double len = pl.len[seg], w = std::min(0.5 * len, spacing);
    const double a0 = w > 0 ? std::max(0.0, 1.0 - t * len / w) : 0.0;
    const double a1 = w > 0 ? std::max(0.0, 1.0 - (1.0 - t) * len / w) : 0.0;
    const Point2 n = n0 * a0 + n1 * a1 + ns * (1.0 - a0 - a1);
    return n.norm() > 1e-9 ? normalized(n) : ns;
  };

  // Pieces between consecutive corners; with no corner, one closed piece starting at vertex 0.
  std::vector<double> starts, lengths;
  if (corners.empty()) {
    starts = {0.0};
    lengths = {pl.perimeter};
  } else {
    for (std::size_t k = 0; k < corners.size(); ++k) {
      const double a = pl.s[corners[k]];
      const double b = k + 1 < corners.size() ? pl.s[corners[k + 1]] : pl.s[corners[0]] + pl.perimeter;
      starts.push_back(a);
      lengths.push_back(b - a);
    }
  }

  std::vector<WallSample> out;
  for (std::size_t k = 0; k < starts.size(); ++k) {
    // ceil(L/Δ) arcs so every arc ≤ Δ; the 1e-9 keeps L = 50Δ from becoming 51 arcs by rounding.
    const int n = std::max(1, static_cast<int>(std::ceil(lengths[k] / spacing - 1e-9)));
    const double step = lengths[k] / n;
    for (int i = 0; i < n; ++i) {
      double arc = starts[k] + i * step;
      if (arc >= pl.perimeter) arc -= pl.perimeter;
      if (i == 0 && !corners.empty()) {
        const int c = corners[k];
        out.push_back(make_sample(pl.v[c], bisector(pl, c), pl.s[c]));
        continue;
      }
      int seg;
      double t;
      pl.locate(arc, seg, t);
      out.push_back(make_sample(pl.point_on(seg, t), normal_at(seg, t), arc));
    }
  }
  std::sort(out.begin(), out.end(), [](const WallSample& a, const WallSample& b) { return a.arc_length < b.arc_length; });
  fill_spacings(out, pl.perimeter);
  return out;
}

std::vector<WallSample> sample_by_equal_dx(const Polyline& pl, double dx) {
  check_spacing(dx, "Container::sample_by_equal_dx", pl.hi.x - pl.lo.x);
  const int m = pl.size();
  std::vector<WallSample> out;
  auto add = [&](int seg, double t) {
    if (t >= 1.0) seg = pl.next(seg), t = 0.0;
    const Point2 n = t == 0.0 ? bisector(pl, seg) : pl.normal[seg];
    out.push_back(make_sample(pl.point_on(seg, t), n, pl.s[seg] + t * pl.len[seg]));
  };
  const int columns = static_cast<int>(std::floor((pl.hi.x - pl.lo.x) / dx + 1e-9));
  for (int k = 0; k <= columns; ++k) {
    const double x = pl.lo.x + k * dx;
    for (int i = 0; i < m; ++i) {
      const Point2 a = pl.v[i], b = pl.v[pl.next(i)];
      if (x < std::min(a.x, b.x) || x > std::max(a.x, b.x)) continue;
      if (a.x == b.x) {  // a vertical edge at this x: its ends (the naive method has no more to offer)
        add(i, 0.0);
        add(i, 1.0);
      } else {
        add(i, std::clamp((x - a.x) / (b.x - a.x), 0.0, 1.0));
      }
    }
  }
  std::sort(out.begin(), out.end(), [](const WallSample& a, const WallSample& b) { return a.arc_length < b.arc_length; });
  // A vertex is found by both of its edges: keep one.
  const double tol = 1e-12 * pl.perimeter;
  out.erase(
      std::unique(out.begin(), out.end(), [&](const WallSample& a, const WallSample& b) { return (a.point - b.point).norm() <= tol; }),
      out.end());
  if (out.size() > 1 && (out.front().point - out.back().point).norm() <= tol) out.pop_back();
  fill_spacings(out, pl.perimeter);
  return out;
}

}  // namespace wallbench::geometry::detail
