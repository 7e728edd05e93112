// Queries of the container polyline: inside, signed distance, closest wall point, sampling, offset.
//
// Conventions of closest() (the WallPoint a plugin gets):
//   - distance: +|p − q| inside, −|p − q| outside, exactly 0 on the curve; the sign comes from the
//     exact classification, so it agrees with inside() even for points on the wall.
//   - normal: if q is inside a segment, that segment's inward normal. If q is a vertex (the point
//     sits in a vertex's normal cone: outside a convex corner or inside a reflex one), the normal is
//     the direction of the signed-distance gradient, sign·(p − q)/|p − q|: from an outside point
//     towards the corner, from a reflex corner towards an inside point. In both cases
//         q = p − distance · normal,
//     so pushing a particle back by its distance along the normal lands it on the wall, and the
//     normal varies continuously around a corner. Only when p is (numerically) on the vertex itself
//     is the inward bisector of the two segment normals used.
//   - tangent: the normal rotated by −90°, i.e. counter-clockwise along the curve.
//   - arc_length, segment: of q; a vertex belongs to the segment that starts there.
// Positions that are not finite or beyond 1e100 m (a blown-up particle) are outside; closest() then
// reports distance −∞ (NaN for a NaN position) at vertex 0. Without this guard CGAL's exact fallback
// would be handed an overflowed square and GMP would abort the process (SIGFPE).
#include "polyline_container.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "builders.hpp"
#include "offset_curve.hpp"
#include "wall_sampling.hpp"
#include "wallbench/errors.hpp"

namespace wallbench::geometry::detail {

PolylineContainer::PolylineContainer(Polyline polyline, std::string kind, nlohmann::json description,
                                     std::optional<CatenaryWellShape> shape)
    : pl_(std::move(polyline)),
      locator_(pl_),
      kind_(std::move(kind)),
      description_(std::move(description)),
      shape_(shape),
      tiny_(1e-12 * std::max((pl_.hi - pl_.lo).norm(), std::numeric_limits<double>::min())) {}

namespace {
// |coordinates| ≤ 1e100 keeps every square and product in the predicates finite. False for NaN and ±∞.
bool usable(Point2 p) { return std::abs(p.x) <= 1e100 && std::abs(p.y) <= 1e100; }
}  // namespace

bool PolylineContainer::inside(Point2 p) const { return usable(p) && locator_.classify(p) == Side::inside; }

double PolylineContainer::signed_distance(Point2 p) const { return closest(p).distance; }

WallPoint PolylineContainer::closest_on_segment(Point2 p, int seg, Side side) const {
  const Point2 a = pl_.v[seg], e = pl_.v[pl_.next(seg)] - a;
  double t = std::clamp((p - a).dot(e) / (pl_.len[seg] * pl_.len[seg]), 0.0, 1.0);
  if (t >= 1.0) seg = pl_.next(seg), t = 0.0;
  const Point2 q = t == 0.0 ? pl_.v[seg] : a + e * t;
  const double dist = (p - q).norm();

  Point2 n = pl_.normal[seg];
  if (t == 0.0) {
    if (dist > tiny_ && side != Side::boundary) {
      n = (p - q) * ((side == Side::inside ? 1.0 : -1.0) / dist);
    } else {
      const Point2 sum = pl_.normal[pl_.prev(seg)] + pl_.normal[seg];
      if (sum.norm() > 1e-9) n = normalized(sum);
    }
  }
  double arc = pl_.s[seg] + t * pl_.len[seg];
  if (arc >= pl_.perimeter) arc -= pl_.perimeter;
  const double distance = side == Side::inside ? dist : side == Side::outside ? -dist : 0.0;
  return {q, n, {n.y, -n.x}, distance, arc, seg};
}

WallPoint PolylineContainer::closest(Point2 p) const {
  if (!usable(p)) {
    const Point2 n = pl_.normal[0];
    const double d =
        std::isnan(p.x) || std::isnan(p.y) ? std::numeric_limits<double>::quiet_NaN() : -std::numeric_limits<double>::infinity();
    return {pl_.v[0], n, {n.y, -n.x}, d, 0.0, 0};
  }
  const Side side = locator_.classify(p);
  const int i = locator_.nearest_segment(p);
  // The tree may return either segment of a vertex tie; looking at both neighbours makes the answer
  // independent of that choice (and of the tree's rounding).
  WallPoint best = closest_on_segment(p, i, side);
  for (int j : {pl_.prev(i), pl_.next(i)}) {
    const WallPoint c = closest_on_segment(p, j, side);
    if (std::abs(c.distance) < std::abs(best.distance)) best = c;
  }
  return best;
}

std::vector<WallSample> PolylineContainer::sample_by_arc_length(double spacing, double corner_angle_deg) const {
  return detail::sample_by_arc_length(pl_, spacing, corner_angle_deg);
}

std::vector<WallSample> PolylineContainer::sample_by_equal_dx(double dx) const { return detail::sample_by_equal_dx(pl_, dx); }

std::shared_ptr<const Container> PolylineContainer::offset(double d) const {
  const std::string where = "Container::offset(" + std::to_string(d) + ") of a " + kind_;
  if (!std::isfinite(d)) throw InputError(where, "the offset distance is not finite", "pass a finite distance in metres");
  std::vector<Point2> moved = offset_vertices(pl_, d);
  Polyline pl = make_polyline(moved, where, true);  // rejects an inward offset that folds the curve over
  return std::make_shared<PolylineContainer>(std::move(pl), "polygon", polygon_description(moved, {0, 0}, 0.0));
}

std::vector<Corner> PolylineContainer::corners(double corner_angle_deg) const {
  // Counter-clockwise curve: a left turn by θ leaves 180° − θ between the walls on the inside.
  std::vector<Corner> out;
  for (int i : corner_vertices(pl_, corner_angle_deg)) out.push_back({pl_.v[i], 180.0 - pl_.turning_deg(i), i});
  return out;
}

double PolylineContainer::lowest_height(Point2 g) const {
  // Height along −ĝ; without gravity every height is 0 (the potential energy is zero anyway).
  const double gn = g.norm();
  if (!(gn > 0.0)) return 0.0;
  const Point2 up = g * (-1.0 / gn);
  double low = std::numeric_limits<double>::infinity();
  for (const auto& v : pl_.v) low = std::min(low, up.dot(v));
  return low;
}

}  // namespace wallbench::geometry::detail
