// Container: boxes, rotated boxes, polygons, offsets and the JSON reader, against analytic answers.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <string>

#include <nlohmann/json.hpp>

#include "wallbench/errors.hpp"
#include "wallbench/geometry/container.hpp"

using nlohmann::json;
using wallbench::InputError;
using wallbench::geometry::Container;
using wallbench::geometry::Point2;

namespace {

constexpr double kEps = 1e-12;  // round-off scale for O(1) coordinates

void expect_point(Point2 a, Point2 b, double tol, const std::string& what) {
  EXPECT_NEAR(a.x, b.x, tol) << what;
  EXPECT_NEAR(a.y, b.y, tol) << what;
}

Point2 rot(Point2 p, double deg) {
  const double a = deg * M_PI / 180.0;
  return {std::cos(a) * p.x - std::sin(a) * p.y, std::sin(a) * p.x + std::cos(a) * p.y};
}

// The error message of a from_json call that must fail.
std::string error_of(const json& spec) {
  try {
    Container::from_json(spec, "case.json: /container");
  } catch (const InputError& e) {
    return e.what();
  }
  ADD_FAILURE() << "no InputError for " << spec.dump();
  return "";
}

}  // namespace

// ---- axis-aligned box: 2 m × 1 m, lower-left at the origin --------------------------------------------

TEST(GeometryBox, InsideIsStrictAndExact) {
  const auto box = Container::box(2.0, 1.0);
  EXPECT_TRUE(box->inside({1.0, 0.5}));
  // On the wall, at the corners: not inside.
  for (Point2 p : {Point2{0, 0.5}, Point2{2, 0.5}, Point2{1, 0}, Point2{1, 1}, Point2{0, 0}, Point2{2, 1}, Point2{0, 1}})
    EXPECT_FALSE(box->inside(p)) << p.x << "," << p.y;
  // One denormal away from the wall: the exact predicate still decides correctly.
  const double tiny = std::numeric_limits<double>::denorm_min();
  EXPECT_TRUE(box->inside({tiny, 0.5}));
  EXPECT_FALSE(box->inside({-tiny, 0.5}));
  EXPECT_TRUE(box->inside({1.0, std::nextafter(1.0, 0.0)}));
  EXPECT_FALSE(box->inside({1.0, std::nextafter(1.0, 2.0)}));
}

TEST(GeometryBox, ClosestPointNormalTangentAndArcLength) {
  const auto box = Container::box(2.0, 1.0);
  // Nearest the left wall (x = 0.3 < y = 0.4): segment 3 runs (0,1) → (0,0); its arc starts at 2+1+2 = 5.
  auto w = box->closest({0.3, 0.4});
  expect_point(w.point, {0.0, 0.4}, kEps, "left wall point");
  expect_point(w.normal, {1.0, 0.0}, kEps, "left wall normal");
  expect_point(w.tangent, {0.0, -1.0}, kEps, "left wall tangent (CCW runs down the left wall)");
  EXPECT_NEAR(w.distance, 0.3, kEps);
  EXPECT_NEAR(w.arc_length, 5.6, kEps);
  EXPECT_EQ(w.segment, 3);

  w = box->closest({1.0, 0.1});
  expect_point(w.point, {1.0, 0.0}, kEps, "bottom point");
  expect_point(w.normal, {0.0, 1.0}, kEps, "bottom normal");
  expect_point(w.tangent, {1.0, 0.0}, kEps, "bottom tangent");
  EXPECT_NEAR(w.arc_length, 1.0, kEps);
  EXPECT_EQ(w.segment, 0);

  // Outside the right wall: negative distance, normal still pointing into the box.
  w = box->closest({3.0, 0.5});
  expect_point(w.point, {2.0, 0.5}, kEps, "right wall point");
  expect_point(w.normal, {-1.0, 0.0}, kEps, "right wall normal");
  EXPECT_NEAR(w.distance, -1.0, kEps);
  EXPECT_NEAR(w.arc_length, 2.5, kEps);

  // On the wall: distance exactly 0.
  w = box->closest({0.0, 0.5});
  EXPECT_EQ(w.distance, 0.0);
  expect_point(w.normal, {1.0, 0.0}, kEps, "normal on the wall");
}

