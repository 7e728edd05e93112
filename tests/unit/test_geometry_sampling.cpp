// Wall sampling: equal arc length (what SPH walls need) vs equal Δx (the dissertation's fig. 20), and
// the header-only arc-length refill of eq. 5.13 (published explicit recurrence and the exact variant).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "wallbench/geometry/catenary_curve.hpp"
#include "wallbench/geometry/container.hpp"

using wallbench::geometry::arc_length_refill;
using wallbench::geometry::CatenaryWellShape;
using wallbench::geometry::Container;
using wallbench::geometry::Point2;
using wallbench::geometry::WallSample;

namespace {

constexpr double kDelta = 0.02;  // the wall spacing Δ used throughout (m)

CatenaryWellShape well(int n) {
  CatenaryWellShape s;
  s.n = n;
  s.alpha = s.beta = s.scale = s.truncation_height = 1.0;
  return s;
}

// Largest straight-line gap between consecutive samples of the closed curve, and where it starts.
double max_gap(const std::vector<WallSample>& v, std::size_t* where = nullptr) {
  double g = 0.0;
  for (std::size_t i = 0; i < v.size(); ++i) {
    const double d = (v[(i + 1) % v.size()].point - v[i].point).norm();
    if (d > g) {
      g = d;
      if (where) *where = i;
    }
  }
  return g;
}

double angle_between(Point2 a, Point2 b) { return std::abs(std::atan2(a.cross(b), a.dot(b))); }

void report(const std::string& key, double gap_over_delta) {
  ::testing::Test::RecordProperty(key, std::to_string(gap_over_delta));
  std::printf("[sampling] %-40s max gap = %.4f Δ\n", key.c_str(), gap_over_delta);
}

}  // namespace

TEST(GeometrySampling, BoxArcLengthSamplesHitCornersWithEqualSpacing) {
  const auto box = Container::box(2.0, 1.0);
  auto s = box->sample_by_arc_length(0.1);
  ASSERT_EQ(s.size(), 60u);  // 20 + 10 + 20 + 10 arcs of exactly 0.1
  EXPECT_EQ(s.front().arc_length, 0.0);
  EXPECT_LT(s.back().arc_length, box->perimeter());
  for (std::size_t i = 0; i < s.size(); ++i) {
    EXPECT_NEAR(s[i].spacing_next, 0.1, 1e-12);
    EXPECT_NEAR(s[i].spacing_prev, 0.1, 1e-12);
    EXPECT_NEAR(s[i].tangent.x, s[i].normal.y, 0.0);
    EXPECT_NEAR(s[i].tangent.y, -s[i].normal.x, 0.0);
    EXPECT_NEAR(box->signed_distance(s[i].point), 0.0, 0.0);
  }
  // Corners are samples, with the bisector normal; wall samples have the wall normal.
  EXPECT_NEAR(s[0].normal.x, M_SQRT1_2, 1e-15);
  EXPECT_NEAR(s[0].normal.y, M_SQRT1_2, 1e-15);
  EXPECT_NEAR(s[20].point.x, 2.0, 1e-15);
  EXPECT_NEAR(s[20].point.y, 0.0, 1e-15);
  EXPECT_NEAR(s[5].normal.y, 1.0, 1e-15);
  EXPECT_NEAR(s[25].normal.x, -1.0, 1e-15);

  // Δ not dividing the sides: ceil(L/Δ) equal arcs per side, each ≤ Δ.
  s = box->sample_by_arc_length(0.3);
  ASSERT_EQ(s.size(), 2u * (7 + 4));
  for (const auto& w : s) EXPECT_LE(w.spacing_next, 0.3);
  EXPECT_LE(max_gap(s), 0.3);

  // A 30° corner threshold above 90° turns: no corners, one closed piece, still no gap above Δ.
  s = box->sample_by_arc_length(0.3, 95.0);
  EXPECT_EQ(s.size(), 20u);  // ceil(6/0.3)
  EXPECT_LE(max_gap(s), 0.3 * (1 + 1e-12));
}

// The physical point of the refill: equal arc length closes the gaps that equal Δx leaves on steep walls.
TEST(GeometrySampling, CatenaryArcLengthGapsStayBelowDeltaWhileEqualDxOpensHoles) {
  for (int n : {4, 36}) {
    const CatenaryWellShape shape = well(n);
    const auto c = Container::catenary_well(shape);
    const auto s = c->sample_by_arc_length(kDelta);
    const double g = max_gap(s);
    report("arc_length_sampling_n" + std::to_string(n), g / kDelta);
    EXPECT_LE(g, 1.05 * kDelta);
    for (const auto& w : s) EXPECT_LE(w.spacing_next, kDelta * (1 + 1e-9));
    // The two lid corners are samples.
    int corners = 0;
    for (const auto& w : s) corners += std::abs(std::abs(w.point.x) - shape.half_width()) < 1e-15 && w.point.y == 1.0;
    EXPECT_EQ(corners, 2);
    // Interpolated normals on the curve follow the Frenet normal (−s, 1)/√(1+s²) (eqs. 5.14–5.15)
    // within the polyline's tangent turning per segment (≤ 0.005 rad by construction).
    double worst = 0.0;
    for (const auto& w : s) {
      if (w.point.y > 1.0 - 1e-9) continue;  // lid and corners
      worst = std::max(worst, angle_between(w.normal, shape.normal_local(w.point.x)));
    }
    EXPECT_LE(worst, 0.005);
    std::printf("[sampling] n=%d: %zu arc-length samples, max normal error %.2e rad\n", n, s.size(), worst);

    // Equal Δx on the same curve.
    const auto e = c->sample_by_equal_dx(kDelta);
    std::size_t at = 0;
    const double ge = max_gap(e, &at);
    report("equal_dx_sampling_n" + std::to_string(n), ge / kDelta);
    if (n == 36) {
      // For n = 36 the wall rises ~1 m within |x| ∈ [0.96, 1.004]: two x-columns apart, the wall
      // points are far more than Δ apart (the holes of its fig. 20).
      EXPECT_GT(ge, 3 * kDelta);
      const Point2 a = e[at].point, b = e[(at + 1) % e.size()].point;
      EXPECT_GT(std::min(std::abs(a.x), std::abs(b.x)), 0.9) << "the largest hole is on a steep wall";
      EXPECT_LT(std::min(a.y, b.y), 0.9) << "…below the lid";
    }
  }
}

