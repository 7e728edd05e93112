// The 2nP-catenary well (dissertation eq. 5.6) against the analytic curve.
//
// Tolerances come from geometry, not from printed output: for a polyline whose vertices lie on the
// convex curve, the curve between two vertices stays inside the triangle of the chord and the two end
// tangents, so its distance from the chord is at most (c/2)·tan(θ/2), c the chord and θ the tangent
// turning between the vertices (from the analytic slope, eq. 5.11). The maximum of that over the
// segments bounds the Hausdorff distance between polyline and curve, and so any difference of
// (unsigned) distances to them. Segment normals differ from the Frenet normal (eqs. 5.14–5.15) at any
// point of the segment by at most θ.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <thread>

#include "wallbench/geometry/container.hpp"

using wallbench::geometry::CatenaryWellShape;
using wallbench::geometry::Container;
using wallbench::geometry::ContainerPtr;
using wallbench::geometry::Point2;

namespace {

CatenaryWellShape well(int n, double rotation_deg = 0.0, Point2 at = {0.0, 0.0}) {
  CatenaryWellShape s;
  s.alpha = s.beta = 1.0;
  s.n = n;
  s.scale = 1.0;
  s.truncation_height = 1.0;
  s.center_x = at.x;
  s.bottom_y = at.y;
  s.rotation_deg = rotation_deg;
  return s;
}

double seg_dist(Point2 p, Point2 a, Point2 b) {
  const Point2 e = b - a;
  const double t = std::clamp((p - a).dot(e) / e.dot(e), 0.0, 1.0);
  return (p - (a + e * t)).norm();
}

// Distance from p to a closed polyline, by brute force.
double dist_closed(const std::vector<Point2>& v, Point2 p) {
  double d = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < v.size(); ++i) d = std::min(d, seg_dist(p, v[i], v[(i + 1) % v.size()]));
  return d;
}

double angle_between(Point2 a, Point2 b) { return std::abs(std::atan2(a.cross(b), a.dot(b))); }

// Bound on the distance between the chord [xa, xb] and the curve above it (see the file comment).
double chord_deviation(const CatenaryWellShape& s, double xa, double xb) {
  const double c = std::hypot(xb - xa, s.height(xb) - s.height(xa));
  const double th = std::abs(std::atan(s.slope(xb)) - std::atan(s.slope(xa)));
  return 0.5 * c * std::tan(0.5 * th);
}

// A reference polyline of the analytic curve (local frame), far finer than the container's, closed by
// the lid; with its own deviation bound.
struct Reference {
  std::vector<Point2> pts;
  double deviation = 0.0;
};
Reference fine_reference(const CatenaryWellShape& s, double chord) {
  Reference r;
  const double w = s.half_width();
  std::vector<double> xs{-w};
  std::vector<std::pair<double, double>> stack{{-w, w}};
  while (!stack.empty()) {
    auto [a, b] = stack.back();
    stack.pop_back();
    if (std::hypot(b - a, s.height(b) - s.height(a)) > chord) {
      stack.push_back({0.5 * (a + b), b});
      stack.push_back({a, 0.5 * (a + b)});
    } else {
      xs.push_back(b);
      r.deviation = std::max(r.deviation, chord_deviation(s, a, b));
    }
  }
  for (double x : xs) r.pts.push_back({x, s.height(x)});
  r.pts.back().y = r.pts.front().y = s.truncation_height;
  return r;  // the closing segment is the lid
}

// Container vertices in the well frame, and the indices of the curve part (all but the lid corners'
// shared segment, which is the one from (+w, H) to (−w, H)).
std::vector<Point2> local_vertices(const Container& c, const CatenaryWellShape& s) {
  std::vector<Point2> out;
  for (const auto& v : c.vertices()) out.push_back(s.to_local(v));
  return out;
}

// Hausdorff bound and maximal tangent turning over the container's curve segments.
void polyline_bounds(const Container& c, const CatenaryWellShape& s, double& deviation, double& max_turn) {
  const auto v = local_vertices(c, s);
  const double H = s.truncation_height;
  deviation = max_turn = 0.0;
  for (std::size_t i = 0; i < v.size(); ++i) {
    const Point2 a = v[i], b = v[(i + 1) % v.size()];
    if (std::abs(a.y - H) < 1e-9 && std::abs(b.y - H) < 1e-9) continue;  // the lid is exact
    deviation = std::max(deviation, chord_deviation(s, a.x, b.x));
    max_turn = std::max(max_turn, std::abs(std::atan(s.slope(b.x)) - std::atan(s.slope(a.x))));
  }
}