TEST(GeometryBox, CornerConventions) {
  const auto box = Container::box(2.0, 1.0);
  // Outside a convex corner the closest point is the corner and the normal points from the query
  // point towards it (the signed-distance gradient): p − distance·normal = corner.
  auto w = box->closest({2.3, 1.4});
  expect_point(w.point, {2.0, 1.0}, kEps, "corner");
  EXPECT_NEAR(w.distance, -0.5, kEps);
  expect_point(w.normal, {-0.6, -0.8}, kEps, "towards the corner");
  expect_point(w.point, Point2{2.3, 1.4} - w.normal * w.distance, kEps, "p - d n = q");
  EXPECT_NEAR(w.arc_length, 3.0, kEps);  // the corner belongs to the segment starting there (top)
  EXPECT_EQ(w.segment, 2);

  w = box->closest({-3.0, -4.0});
  EXPECT_NEAR(w.distance, -5.0, kEps);
  expect_point(w.normal, {0.6, 0.8}, kEps, "towards the origin corner");

  // Exactly on a corner: distance 0 and the inward bisector.
  w = box->closest({0.0, 0.0});
  EXPECT_EQ(w.distance, 0.0);
  expect_point(w.normal, {M_SQRT1_2, M_SQRT1_2}, kEps, "bisector at the corner");
  EXPECT_NEAR(w.arc_length, 0.0, kEps);

  // Inside near a corner, on the diagonal: the two walls tie; either normal is right.
  w = box->closest({0.25, 0.25});
  EXPECT_NEAR(w.distance, 0.25, kEps);
  EXPECT_TRUE(std::abs(w.normal.x - 1.0) < kEps || std::abs(w.normal.y - 1.0) < kEps);
}

TEST(GeometryBox, MeasuresAndLowestHeight) {
  const auto box = Container::box(2.0, 1.0, {1.0, 0.5});
  EXPECT_EQ(box->kind(), "box");
  EXPECT_NEAR(box->area(), 2.0, kEps);
  EXPECT_NEAR(box->perimeter(), 6.0, kEps);
  expect_point(box->lower_left(), {1.0, 0.5}, 0.0, "lower left");
  expect_point(box->upper_right(), {3.0, 1.5}, 0.0, "upper right");
  EXPECT_EQ(box->corners().size(), 4u);
  EXPECT_EQ(box->corners(95.0).size(), 0u);  // turning angles are 90°
  EXPECT_FALSE(box->catenary_shape().has_value());
  EXPECT_DOUBLE_EQ(box->lowest_height({0.0, -9.81}), 0.5);  // min y
  EXPECT_DOUBLE_EQ(box->lowest_height({-9.81, 0.0}), 1.0);  // gravity along −x: min x
  EXPECT_DOUBLE_EQ(box->lowest_height({0.0, 9.81}), -1.5);  // gravity up: min of −y
  EXPECT_DOUBLE_EQ(box->lowest_height({0.0, 0.0}), 0.0);    // no gravity: every height is 0
}

// ---- box rotated by 30° about its lower-left corner ----------------------------------------------------

TEST(GeometryBox, RotatedBoxMatchesTheAnalyticBox) {
  const double W = 2.0, H = 1.0, deg = 30.0;
  const Point2 origin{1.0, 2.0};
  const auto box = Container::box(W, H, origin, deg);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> ux(-1.0, 3.0), uy(-1.0, 2.0);
  int inside_count = 0;
  for (int k = 0; k < 2000; ++k) {
    const Point2 l{ux(rng), uy(rng)};       // local (box-frame) point
    const Point2 p = origin + rot(l, deg);  // world
    const bool in = l.x > 0 && l.x < W && l.y > 0 && l.y < H;
    // Analytic signed distance and inward normal of the axis-aligned box in its own frame.
    double d;
    Point2 n_local;
    if (in) {
      const double c[4] = {l.y, W - l.x, H - l.y, l.x};
      const Point2 nn[4] = {{0, 1}, {-1, 0}, {0, -1}, {1, 0}};
      const int i = static_cast<int>(std::min_element(c, c + 4) - c);
      d = c[i];
      n_local = nn[i];
      std::vector<double> sorted(c, c + 4);
      std::sort(sorted.begin(), sorted.end());
      if (sorted[1] - sorted[0] < 1e-9) continue;  // a tie: the normal is not unique
    } else {
      const Point2 q{std::clamp(l.x, 0.0, W), std::clamp(l.y, 0.0, H)};
      d = -(l - q).norm();
      n_local = (q - l) * (1.0 / (q - l).norm());
    }
    const auto w = box->closest(p);
    ASSERT_EQ(box->inside(p), in) << l.x << "," << l.y;
    EXPECT_NEAR(w.distance, d, 1e-12);
    EXPECT_NEAR(box->signed_distance(p), d, 1e-12);
    expect_point(w.normal, rot(n_local, deg), 1e-9, "rotated normal");
    expect_point(w.point, p - w.normal * w.distance, 1e-12, "p - d n = q");
    inside_count += in;
  }
  EXPECT_GT(inside_count, 200);
  // Vertices are the rotated corners; the rotated top-left corner is on the wall, not inside.
  EXPECT_FALSE(box->inside(origin + rot({0, H}, deg)));
  EXPECT_NEAR(box->area(), W * H, 1e-12);
}

