// Validation and per-segment data of the container polyline.
#include "polyline.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "cgal_types.hpp"
#include "wallbench/errors.hpp"

namespace wallbench::geometry::detail {

Point2 normalized(Point2 a) {
  const double n = a.norm();
  return {a.x / n, a.y / n};
}

double Polyline::turning_deg(int i) const {
  const Point2 a = dir[prev(i)], b = dir[i];
  return std::atan2(a.cross(b), a.dot(b)) * 180.0 / M_PI;
}

void Polyline::locate(double arc, int& segment, double& t) const {
  arc = std::fmod(arc, perimeter);
  if (arc < 0) arc += perimeter;
  // s is sorted; the segment is the last vertex whose arc length is <= arc.
  auto it = std::upper_bound(s.begin(), s.end() - 1, arc);
  segment = std::max(0, static_cast<int>(it - s.begin()) - 1);
  t = std::clamp((arc - s[segment]) / len[segment], 0.0, 1.0);
}

namespace {

std::string fmt(Point2 p) {
  std::ostringstream o;
  o << "[" << p.x << ", " << p.y << "]";
  return o.str();
}

// Only called when is_simple() failed: name one offending pair so the user can find it (O(n²)).
std::string first_crossing(const std::vector<Point2>& p) {
  const int m = static_cast<int>(p.size());
  if (m > 4000) return "";
  for (int i = 0; i < m; ++i) {
    const CSegment a(to_cgal(p[i]), to_cgal(p[(i + 1) % m]));
    for (int j = i + 2; j < m; ++j) {
      if (i == 0 && j == m - 1) continue;  // adjacent through the closure
      const CSegment b(to_cgal(p[j]), to_cgal(p[(j + 1) % m]));
      if (CGAL::do_intersect(a, b))
        return " (edge " + std::to_string(i) + "→" + std::to_string((i + 1) % m) + " meets edge " + std::to_string(j) + "→" +
               std::to_string((j + 1) % m) + ")";
    }
  }
  return "";
}

}  // namespace

Polyline make_polyline(std::vector<Point2> pts, const std::string& where, bool keep_order) {
  if (pts.size() < 3)
    throw InputError(where, "a polygon needs at least 3 points, got " + std::to_string(pts.size()),
                     "list the corners of the container as [[x, y], ...] (3 or more, no closing repeat)");
  for (std::size_t i = 0; i < pts.size(); ++i)
    // The bound keeps squares finite in CGAL's predicates (an overflow there aborts inside GMP).
    if (!(std::abs(pts[i].x) <= 1e100 && std::abs(pts[i].y) <= 1e100))
      throw InputError(where + "/" + std::to_string(i), "point " + fmt(pts[i]) + " is not finite or beyond 1e100 m",
                       "use finite coordinates in metres");
  for (std::size_t i = 0; i < pts.size(); ++i) {
    const std::size_t j = (i + 1) % pts.size();
    if (pts[i].x != pts[j].x || pts[i].y != pts[j].y) continue;
    if (j == 0)
      throw InputError(where + "/" + std::to_string(i), "the last point " + fmt(pts[i]) + " repeats the first",
                       "drop the last point: the polygon closes itself");
    throw InputError(where + "/" + std::to_string(j), "point " + fmt(pts[j]) + " repeats the previous point",
                     "remove the duplicate point (zero-length edges have no normal)");
  }
  CPolygon poly;
  for (const auto& p : pts) poly.push_back(to_cgal(p));
  if (!poly.is_simple())
    throw InputError(where, "the polygon is not simple: its edges cross or touch" + first_crossing(pts),
                     "order the points along the boundary so that no two edges meet except at shared corners");
  const auto orient = poly.orientation();
  if (orient == CGAL::COLLINEAR)
    throw InputError(where, "the polygon has zero area (all points on one line)", "give the corners of a 2D region");
  if (orient == CGAL::CLOCKWISE) {
    if (keep_order)
      throw InputError(where, "the curve is clockwise: the operation turned it inside out",
                       "use a smaller distance (an inward offset must stay below the container's half-thickness)");
    std::reverse(pts.begin(), pts.end());
  }

  Polyline pl;
  pl.v = std::move(pts);
  const int m = pl.size();
  pl.dir.resize(m);
  pl.normal.resize(m);
  pl.len.resize(m);
  pl.s.assign(m + 1, 0.0);
  pl.lo = pl.hi = pl.v[0];
  for (int i = 0; i < m; ++i) {
    const Point2 d = pl.v[pl.next(i)] - pl.v[i];
    pl.len[i] = d.norm();
    pl.dir[i] = d * (1.0 / pl.len[i]);
    pl.normal[i] = {-pl.dir[i].y, pl.dir[i].x};
    pl.s[i + 1] = pl.s[i] + pl.len[i];
    pl.lo = {std::min(pl.lo.x, pl.v[i].x), std::min(pl.lo.y, pl.v[i].y)};
    pl.hi = {std::max(pl.hi.x, pl.v[i].x), std::max(pl.hi.y, pl.v[i].y)};
  }
  pl.perimeter = pl.s[m];
  pl.area = std::abs(CGAL::to_double(poly.area()));
  return pl;
}

}  // namespace wallbench::geometry::detail
