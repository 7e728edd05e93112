#pragma once
// A validated closed counter-clockwise polyline with the per-segment data every query needs.
// Segment i runs from v[i] to v[(i+1) % size()].

#include <string>
#include <vector>

#include "wallbench/geometry/point.hpp"

namespace wallbench::geometry::detail {

struct Polyline {
  std::vector<Point2> v;       // vertices, counter-clockwise, no repeated closing point
  std::vector<Point2> dir;     // unit direction of segment i
  std::vector<Point2> normal;  // inward unit normal of segment i: dir rotated +90° (interior is on the left)
  std::vector<double> len;     // length of segment i
  std::vector<double> s;       // arc length at vertex i; s[size()] = perimeter
  double perimeter = 0.0;
  double area = 0.0;
  Point2 lo, hi;  // bounding box of the vertices

  int size() const { return static_cast<int>(v.size()); }
  int next(int i) const { return i + 1 == size() ? 0 : i + 1; }
  int prev(int i) const { return i == 0 ? size() - 1 : i - 1; }
  // Signed turning angle at vertex i in degrees (> 0 turning left = convex for a CCW curve).
  double turning_deg(int i) const;
  // Segment index and parameter t in [0, 1] of the point at arc length `arc` (taken modulo perimeter).
  void locate(double arc, int& segment, double& t) const;
  Point2 point_on(int segment, double t) const { return v[segment] + (v[next(segment)] - v[segment]) * t; }
};

// Validates and builds a polyline from points in any orientation: at least 3 finite points, no two
// consecutive points equal, non-zero area, not self-intersecting (CGAL::Polygon_2::is_simple).
// Clockwise input is reversed, unless keep_order (the points were derived from a CCW curve, e.g. an
// offset, and a clockwise result means the curve was turned inside out). Throws wallbench::InputError
// naming `where`.
Polyline make_polyline(std::vector<Point2> points, const std::string& where, bool keep_order = false);

Point2 normalized(Point2 a);  // a / |a| (a must be non-zero)

}  // namespace wallbench::geometry::detail
