#pragma once
// Fast queries on the polyline's segments: exact point classification and nearest segment.
//
// Small polylines (a box, a hand-written polygon) are answered directly: CGAL::Polygon_2::bounded_side
// and a loop over the segments. Long polylines (a refined catenary well has thousands of vertices and
// the queries run for every particle near the wall, every step) use a CGAL::AABB_tree of the segments,
// embedded in the z = 0 plane because CGAL 5.5's AABB tree is 3D only:
//   - nearest segment: AABB_tree::closest_point_and_primitive, O(log n);
//   - inside: a +x ray from the point; the tree returns only the segments the ray touches (exact
//     Epick do_intersect), and the crossing number is taken over those with exact 2D orientation
//     tests and the half-open rule, so the answer equals Polygon_2::bounded_side's.
#include <memory>

#include "polyline.hpp"

namespace wallbench::geometry::detail {

enum class Side { inside, boundary, outside };

class SegmentLocator {
 public:
  explicit SegmentLocator(const Polyline& polyline);
  ~SegmentLocator();
  SegmentLocator(const SegmentLocator&) = delete;
  SegmentLocator& operator=(const SegmentLocator&) = delete;

  Side classify(Point2 p) const;        // exact
  int nearest_segment(Point2 p) const;  // index of a segment at minimal distance

  // The O(n) reference answers (used for small polylines and by the tests' cross-checks).
  Side classify_brute_force(Point2 p) const;
  int nearest_segment_brute_force(Point2 p) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace wallbench::geometry::detail