// ---- polygons ---------------------------------------------------------------------------------------

TEST(GeometryPolygon, ClockwiseInputIsReversed) {
  const auto sq = Container::polygon({{0, 0}, {0, 1}, {1, 1}, {1, 0}});  // clockwise
  const auto& v = sq->vertices();
  double twice_area = 0;
  for (std::size_t i = 0; i < v.size(); ++i) twice_area += v[i].cross(v[(i + 1) % v.size()]);
  EXPECT_NEAR(twice_area, 2.0, kEps);  // counter-clockwise now
  EXPECT_NEAR(sq->closest({0.5, 0.2}).normal.y, 1.0, kEps);
  EXPECT_EQ(sq->kind(), "polygon");
}

TEST(GeometryPolygon, ReflexCornerNormalPointsFromTheCornerToThePoint) {
  // L-shape: [0,2]×[0,1] ∪ [0,1]×[1,2]; the reflex corner is (1,1).
  const auto L = Container::polygon({{0, 0}, {2, 0}, {2, 1}, {1, 1}, {1, 2}, {0, 2}});
  const auto w = L->closest({0.7, 0.6});
  expect_point(w.point, {1.0, 1.0}, kEps, "reflex corner");
  EXPECT_NEAR(w.distance, 0.5, kEps);
  expect_point(w.normal, {-0.6, -0.8}, kEps, "from the corner towards the point");
  EXPECT_FALSE(L->inside({1.3, 1.3}));
  EXPECT_FALSE(L->inside({1.0, 1.5}));  // on the inner wall
  EXPECT_TRUE(L->inside({0.5, 1.5}));
  EXPECT_NEAR(L->area(), 3.0, kEps);
  EXPECT_EQ(L->corners().size(), 6u);
}

// The interior angle is measured through the fluid: 90° at the five convex corners of the L, 270° at
// its reflex corner (1, 1); the apex of a V with half-width w/2 at height y_j is 2·atan(w/2/y_j).
TEST(GeometryPolygon, CornerInteriorAnglesSeparateSharpAndReentrantCorners) {
  const auto L = Container::polygon({{0, 0}, {2, 0}, {2, 1}, {1, 1}, {1, 2}, {0, 2}});
  int reentrant = 0;
  for (const auto& c : L->corners()) {
    if (c.reentrant()) {
      ++reentrant;
      expect_point(c.point, {1.0, 1.0}, 0.0, "reflex corner");
      EXPECT_NEAR(c.interior_angle_deg, 270.0, 1e-9);
    } else {
      EXPECT_NEAR(c.interior_angle_deg, 90.0, 1e-9);
    }
    EXPECT_EQ(L->vertices()[c.vertex].x, c.point.x);
  }
  EXPECT_EQ(reentrant, 1);
  // A 30° wedge closed by vertical walls from y_j = 0.5/tan 15° and a lid 0.8 higher: the walls
  // turn by 15° where the arms meet the vertical walls (165° inside, below the 30° corner threshold),
  // so the corners are the apex and the two lid corners.
  const double yj = 0.5 / std::tan(15.0 * M_PI / 180.0);
  const auto V = Container::polygon({{0, 0}, {0.5, yj}, {0.5, yj + 0.8}, {-0.5, yj + 0.8}, {-0.5, yj}});
  const auto corners = V->corners();
  ASSERT_EQ(corners.size(), 3u);
  for (const auto& c : corners) {
    const double expected = c.point.y == 0.0 ? 30.0 : 90.0;
    EXPECT_NEAR(c.interior_angle_deg, expected, 1e-9) << c.point.x << ", " << c.point.y;
  }
  ASSERT_EQ(V->corners(10.0).size(), 5u);
  for (const auto& c : V->corners(10.0))
    if (c.point.y == yj) EXPECT_NEAR(c.interior_angle_deg, 165.0, 1e-9);
}