// The header's refill ξ_{k+1} = ξ_k + Δ/√(1 + f'(ξ_k)²) (eq. 5.13) and its exact variant.
TEST(GeometrySampling, ArcLengthRefillPublishedAndExact) {
  for (int n : {4, 36}) {
    const CatenaryWellShape w = well(n);
    auto P = [&](double x) { return Point2{x, w.height(x)}; };
    for (bool exact : {false, true}) {
      const auto xi = arc_length_refill(w, kDelta, exact);
      ASSERT_GE(xi.size(), 3u);
      EXPECT_DOUBLE_EQ(xi.front(), -w.half_width());
      EXPECT_DOUBLE_EQ(xi.back(), w.half_width());
      double g = 0.0, x_at = 0.0;
      for (std::size_t k = 0; k + 1 < xi.size(); ++k) {
        ASSERT_LT(xi[k], xi[k + 1]);
        const double gap = (P(xi[k + 1]) - P(xi[k])).norm();
        if (gap > g) g = gap, x_at = xi[k];
        if (exact) continue;
        // Why the explicit recurrence overshoots: its step uses the slope at the START of the step.
        // The arc over [ξ_k, ξ_k+1] is ≤ δx·max√(1+f'²) over the step, and |f'| is largest at an end,
        // so gap ≤ Δ·max(1, √(1+f'(ξ_k+1)²)/√(1+f'(ξ_k)²)): ≤ Δ where |f'| falls (left branch), more
        // where it grows (right branch). The final gap may instead equal the one before it (the
        // closure balances the last two).
        const double ratio = std::sqrt(1 + std::pow(w.slope(xi[k + 1]), 2)) / std::sqrt(1 + std::pow(w.slope(xi[k]), 2));
        const bool last = k + 2 == xi.size();
        const double prev = k > 0 ? (P(xi[k]) - P(xi[k - 1])).norm() : 0.0;
        EXPECT_LE(gap, std::max(kDelta * std::max(1.0, ratio), last ? prev : 0.0) * (1 + 1e-9))
            << "n=" << n << " k=" << k << " x=" << xi[k];
        if (xi[k + 1] <= 0.0) EXPECT_LE(gap, kDelta * (1 + 1e-9)) << "left branch, x=" << xi[k];
      }
      report(std::string(exact ? "refill_exact" : "refill_published") + "_n" + std::to_string(n), g / kDelta);
      if (exact) {
        EXPECT_LE(g, 1.05 * kDelta) << "n=" << n;
      } else if (g > 1.05 * kDelta) {
        EXPECT_GT(x_at, 0.0) << "the published recurrence overshoots only where |f'| grows (x > 0)";
        std::printf("[sampling] n=%d published recurrence: largest gap starts at x = %.4f (f' = %.2f)\n", n, x_at, w.slope(x_at));
      }
    }
  }
}

// A long straight wall keeps its own normal up to one spacing from a vertex that turns by less than
// the corner angle (here the 22.5° kink where a 45° wedge's arm meets its vertical wall): the
// normal of the arm (−cos 22.5°, sin 22.5°) exactly, to round-off, beyond that; the blend towards
// the kink's bisector is confined to the last spacing before it.
TEST(GeometrySampling, StraightWallKeepsItsNormalAwayFromAGentleKink) {
  const double half = 22.5 * M_PI / 180.0, yj = 0.5 / std::tan(half), spacing = 0.01;
  const auto V = Container::polygon({{0, 0}, {0.5, yj}, {0.5, yj + 0.8}, {-0.5, yj + 0.8}, {-0.5, yj}});
  const Point2 arm_normal{-std::cos(half), std::sin(half)};  // inward normal of the right arm
  const Point2 kink{0.5, yj};
  int on_arm = 0, blended = 0;
  for (const WallSample& s : V->sample_by_arc_length(spacing)) {
    // Samples on the right arm: x = y tan 22.5°, 0 < y < y_j.
    if (!(s.point.y > 1e-9 && s.point.y < yj - 1e-9 && std::abs(s.point.x - s.point.y * std::tan(half)) < 1e-9)) continue;
    const double to_kink = std::hypot(s.point.x - kink.x, s.point.y - kink.y);
    const double err = std::hypot(s.normal.x - arm_normal.x, s.normal.y - arm_normal.y);
    if (to_kink >= spacing) {
      ++on_arm;
      EXPECT_LT(err, 1e-12) << "at y = " << s.point.y;
    } else {
      ++blended;
      EXPECT_LT(err, 22.5 * M_PI / 180.0 / 2 + 1e-9) << "never past the bisector";
    }
  }
  EXPECT_GT(on_arm, 100);
  EXPECT_LE(blended, 1);
}
