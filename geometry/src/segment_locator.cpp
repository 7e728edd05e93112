// See segment_locator.hpp for the why. All CGAL AABB machinery lives in this one file.
#include "segment_locator.hpp"

#include <limits>
#include <vector>

#include <CGAL/AABB_segment_primitive.h>
#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>

#include "cgal_types.hpp"

namespace wallbench::geometry::detail {

namespace {
using Segment3 = Kernel::Segment_3;
using Point3 = Kernel::Point_3;
using Ray3 = Kernel::Ray_3;
using SegIt = std::vector<Segment3>::const_iterator;
using Primitive = CGAL::AABB_segment_primitive<Kernel, SegIt>;
using Tree = CGAL::AABB_tree<CGAL::AABB_traits<Kernel, Primitive>>;

// Below this many segments the plain loops are as fast as the tree.
constexpr int kTreeThreshold = 32;

// Winding-number contribution of segment a→b for the ray from p towards +x (Sunday's half-open rule:
// an upward edge includes its lower end, a downward edge its upper end, so a ray through a vertex
// counts once). Sets on_boundary if p lies on the closed segment. All tests are exact predicates.
int winding_step(const CPoint& a, const CPoint& b, const CPoint& p, bool& on_boundary) {
  const auto o = CGAL::orientation(a, b, p);
  if (o == CGAL::COLLINEAR && CGAL::collinear_are_ordered_along_line(a, p, b)) {
    on_boundary = true;
    return 0;
  }
  if (a.y() <= p.y()) {
    if (b.y() > p.y() && o == CGAL::LEFT_TURN) return +1;  // upward, crossing right of p
  } else if (b.y() <= p.y() && o == CGAL::RIGHT_TURN) {
    return -1;  // downward, crossing right of p
  }
  return 0;
}
}  // namespace

struct SegmentLocator::Impl {
  std::vector<CPoint> pts;
  std::vector<CSegment> segs;
  CPolygon polygon;
  std::vector<Segment3> segs3;  // the tree keeps iterators into this vector: never resized after build
  std::unique_ptr<Tree> tree;
  CPoint lo, hi;
};

SegmentLocator::SegmentLocator(const Polyline& pl) : impl_(std::make_unique<Impl>()) {
  auto& d = *impl_;
  const int m = pl.size();
  for (const auto& p : pl.v) d.pts.push_back(to_cgal(p));
  d.polygon = CPolygon(d.pts.begin(), d.pts.end());
  for (int i = 0; i < m; ++i) d.segs.emplace_back(d.pts[i], d.pts[pl.next(i)]);
  d.lo = to_cgal(pl.lo);
  d.hi = to_cgal(pl.hi);
  if (m > kTreeThreshold) {
    d.segs3.reserve(m);
    for (int i = 0; i < m; ++i)
      d.segs3.emplace_back(Point3(pl.v[i].x, pl.v[i].y, 0.0), Point3(pl.v[pl.next(i)].x, pl.v[pl.next(i)].y, 0.0));
    d.tree = std::make_unique<Tree>(d.segs3.cbegin(), d.segs3.cend());
    // Build the tree and its distance-query search structure now: queries are then read-only and
    // safe to run from many threads (CGAL would otherwise build them lazily on the first query).
    d.tree->build();
    d.tree->accelerate_distance_queries();
  }
}

SegmentLocator::~SegmentLocator() = default;

Side SegmentLocator::classify_brute_force(Point2 p) const {
  switch (impl_->polygon.bounded_side(to_cgal(p))) {
    case CGAL::ON_BOUNDED_SIDE:
      return Side::inside;
    case CGAL::ON_BOUNDARY:
      return Side::boundary;
    default:
      return Side::outside;
  }
}

Side SegmentLocator::classify(Point2 p) const {
  const auto& d = *impl_;
  if (!d.tree) return classify_brute_force(p);
  const CPoint q = to_cgal(p);
  if (q.x() < d.lo.x() || q.x() > d.hi.x() || q.y() < d.lo.y() || q.y() > d.hi.y()) return Side::outside;
  // Every segment the half-open rule counts, and every segment holding p, touches the closed ray.
  std::vector<Tree::Primitive_id> hits;
  hits.reserve(8);
  d.tree->all_intersected_primitives(Ray3(Point3(p.x, p.y, 0.0), Kernel::Vector_3(1.0, 0.0, 0.0)), std::back_inserter(hits));
  int winding = 0;
  bool on_boundary = false;
  for (const auto& id : hits) {
    const auto& s = d.segs[static_cast<std::size_t>(id - d.segs3.cbegin())];
    winding += winding_step(s.source(), s.target(), q, on_boundary);
    if (on_boundary) return Side::boundary;
  }
  return winding != 0 ? Side::inside : Side::outside;
}

int SegmentLocator::nearest_segment_brute_force(Point2 p) const {
  const CPoint q = to_cgal(p);
  int best = 0;
  double best_d2 = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < impl_->segs.size(); ++i) {
    const double d2 = CGAL::to_double(CGAL::squared_distance(q, impl_->segs[i]));
    if (d2 < best_d2) best_d2 = d2, best = static_cast<int>(i);
  }
  return best;
}

int SegmentLocator::nearest_segment(Point2 p) const {
  const auto& d = *impl_;
  if (!d.tree) return nearest_segment_brute_force(p);
  const auto hit = d.tree->closest_point_and_primitive(Point3(p.x, p.y, 0.0));
  return static_cast<int>(hit.second - d.segs3.cbegin());
}

}  // namespace wallbench::geometry::detail