TEST(GeometryPolygon, JsonTransformRotatesThenTranslates) {
  const auto p = Container::from_json(
      json{{"type", "polygon"}, {"points", {{0, 0}, {1, 0}, {0, 1}}}, {"translate", {5, 0}}, {"rotation_deg", 90}}, "t");
  // (1,0) rotated by 90° is (0,1), then moved by (5,0).
  const auto& v = p->vertices();
  EXPECT_TRUE(std::any_of(v.begin(), v.end(), [](Point2 q) { return std::abs(q.x - 5) < kEps && std::abs(q.y - 1) < kEps; }));
  EXPECT_NEAR(p->area(), 0.5, kEps);
}

// ---- offset -----------------------------------------------------------------------------------------

TEST(GeometryOffset, BoxGrowsByDOnEverySide) {
  const double W = 2.0, H = 1.0, d = 0.1;
  const auto box = Container::box(W, H, {0.5, 0.25});
  const auto out = box->offset(d);
  EXPECT_EQ(out->kind(), "polygon");
  EXPECT_NEAR(out->upper_right().x - out->lower_left().x, W + 2 * d, kEps);
  EXPECT_NEAR(out->upper_right().y - out->lower_left().y, H + 2 * d, kEps);
  expect_point(out->lower_left(), {0.5 - d, 0.25 - d}, kEps, "grown corner");
  EXPECT_NEAR(out->area(), (W + 2 * d) * (H + 2 * d), kEps);
  const auto in = box->offset(-d);
  EXPECT_NEAR(in->upper_right().x - in->lower_left().x, W - 2 * d, kEps);
  // The box's wall is at distance d inside the offset curve.
  EXPECT_NEAR(out->signed_distance({1.0, 0.25}), d, kEps);

  // Rotated: the perimeter grows by 8d, the area as for the axis-aligned box.
  const auto r = Container::box(W, H, {0, 0}, 30.0)->offset(d);
  EXPECT_NEAR(r->perimeter(), 2 * (W + H) + 8 * d, 1e-12);
  EXPECT_NEAR(r->area(), (W + 2 * d) * (H + 2 * d), 1e-12);
  // Offsetting inward past the half-height folds the curve over: rejected.
  EXPECT_THROW(box->offset(-0.6), InputError);
}

// ---- from_json --------------------------------------------------------------------------------------

TEST(GeometryJson, DefaultsAreFilledAndDescribeRoundTrips) {
  const auto box = Container::from_json(json{{"type", "box"}, {"width", 4}, {"height", 3}}, "t");
  const json d = box->describe();
  EXPECT_EQ(d.at("type"), "box");
  EXPECT_EQ(d.at("origin"), json({0.0, 0.0}));
  EXPECT_EQ(d.at("rotation_deg"), 0.0);
  for (const json& spec : {json{{"type", "box"}, {"width", 4}, {"height", 3}, {"origin", {1, 2}}, {"rotation_deg", 15}},
                           json{{"type", "polygon"}, {"points", {{0, 0}, {3, 0}, {1, 2}}}, {"translate", {1, 1}}},
                           json{{"type", "catenary_well"}, {"n", 4}, {"rotation_deg", 10}}}) {
    const auto a = Container::from_json(spec, "t");
    const auto b = Container::from_json(a->describe(), "t");
    ASSERT_EQ(a->vertices().size(), b->vertices().size()) << spec.dump();
    for (std::size_t i = 0; i < a->vertices().size(); ++i) expect_point(a->vertices()[i], b->vertices()[i], 0.0, spec.dump());
    EXPECT_EQ(a->kind(), b->kind());
  }
  const json cat = Container::from_json(json{{"type", "catenary_well"}}, "t")->describe();
  EXPECT_EQ(cat.at("n"), 36);
  EXPECT_EQ(cat.at("alpha"), 1.0);
  EXPECT_EQ(cat.at("truncation_height"), 1.0);
}