// Analytic inside test of the well (local frame).
bool analytic_inside(const CatenaryWellShape& s, Point2 l) {
  return std::abs(l.x) < s.half_width() && l.y > s.height(l.x) && l.y < s.truncation_height;
}

// x > 0 where the slope f' equals `slope` (f' grows monotonically on x > 0).
double x_of_slope(const CatenaryWellShape& s, double slope) {
  double lo = 0.0, hi = s.half_width();
  for (int it = 0; it < 200; ++it) (s.slope(0.5 * (lo + hi)) < slope ? lo : hi) = 0.5 * (lo + hi);
  return 0.5 * (lo + hi);
}

}  // namespace

// The dissertation's worked example (its §5.1.5): n = 4, α = β = 1, bottom at y = 0:
// f(−1.049) = cosh(1.049^8) − 1 = 1.28184.
TEST(GeometryCatenary, WorkedExampleOfTheDissertation) {
  CatenaryWellShape s = well(4);
  EXPECT_NEAR(s.height(-1.049), 1.28184, 5e-6);
  // Truncated at that height, the well's half-width is the example's left end, 1.049.
  s.truncation_height = 1.28184;
  EXPECT_NEAR(s.half_width(), 1.049, 5e-6);
  // Frenet normal at the bottom points straight up (into the well).
  EXPECT_NEAR(s.normal_local(0.0).y, 1.0, 1e-15);
}

TEST(GeometryCatenary, PolylineFollowsTheCurveWithFewThousandVertices) {
  for (int n : {1, 4, 36}) {
    const CatenaryWellShape s = well(n);
    const auto c = Container::catenary_well(s);
    const auto v = local_vertices(*c, s);
    double deviation, max_turn;
    polyline_bounds(*c, s, deviation, max_turn);
    double max_seg = 0.0;
    for (std::size_t i = 0; i < v.size(); ++i) {
      const Point2 a = v[i], b = v[(i + 1) % v.size()];
      if (a.y == 1.0 && b.y == 1.0) continue;  // lid
      max_seg = std::max(max_seg, (b - a).norm());
      if (a.y != 1.0) EXPECT_NEAR(a.y, s.height(a.x), 1e-15) << "vertex " << i << " off the curve";
    }
    std::printf(
        "[catenary n=%d] %zu vertices, max curve segment %.5f m, max turning %.5f rad, "
        "polyline-curve deviation <= %.2e m\n",
        n, v.size(), max_seg, max_turn, deviation);
    EXPECT_LE(v.size(), 4000u);
    EXPECT_LE(max_seg, s.scale / 500.0 * (1 + 1e-6));
    EXPECT_LE(deviation, s.scale / 2000.0);
    // Mirror symmetric about the axis, lid corners are the only sharp corners.
    for (const auto& p : v) {
      const bool mirrored = std::any_of(v.begin(), v.end(), [&](Point2 q) { return q.x == -p.x && q.y == p.y; });
      ASSERT_TRUE(mirrored) << p.x << "," << p.y;
    }
    const auto corners = c->corners();
    ASSERT_EQ(corners.size(), 2u);
    for (const auto& k : corners) {
      EXPECT_NEAR(std::abs(k.point.x), s.half_width(), 1e-15);
      EXPECT_EQ(k.point.y, 1.0);
    }
    // Area = 2 w H − ∫ f dx (Simpson, 20001 points); the polyline's area differs by ≤ perimeter·deviation.
    const double w = s.half_width();
    const int N = 20000;
    double integral = s.height(-w) + s.height(w);
    for (int k = 1; k < N; ++k) integral += (k % 2 ? 4 : 2) * s.height(-w + 2 * w * k / N);
    integral *= (2 * w / N) / 3;
    EXPECT_NEAR(c->area(), 2 * w * 1.0 - integral, c->perimeter() * deviation + 1e-9);
    EXPECT_EQ(c->kind(), "catenary_well");
    ASSERT_TRUE(c->catenary_shape().has_value());
    EXPECT_EQ(c->catenary_shape()->n, n);
    EXPECT_DOUBLE_EQ(c->lowest_height({0, -9.81}), 0.0);
  }
}

