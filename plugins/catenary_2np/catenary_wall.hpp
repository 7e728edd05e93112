#pragma once
// The analytic 2nP wall of the catenary_2np plugin: closest point on the curve (eq. 5.6) and the
// lid, the Frenet normal there (eqs. 5.14–5.15), wall-marker placement by the arc-length refill
// (eq. 5.13), the fit of a 2nP well to a container that is not one, and Monaghan's (2005) normal
// profile F(q). Header-only and free of the plugin API so that the unit tests can call it directly.
//
// Frames: everything is solved in the well's local frame (CatenaryWellShape::to_local), where the
// curve is y = f(x) = scale (cosh(β u^2n) − 1)/α, u = x/scale, for |x| ≤ w (w = half_width()), and the
// lid is the segment y = H (truncation_height), |x| ≤ w. The inside of the well is
//     |x| < w  and  f(x) < y < H.
#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "wallbench/plugins/common/monaghan_2005_profile.hpp"
#include "wallbench/geometry/catenary_curve.hpp"
#include "wallbench/geometry/point.hpp"

namespace wallbench::plugins::catenary {

using geometry::CatenaryWellShape;
using geometry::Point2;

// Second derivative f''(x) of eq. 5.6 in the well frame (derivative of eq. 5.11 generalised):
//     f'' = (2nβ/(α scale)) [ (2n−1) u^(2n−2) sinh(β u^2n) + 2nβ u^(4n−2) cosh(β u^2n) ].
inline double curvature_term(const CatenaryWellShape& w, double x) {
  const double u = x / w.scale;
  const int n = w.n;
  const double u2n = std::pow(u, 2 * n);
  const double a = (2 * n - 1) * std::pow(u, 2 * n - 2) * std::sinh(w.beta * u2n);
  const double b = 2.0 * n * w.beta * std::pow(u, 4 * n - 2) * std::cosh(w.beta * u2n);
  return (2.0 * n * w.beta / (w.alpha * w.scale)) * (a + b);
}

// Which part of the closed wall a closest point lies on.
enum class Part { curve, lid };

struct Nearest {
  Point2 point;     // closest wall point, local frame
  Point2 normal;    // inward unit normal there, local frame (Frenet normal on the curve, (0,−1) on the lid)
  double distance;  // signed: > 0 strictly inside the well, ≤ 0 on or outside the wall
  Part part;
  bool inside;     // analytic strict inside test
  int iterations;  // Newton/bisection iterations of the curve projection
};

// Strict analytic inside test (a point ON the wall is outside, as the core counts it).
inline bool inside_local(const CatenaryWellShape& w, Point2 p, double half_width) {
  return std::abs(p.x) < half_width && p.y < w.truncation_height && p.y > w.height(p.x);
}

// Closest point of the curve y = f(x), |x| ≤ w, to p (local frame), refining the initial guess x0
// (from the container's polyline, whose vertices lie on the curve). The stationarity condition of
// ½|c(x) − p|² with c(x) = (x, f(x)) is
//     φ(x) = (x − p.x) + f'(x) (f(x) − p.y) = 0,   φ'(x) = 1 + f'² + f'' (f − p.y),
// solved by Newton's method safeguarded by bisection on a bracket [lo, hi] with φ(lo) ≤ 0 ≤ φ(hi)
// grown geometrically around x0 (Numerical Recipes' rtsafe). If φ does not change sign before the
// bracket reaches an end of the curve, the minimum is that end (x = ±w, the lid corner).
inline double project_on_curve(const CatenaryWellShape& w, Point2 p, double x0, double half_width, int* iterations = nullptr) {
  auto phi = [&](double x) { return (x - p.x) + w.slope(x) * (w.height(x) - p.y); };
  x0 = std::clamp(x0, -half_width, half_width);
  // Initial bracket: 1e-4 scale of arc length around x0 (the polyline is within ~1e-6 scale of the curve).
  const double s0 = w.slope(x0);
  double eps = 1e-4 * w.scale / std::sqrt(1.0 + s0 * s0);
  double lo = x0, hi = x0, flo = phi(lo), fhi = flo;
  int it = 0;
  if (flo == 0.0) {
    if (iterations) *iterations = 0;
    return x0;
  }
  // Grow the bracket on the side the sign says the root lies.
  while (!(flo <= 0.0 && fhi >= 0.0) && it < 200) {
    ++it;
    if (flo > 0.0) {  // root to the left of lo
      hi = lo;
      fhi = flo;
      if (lo <= -half_width) break;
      lo = std::max(-half_width, lo - eps);
      flo = phi(lo);
    } else {  // fhi < 0: root to the right of hi
      lo = hi;
      flo = fhi;
      if (hi >= half_width) break;
      hi = std::min(half_width, hi + eps);
      fhi = phi(hi);
    }
    eps *= 2.0;
  }
  if (flo > 0.0) {
    if (iterations) *iterations = it;
    return -half_width;
  }  // the minimum is the left end
  if (fhi < 0.0) {
    if (iterations) *iterations = it;
    return half_width;
  }  // the right end
  // rtsafe: Newton inside the bracket, bisection when Newton leaves it or converges slowly.
  double x = (std::abs(flo) < std::abs(fhi)) ? lo : hi;
  if (x0 > lo && x0 < hi) x = x0;
  double dx_old = hi - lo, dx = dx_old;
  for (int k = 0; k < 100; ++k, ++it) {
    const double s = w.slope(x), f = w.height(x);
    const double fx = (x - p.x) + s * (f - p.y);
    const double dfx = 1.0 + s * s + curvature_term(w, x) * (f - p.y);
    if (fx == 0.0) break;
    if (fx < 0.0)
      lo = x;
    else
      hi = x;
    const bool newton_ok = dfx > 0.0 && ((x - hi) * dfx - fx) * ((x - lo) * dfx - fx) < 0.0 && std::abs(2.0 * fx) <= std::abs(dx_old * dfx);
    dx_old = dx;
    if (newton_ok) {
      dx = fx / dfx;
      x -= dx;
    } else {
      dx = 0.5 * (hi - lo);
      x = lo + dx;
    }
    // Converged when the step along the curve is at round-off of the scale.
    if (std::abs(dx) * std::sqrt(1.0 + s * s) < 4.0 * std::numeric_limits<double>::epsilon() * w.scale) break;
    if (hi - lo <= 2.0 * std::numeric_limits<double>::epsilon() * std::max(std::abs(x), w.scale)) break;
  }
  if (iterations) *iterations = it;
  return x;
}

// The nearest point of the closed wall (curve + lid) to p (local frame), with x0_guess the local x
// of an approximate closest point on the curve. Signed distance > 0 inside.
inline Nearest nearest_local(const CatenaryWellShape& w, Point2 p, double x0_guess, double half_width) {
  const double H = w.truncation_height;
  const bool in = inside_local(w, p, half_width);
  int it = 0;
  double xc = project_on_curve(w, p, x0_guess, half_width, &it);
  // The projection finds the local minimum nearest the guess. When the polyline's closest point is
  // on the lid (p near the lid) its x is a poor guess for the curve, so when the lid looks nearer the
  // curve point at p's height on p's side (eq. 5.6 inverted) is tried as well and the nearer kept.
  const Point2 l{std::clamp(p.x, -half_width, half_width), H};
  const double dl = (p - l).norm();
  if (p.y > 0.0 && dl < std::hypot(p.x - xc, p.y - w.height(xc))) {
    const double u = std::pow(std::acosh(1.0 + w.alpha * std::min(p.y, H) / w.scale) / w.beta, 1.0 / (2.0 * w.n));
    const double xh = std::copysign(std::min(u * w.scale, half_width), p.x);
    if (std::abs(xh - xc) > 1e-12 * w.scale) {
      int it2 = 0;
      const double x2 = project_on_curve(w, p, xh, half_width, &it2);
      it += it2;
      if (std::hypot(p.x - x2, p.y - w.height(x2)) < std::hypot(p.x - xc, p.y - w.height(xc))) xc = x2;
    }
  }
  const Point2 c{xc, w.height(xc)};
  const Point2 nc = w.normal_local(xc);  // eq. 5.15 (inward: up at the bottom)
  const double dc = (p - c).norm();      // the lid (y = H, |x| ≤ w, inward normal (0, −1)) is at dl
  Nearest r;
  r.inside = in;
  r.iterations = it;
  if (dc <= dl) {
    r.point = c;
    r.normal = nc;
    r.part = Part::curve;
    r.distance = in ? dc : -dc;
  } else {
    r.point = l;
    r.normal = {0.0, -1.0};
    r.part = Part::lid;
    r.distance = in ? dl : -dl;
  }
  return r;
}

// Marker placement along the curve (local x), Δ = arc-length target (m).
//   "published": eq. 5.13 marched from ξ_1 = −w to +w as printed (geometry::arc_length_refill, exact = false).
//   "mirrored":  eq. 5.13 marched from ξ_1 = −w to the axis, mirrored onto the right half. On the left
//                half |f'| decreases along the march, so the explicit step uses the steepest slope of
//                its interval and every chord ≤ arc ≤ Δ; the right half is the well's mirror image.
//   "exact":     chord length exactly Δ by bisection (geometry::arc_length_refill, exact = true).
inline std::vector<double> refill(const CatenaryWellShape& w, double delta, const std::string& variant) {
  if (variant == "published") return geometry::arc_length_refill(w, delta, false);
  if (variant == "exact") return geometry::arc_length_refill(w, delta, true);
  const double xe = w.half_width();
  std::vector<double> left{-xe};
  double x = -xe;
  const std::size_t guard = static_cast<std::size_t>(4.0 * (2.0 * xe + 2.0 * w.truncation_height) / delta) + 16;
  while (left.size() < guard) {
    const double s = w.slope(x);
    const double next = x + delta / std::sqrt(1.0 + s * s);  // eq. 5.13
    if (next >= 0.0) break;
    x = next;
    left.push_back(x);
  }
  std::vector<double> xi = left;
  // The joint at the axis: the gap to the mirror point is 2|ξ_K| ≤ 2Δ; put a point on the axis when
  // that gap would exceed Δ (then both halves of it are ≤ Δ).
  if (-2.0 * left.back() > delta) xi.push_back(0.0);
  for (auto it = left.rbegin(); it != left.rend(); ++it) xi.push_back(-*it);
  return xi;
}

// Largest Euclidean gap between consecutive markers on the curve (local x list).
inline double max_gap(const CatenaryWellShape& w, const std::vector<double>& xi) {
  double g = 0.0;
  for (std::size_t k = 1; k < xi.size(); ++k) g = std::max(g, std::hypot(xi[k] - xi[k - 1], w.height(xi[k]) - w.height(xi[k - 1])));
  return g;
}

// ---- Fitting a 2nP well to a container that is not one -------------------------------------------
// The well's frame is a rotation angle a (local +y in world = (−sin a, cos a)); in it the container's
// hull has a bounding rectangle, and the fitted well has the rectangle's width at its lid and the
// rectangle's depth:
//     half_width(scale) = scale (acosh(1 + α D/scale)/β)^(1/2n) = W/2,   truncation_height = D
// (eq. 5.6 inverted at y = D), solved for scale by bisection (half_width grows monotonically with scale).

// Convex hull (Andrew's monotone chain), counter-clockwise.
inline std::vector<Point2> convex_hull(const std::vector<Point2>& vertices) {
  std::vector<Point2> pts = vertices;
  std::sort(pts.begin(), pts.end(), [](Point2 a, Point2 b) { return a.x < b.x || (a.x == b.x && a.y < b.y); });
  if (pts.size() < 3) return pts;
  std::vector<Point2> hull(2 * pts.size() + 1);
  std::size_t k = 0;
  for (std::size_t i = 0; i < pts.size(); ++i) {
    while (k >= 2 && (hull[k - 1] - hull[k - 2]).cross(pts[i] - hull[k - 2]) <= 0) --k;
    hull[k++] = pts[i];
  }
  for (std::size_t i = pts.size() - 1, t = k + 1; i > 0; --i) {
    while (k >= t && (hull[k - 1] - hull[k - 2]).cross(pts[i - 1] - hull[k - 2]) <= 0) --k;
    hull[k++] = pts[i - 1];
  }
  hull.resize(k > 1 ? k - 1 : k);
  return hull;
}

// The frame angle whose local +y is −g (the dissertation's well: its axis along gravity).
inline double gravity_frame_angle(Point2 gravity) {
  if (gravity.norm() == 0.0) return 0.0;
  const Point2 up{-gravity.x / gravity.norm(), -gravity.y / gravity.norm()};
  return std::atan2(-up.x, up.y);  // (−sin a, cos a) = up
}

// Is the closed polygon its own mirror image about an axis along `up` (through its bounding-box
// middle in the frame of `up`)? Every vertex's mirror image must lie on the polygon within tol.
inline bool mirror_symmetric_along(const std::vector<Point2>& poly, double angle, double tol) {
  if (poly.size() < 3) return false;
  const double c = std::cos(angle), s = std::sin(angle);
  auto local = [&](Point2 p) { return Point2{c * p.x + s * p.y, -s * p.x + c * p.y}; };
  std::vector<Point2> l;
  double x0 = 1e300, x1 = -1e300;
  for (const auto& p : poly) {
    l.push_back(local(p));
    x0 = std::min(x0, l.back().x);
    x1 = std::max(x1, l.back().x);
  }
  const double axis = 0.5 * (x0 + x1);
  auto dist_to_poly = [&](Point2 q) {
    double best = 1e300;
    for (std::size_t i = 0; i < l.size(); ++i) {
      const Point2 a = l[i], b = l[(i + 1) % l.size()], ab = b - a;
      const double t = ab.dot(ab) > 0 ? std::clamp((q - a).dot(ab) / ab.dot(ab), 0.0, 1.0) : 0.0;
      best = std::min(best, (q - (a + ab * t)).norm());
    }
    return best;
  };
  for (const auto& p : l)
    if (dist_to_poly({2.0 * axis - p.x, p.y}) > tol) return false;
  return true;
}

// The angle of the container hull's minimum-area bounding rectangle (one side is collinear with a
// hull edge; Freeman & Shapira 1975), of its four orientations the one whose local +y is closest to −g.
inline double min_area_rectangle_angle(const std::vector<Point2>& hull, Point2 gravity) {
  double best_area = std::numeric_limits<double>::infinity(), best_angle = 0.0;
  for (std::size_t i = 0; i < hull.size(); ++i) {
    const Point2 e = hull[(i + 1) % hull.size()] - hull[i];
    if (e.norm() == 0.0) continue;
    const double a = std::atan2(e.y, e.x);
    const double c = std::cos(a), s = std::sin(a);
    double x0 = 1e300, x1 = -1e300, y0 = 1e300, y1 = -1e300;
    for (const auto& p : hull) {
      const double lx = c * p.x + s * p.y, ly = -s * p.x + c * p.y;
      x0 = std::min(x0, lx);
      x1 = std::max(x1, lx);
      y0 = std::min(y0, ly);
      y1 = std::max(y1, ly);
    }
    const double area = (x1 - x0) * (y1 - y0);
    if (area < best_area * (1.0 - 1e-12)) {
      best_area = area;
      best_angle = a;
    }
  }
  const double gm = std::max(gravity.norm(), 1e-300);
  const Point2 up = gravity.norm() > 0 ? Point2{-gravity.x / gm, -gravity.y / gm} : Point2{0.0, 1.0};
  double angle = best_angle, best_dot = -2.0;
  for (int q = 0; q < 4; ++q) {
    const double a = best_angle + q * M_PI / 2.0;
    const double d = Point2{-std::sin(a), std::cos(a)}.dot(up);  // world direction of local +y
    if (d > best_dot + 1e-12) {
      best_dot = d;
      angle = a;
    }
  }
  return std::remainder(angle, 2.0 * M_PI);  // into [−π, π]
}

// The well of the hull's bounding rectangle in the frame `angle` (the eq. 5.6 inversion above).
inline CatenaryWellShape fit_well_in_frame(const std::vector<Point2>& hull, double angle, double alpha, double beta, int n) {
  const double c = std::cos(angle), s = std::sin(angle);
  double x0 = 1e300, x1 = -1e300, y0 = 1e300, y1 = -1e300;
  for (const auto& p : hull) {
    const double lx = c * p.x + s * p.y, ly = -s * p.x + c * p.y;
    x0 = std::min(x0, lx);
    x1 = std::max(x1, lx);
    y0 = std::min(y0, ly);
    y1 = std::max(y1, ly);
  }
  CatenaryWellShape shape;
  shape.alpha = alpha;
  shape.beta = beta;
  shape.n = n;
  shape.rotation_deg = angle * 180.0 / M_PI;
  // Anchor (bottom centre) in world coordinates: rotate (mid x, min y) back.
  const double mx = 0.5 * (x0 + x1);
  shape.center_x = c * mx - s * y0;
  shape.bottom_y = s * mx + c * y0;
  shape.truncation_height = y1 - y0;
  const double half = 0.5 * (x1 - x0);
  double lo = std::log(half * 1e-6), hi = std::log(half * 1e6);
  for (int it = 0; it < 200; ++it) {
    const double mid = 0.5 * (lo + hi);
    shape.scale = std::exp(mid);
    (shape.half_width() < half ? lo : hi) = mid;
  }
  shape.scale = std::exp(0.5 * (lo + hi));
  return shape;
}

// The frame of the fitted well. A container that is its own mirror image about a vertical axis
// (under gravity) gets the unrotated well (axis along −g), whatever its minimum-area rectangle does
// (for a 96-gon circle that rectangle is turned by half a facet, 1.875°; for a V it may lie along a
// flank). Otherwise the minimum-area bounding rectangle's frame (a rotated box is fitted in its
// own frame). `symmetric` reports which case it was.
inline double fit_frame_angle(const std::vector<Point2>& vertices, Point2 gravity, bool* symmetric = nullptr) {
  const auto hull = convex_hull(vertices);
  const double ag = gravity_frame_angle(gravity);
  double ext = 0.0;
  for (const auto& p : hull)
    for (const auto& q : hull) ext = std::max(ext, (p - q).norm());
  const bool sym = mirror_symmetric_along(vertices, ag, 1e-9 * std::max(ext, 1e-300));
  if (symmetric) *symmetric = sym;
  return sym ? ag : min_area_rectangle_angle(hull, gravity);
}

// Fits a 2nP well of given α, β, n to a container (frame: fit_frame_angle).
inline CatenaryWellShape fit_well(const std::vector<Point2>& vertices, Point2 gravity, double alpha, double beta, int n) {
  return fit_well_in_frame(convex_hull(vertices), fit_frame_angle(vertices, gravity), alpha, beta, n);
}

}  // namespace wallbench::plugins::catenary
