#pragma once
// The dissertation's 2nP-catenary wall (§5.1.5–5.1.6, eqs. 5.6–5.15), analytic and CGAL-free.
//
// In the well's local frame (u = (x - center_x) / scale):
//     y(x) = bottom_y + scale * (cosh(beta * u^(2n)) - 1) / alpha          (eq. 5.6, bottom at y = 0)
// so dy/dx = f'(u) = (2 n beta / alpha) u^(2n-1) sinh(beta u^(2n))       (eq. 5.11 for n = 4).
// The same scale on x and y keeps the dissertation's shape (its examples use scale = 1).
// The well is closed at `truncation_height` above the bottom by a straight lid.

#include <cmath>
#include <limits>
#include <vector>

#include "wallbench/geometry/point.hpp"

namespace wallbench::geometry {

struct CatenaryWellShape {
  double alpha = 1.0;              // eq. 5.6 α (dimensionless)
  double beta = 1.0;               // eq. 5.6 β (dimensionless)
  int n = 36;                      // eq. 5.6 n (positive integer; 2n is the exponent)
  double scale = 1.0;              // m, horizontal (and vertical) scale of u
  double truncation_height = 1.0;  // m above the bottom where the lid closes the well
  double center_x = 0.0;           // m, axis of the well
  double bottom_y = 0.0;           // m, height of the bottom
  double rotation_deg = 0.0;       // the whole well rotated about (center_x, bottom_y)

  // Curve height above the bottom, in the well frame, as a function of local x (m).
  double height(double x_local) const {
    const double u = x_local / scale;
    return scale * (std::cosh(beta * std::pow(u, 2 * n)) - 1.0) / alpha;
  }
  // Slope dy/dx in the well frame (eq. 5.11 generalised to any n).
  double slope(double x_local) const {
    const double u = x_local / scale;
    const double u2n = std::pow(u, 2 * n);
    return (2.0 * n * beta / alpha) * std::pow(u, 2 * n - 1) * std::sinh(beta * u2n);
  }
  // Frenet frame (eqs. 5.14–5.15), in the well frame: tangent (1, s)/√(1+s²), inward normal (−s, 1)/√(1+s²).
  Point2 tangent_local(double x_local) const {
    const double s = slope(x_local);
    const double k = 1.0 / std::sqrt(1.0 + s * s);
    return {k, s * k};
  }
  Point2 normal_local(double x_local) const {
    const double s = slope(x_local);
    const double k = 1.0 / std::sqrt(1.0 + s * s);
    return {-s * k, k};
  }
  // Half-width of the well at the truncation height: the x_local > 0 where height = truncation_height.
  double half_width() const {
    // height(u) = H  <=>  u = (acosh(1 + α H / scale) / β)^(1/2n)
    const double u = std::pow(std::acosh(1.0 + alpha * truncation_height / scale) / beta, 1.0 / (2.0 * n));
    return u * scale;
  }
  // Local <-> world transforms (rotation about (center_x, bottom_y)).
  Point2 to_world(Point2 local) const {
    const double a = rotation_deg * M_PI / 180.0, c = std::cos(a), s = std::sin(a);
    return {center_x + c * local.x - s * local.y, bottom_y + s * local.x + c * local.y};
  }
  Point2 to_local(Point2 world) const {
    const double a = rotation_deg * M_PI / 180.0, c = std::cos(a), s = std::sin(a);
    const double dx = world.x - center_x, dy = world.y - bottom_y;
    return {c * dx + s * dy, -s * dx + c * dy};
  }
  Point2 rotate_to_world(Point2 v) const {
    const double a = rotation_deg * M_PI / 180.0, c = std::cos(a), s = std::sin(a);
    return {c * v.x - s * v.y, s * v.x + c * v.y};
  }
};

// The dissertation's arc-length refill recurrence (eq. 5.13):
//     ξ_{k+1} = ξ_k + Δ / √(1 + f'(ξ_k)²),   ξ_1 = the left end of the curve,
// returning the local x positions ξ_k from -half_width to +half_width (inclusive of both ends).
// `exact = false` is the published explicit recurrence. `exact = true` solves |P(ξ_{k+1}) − P(ξ_k)| = Δ
// (chord length Δ) by bisection, the variant that keeps every gap at Δ where f' grows fast (n = 36).
inline std::vector<double> arc_length_refill(const CatenaryWellShape& w, double delta, bool exact) {
  std::vector<double> xi;
  const double x_end = w.half_width();
  double x = -x_end;
  xi.push_back(x);
  auto chord = [&](double a, double b) { return std::hypot(b - a, w.height(b) - w.height(a)); };
  const std::size_t guard = static_cast<std::size_t>(4.0 * (2.0 * x_end + 2.0 * w.truncation_height) / delta) + 16;
  while (xi.size() < guard) {
    double next;
    if (!exact) {
      const double s = w.slope(x);
      next = x + delta / std::sqrt(1.0 + s * s);  // eq. 5.13
    } else {
      double lo = x, hi = x + delta;
      if (chord(x, hi) < delta) {
        next = hi;
      } else {
        for (int it = 0; it < 60; ++it) {
          const double mid = 0.5 * (lo + hi);
          (chord(x, mid) < delta ? lo : hi) = mid;
        }
        next = 0.5 * (lo + hi);
      }
    }
    if (next >= x_end) break;
    x = next;
    xi.push_back(x);
  }
  // Close at the right end. A remainder shorter than Δ/2 would put two points almost on top of each
  // other; moving the last point onto the end (the earlier closure) merged the remainder into the
  // previous gap, up to 1.5 Δ (docs/plugins/catenary_2np.md "Marker gaps"). Instead the last point is moved
  // so the final two chords are equal, each below the previous gap.
  if (xi.size() > 1 && chord(xi.back(), x_end) < 0.5 * delta) {
    const double a = xi[xi.size() - 2];
    double lo = a, hi = x_end;
    for (int it = 0; it < 60; ++it) {
      const double mid = 0.5 * (lo + hi);
      (chord(a, mid) < chord(mid, x_end) ? lo : hi) = mid;
    }
    xi.back() = 0.5 * (lo + hi);
  }
  xi.push_back(x_end);
  return xi;
}

}  // namespace wallbench::geometry