// Signed distance and normal near the flat bottom, in the tight bend and on the steep walls, for the
// upright and a 30°-rotated well, against the fine analytic reference.
TEST(GeometryCatenary, DistanceAndNormalMatchTheAnalyticCurve) {
  for (int n : {4, 36}) {
    for (double rot : {0.0, 30.0}) {
      const CatenaryWellShape s = well(n, rot, rot == 0.0 ? Point2{0, 0} : Point2{0.5, -0.2});
      const auto c = Container::catenary_well(s);
      const Reference ref = fine_reference(s, 2e-5);
      double dev, max_turn;
      polyline_bounds(*c, s, dev, max_turn);
      const double tol_d = dev + ref.deviation + 1e-12;
      // Points on the curve: bottom, bend (slope 1 and 10), steep wall (half height), both sides.
      CatenaryWellShape half = s;
      half.truncation_height = 0.5;
      const double x_wall = half.half_width();
      std::vector<double> xs = {0.0, 0.3, -0.5, x_of_slope(s, 1.0), -x_of_slope(s, 10.0), x_wall, -x_wall};
      int checked = 0;
      double worst_d = 0.0, worst_angle = 0.0;
      for (double x0 : xs) {
        for (double delta : {0.05, 0.01, 0.002, -0.0005, -0.002, -0.01}) {
          const Point2 l = Point2{x0, s.height(x0)} + s.normal_local(x0) * delta;
          const Point2 p = s.to_world(l);
          const double d_ref = (analytic_inside(s, l) ? 1.0 : -1.0) * dist_closed(ref.pts, l);
          const auto wp = c->closest(p);
          const std::string at =
              "n=" + std::to_string(n) + " rot=" + std::to_string(rot) + " x0=" + std::to_string(x0) + " delta=" + std::to_string(delta);
          EXPECT_NEAR(wp.distance, d_ref, tol_d) << at;
          EXPECT_NEAR(c->signed_distance(p), wp.distance, 0.0) << at;
          if (std::abs(d_ref) > tol_d) EXPECT_EQ(c->inside(p), d_ref > 0) << at;
          // p − d·n = q, and q is on the container curve.
          EXPECT_NEAR((p - wp.normal * wp.distance - wp.point).norm(), 0.0, 1e-12) << at;
          EXPECT_NEAR(std::hypot(wp.normal.x, wp.normal.y), 1.0, 1e-12) << at;
          EXPECT_NEAR(wp.tangent.x, wp.normal.y, 0.0);
          EXPECT_NEAR(wp.tangent.y, -wp.normal.x, 0.0);
          // Normal vs the Frenet normal (−s, 1)/√(1+s²) at the closest point (eqs. 5.14–5.15).
          const Point2 q = s.to_local(wp.point);
          const Point2 frenet = s.rotate_to_world(s.normal_local(q.x));
          EXPECT_LE(angle_between(wp.normal, frenet), max_turn + 1e-9) << at;
          worst_d = std::max(worst_d, std::abs(wp.distance - d_ref));
          worst_angle = std::max(worst_angle, angle_between(wp.normal, frenet));
          ++checked;
        }
      }
      EXPECT_EQ(checked, 42);
      std::printf(
          "[catenary n=%d rot=%g] max |d - d_ref| %.2e m (tolerance %.2e = polyline %.2e + reference %.2e); "
          "max normal error %.4f rad (tolerance %.4f)\n",
          n, rot, worst_d, tol_d, dev, ref.deviation, worst_angle, max_turn);
    }
  }
}

// The long polyline is classified through the AABB tree; it must stay exact on the wall.
TEST(GeometryCatenary, InsideIsExactOnTheLongPolyline) {
  const CatenaryWellShape s = well(36);
  const auto c = Container::catenary_well(s);
  for (const auto& v : c->vertices()) ASSERT_FALSE(c->inside(v)) << v.x << "," << v.y;
  const double tiny = std::numeric_limits<double>::denorm_min();
  for (double x = -0.5; x <= 0.5; x += 0.01) {
    // For n = 36, f(x) = cosh(x^72) − 1 is exactly 0.0 in double for |x| ≤ 0.5: the bottom is y = 0.
    ASSERT_EQ(s.height(x), 0.0);
    EXPECT_FALSE(c->inside({x, 0.0})) << x;
    EXPECT_TRUE(c->inside({x, tiny})) << x;
    EXPECT_FALSE(c->inside({x, -tiny})) << x;
    EXPECT_FALSE(c->inside({x, 1.0})) << x;                      // on the lid
    EXPECT_TRUE(c->inside({x, std::nextafter(1.0, 0.0)})) << x;  // just below it
    EXPECT_EQ(c->closest({x, 0.0}).distance, 0.0);
  }
  EXPECT_FALSE(c->inside({0.0, 2.0}));
  EXPECT_FALSE(c->inside({5.0, 0.5}));
  // Rays exactly through vertices: the +x ray from beside a wall vertex at the vertex's own height
  // passes through it (and, the well being mirror-symmetric, through its twin on the other wall).
  int tested = 0;
  for (const auto& v : c->vertices()) {
    if (v.y < 0.01 || v.y > 0.99) continue;
    const double in = v.x > 0 ? v.x - 1e-3 : v.x + 1e-3, out = v.x > 0 ? v.x + 1e-3 : v.x - 1e-3;
    ASSERT_TRUE(c->inside({in, v.y})) << v.x << "," << v.y;
    ASSERT_FALSE(c->inside({out, v.y})) << v.x << "," << v.y;
    ++tested;
  }
  EXPECT_GT(tested, 500);
}