TEST(GeometryJson, ErrorsNameThePathTheProblemAndTheFix) {
  std::string m = error_of({{"type", "box"}, {"width", -1}, {"height", 1}});
  EXPECT_NE(m.find("case.json: /container/width"), std::string::npos) << m;
  EXPECT_NE(m.find("must be a positive number, got -1"), std::string::npos) << m;
  EXPECT_NE(m.find("fix:"), std::string::npos) << m;

  m = error_of({{"type", "box"}, {"width", 1}, {"height", 1}, {"widht", 2}});
  EXPECT_NE(m.find("case.json: /container/widht"), std::string::npos) << m;
  EXPECT_NE(m.find("unknown key"), std::string::npos) << m;
  EXPECT_NE(m.find("width, height, origin, rotation_deg"), std::string::npos) << m;  // lists the known keys

  m = error_of({{"type", "polygon"}, {"points", {{0, 0}, {1, 0}}}});
  EXPECT_NE(m.find("case.json: /container/points"), std::string::npos) << m;
  EXPECT_NE(m.find("at least 3 points"), std::string::npos) << m;

  m = error_of({{"type", "polygon"}, {"points", {{0, 0}, {1, 1}, {1, 0}, {0, 1}}}});  // a bow tie
  EXPECT_NE(m.find("case.json: /container/points"), std::string::npos) << m;
  EXPECT_NE(m.find("not simple"), std::string::npos) << m;

  m = error_of({{"type", "box"}, {"width", "4"}, {"height", 1}});
  EXPECT_NE(m.find("/container/width: must be a number, got \"4\""), std::string::npos) << m;
  m = error_of({{"type", "box"}, {"height", 1}});
  EXPECT_NE(m.find("/container/width: is required"), std::string::npos) << m;
  m = error_of({{"type", "box"}, {"width", 1}, {"height", 1}, {"origin", {1}}});
  EXPECT_NE(m.find("/container/origin"), std::string::npos) << m;
  m = error_of({{"type", "polygon"}, {"points", {{0, 0}, {1, 0}, {1, "a"}}}});
  EXPECT_NE(m.find("/container/points/2/1"), std::string::npos) << m;
  m = error_of({{"type", "polygon"}, {"points", {{0, 0}, {1, 0}, {1, 1}, {0, 0}}}});  // repeated closing point
  EXPECT_NE(m.find("/container/points/3: the last point [0, 0] repeats the first"), std::string::npos) << m;
  m = error_of({{"type", "polygon"}, {"points", {{0, 0}, {1, 0}, {2, 0}}}});  // collinear
  EXPECT_NE(m.find("/container/points"), std::string::npos) << m;
  m = error_of({{"type", "circle"}});
  EXPECT_NE(m.find("/container/type"), std::string::npos) << m;
  EXPECT_NE(m.find("catenary_well"), std::string::npos) << m;
  m = error_of({{"width", 1}});
  EXPECT_NE(m.find("/container/type: is required"), std::string::npos) << m;
  m = error_of(json::array());
  EXPECT_NE(m.find("case.json: /container"), std::string::npos) << m;
  m = error_of({{"type", "catenary_well"}, {"n", 0}});
  EXPECT_NE(m.find("/container/n"), std::string::npos) << m;
  m = error_of({{"type", "catenary_well"}, {"n", 2.5}});
  EXPECT_NE(m.find("/container/n: must be an integer"), std::string::npos) << m;
  m = error_of({{"type", "catenary_well"}, {"scale", 0}});
  EXPECT_NE(m.find("/container/scale: must be a positive number, got 0"), std::string::npos) << m;
  m = error_of({{"type", "catenary_well"}, {"alpha", -2}});
  EXPECT_NE(m.find("/container/alpha"), std::string::npos) << m;
  m = error_of({{"type", "catenary_well"}, {"beta", true}});
  EXPECT_NE(m.find("/container/beta: must be a number"), std::string::npos) << m;

  m = error_of({{"type", "polygon"}, {"points", {{0, 0}, {1e200, 0}, {0, 1}}}});
  EXPECT_NE(m.find("/container/points/1"), std::string::npos) << m;

  // The convenience factories check the same things.
  EXPECT_THROW(Container::box(0.0, 1.0), InputError);
  EXPECT_THROW(Container::polygon({{0, 0}, {1, 1}}), InputError);
}

// A blown-up particle (NaN, ±∞, absurdly far) must not crash the exact predicates' fallback.
TEST(GeometryRobustness, NonFiniteAndFarPositionsAreOutside) {
  wallbench::geometry::CatenaryWellShape s;
  for (const auto& c : {Container::box(2.0, 1.0), Container::catenary_well(s)}) {
    const double inf = std::numeric_limits<double>::infinity(), nan = std::numeric_limits<double>::quiet_NaN();
    EXPECT_FALSE(c->inside({nan, 0.5}));
    EXPECT_TRUE(std::isnan(c->closest({nan, 0.5}).distance));
    EXPECT_FALSE(c->inside({0.5, inf}));
    EXPECT_EQ(c->signed_distance({0.5, inf}), -inf);
    EXPECT_FALSE(c->inside({1e300, 1e300}));
    EXPECT_EQ(c->signed_distance({-1e300, 1e300}), -inf);
    // Far but representable: an ordinary answer.
    EXPECT_FALSE(c->inside({1e50, 0.5}));
    EXPECT_NEAR(c->signed_distance({1e50, 0.5}), -1e50, 1e36);
  }
}