// Timing-free sanity check: closest() through the AABB tree equals brute force over all segments.
TEST(GeometryCatenary, ClosestAgreesWithBruteForceAt1000RandomPoints) {
  const CatenaryWellShape s = well(36, 0.0, {0.3, 0.1});
  const auto c = Container::catenary_well(s);
  const auto& v = c->vertices();
  std::mt19937 rng(2024);
  const Point2 lo = c->lower_left() - Point2{0.2, 0.2}, hi = c->upper_right() + Point2{0.2, 0.2};
  std::uniform_real_distribution<double> ux(lo.x, hi.x), uy(lo.y, hi.y);
  int inside = 0;
  for (int k = 0; k < 1000; ++k) {
    const Point2 p{ux(rng), uy(rng)};
    double best = std::numeric_limits<double>::infinity();
    int winding = 0;  // plain crossing number, fine away from the wall
    for (std::size_t i = 0; i < v.size(); ++i) {
      const Point2 a = v[i], b = v[(i + 1) % v.size()];
      best = std::min(best, seg_dist(p, a, b));
      if ((a.y <= p.y) != (b.y <= p.y) && p.x < a.x + (p.y - a.y) * (b.x - a.x) / (b.y - a.y)) winding ^= 1;
    }
    const auto w = c->closest(p);
    ASSERT_NEAR(std::abs(w.distance), best, 1e-12) << p.x << "," << p.y;
    ASSERT_NEAR(seg_dist(w.point, v[w.segment], v[(w.segment + 1) % v.size()]), 0.0, 1e-12);
    if (best > 1e-9) {
      ASSERT_EQ(w.distance > 0, winding == 1) << p.x << "," << p.y;
      ASSERT_EQ(c->inside(p), winding == 1) << p.x << "," << p.y;
    }
    inside += winding;
  }
  EXPECT_GT(inside, 300);
}

// Queries are const and share no mutable state: concurrent callers get the serial answers.
TEST(GeometryCatenary, ConcurrentQueriesAgreeWithSerial) {
  const auto c = Container::catenary_well(well(36));
  std::vector<Point2> pts;
  for (int k = 0; k < 4000; ++k) pts.push_back({-1.1 + 2.2 * ((k * 37) % 1000) / 1000.0, -0.1 + 1.2 * ((k * 91) % 1000) / 1000.0});
  std::vector<double> serial(pts.size()), parallel(pts.size());
  for (std::size_t i = 0; i < pts.size(); ++i) serial[i] = c->closest(pts[i]).distance;
  std::vector<std::thread> threads;
  for (int t = 0; t < 4; ++t)
    threads.emplace_back([&, t] {
      for (std::size_t i = t; i < pts.size(); i += 4) parallel[i] = c->closest(pts[i]).distance;
    });
  for (auto& th : threads) th.join();
  EXPECT_EQ(serial, parallel);
}

TEST(GeometryCatenary, OffsetMovesTheCurveOutwardByD) {
  const CatenaryWellShape s = well(4);
  const auto c = Container::catenary_well(s);
  const double d = 0.01;
  const auto out = c->offset(d);
  EXPECT_EQ(out->kind(), "polygon");
  EXPECT_FALSE(out->catenary_shape().has_value());
  const auto corners = c->corners();
  for (const auto& v : out->vertices()) {
    // Every offset vertex is at distance d outside the well, except the two mitred lid corners,
    // which are at d·√2·(1/cos) from their corner — there the distance is to the corner.
    const double sd = c->signed_distance(v);
    EXPECT_LE(sd, -d * (1 - 1e-9));
    EXPECT_GE(sd, -d * 1.5);
  }
  EXPECT_GT(out->area(), c->area() + d * c->perimeter() * 0.99);
}
