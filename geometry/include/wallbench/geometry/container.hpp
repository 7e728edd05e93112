#pragma once
// wallbench geometry: "where is the wall".
//
// A Container is a closed curve (counter-clockwise polyline, refined finely enough for curved walls)
// that answers geometric questions. Plugins decide "what the wall does" with these answers (the
// surface/collider split of Jet). CGAL is used only inside geometry/src; this header is plain C++.

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "wallbench/geometry/catenary_curve.hpp"
#include "wallbench/geometry/point.hpp"

namespace wallbench::geometry {

// The answer to "where is the nearest wall point".
struct WallPoint {
  Point2 point;       // closest point on the curve
  Point2 normal;      // unit normal at that point, pointing INTO the container
  Point2 tangent;     // unit tangent, counter-clockwise along the curve (tangent = rot(-90°) normal)
  double distance;    // signed distance of the query point: > 0 inside, < 0 outside
  double arc_length;  // curve parameter s of the closest point, in [0, perimeter)
  int segment;        // index of the polyline segment holding the closest point
};

// One wall sample produced by equal-arc-length sampling.
struct WallSample {
  Point2 point;
  Point2 normal;  // inward unit normal (the average of the two segment normals at a vertex)
  Point2 tangent;
  double arc_length;    // s along the curve that was sampled
  double spacing_prev;  // distance to the previous sample along the curve (closed curve: wraps)
  double spacing_next;  // distance to the next sample
};

// A sharp corner of the wall: a vertex where the curve turns by more than the corner threshold.
struct Corner {
  Point2 point;
  // Angle between the two walls measured through the fluid: 90° at a box corner, below 90° in a
  // sharp wedge, above 180° at a re-entrant vertex (a notch or step pointing into the fluid).
  double interior_angle_deg;
  int vertex;  // index into vertices()
  bool reentrant() const { return interior_angle_deg > 180.0; }
};

// A rigid placement of a container: x = pivot + displacement + R(angle)(X − pivot), X in the
// container's own frame (the coordinates it was built in). The moving-wall core places a moving
// container this way at each time level (Container::placed).
struct Placement {
  Point2 pivot;         // the rotation's centre in the container's own frame (m)
  Point2 displacement;  // of the pivot (m)
  double cos_angle = 1.0, sin_angle = 0.0;
  Point2 rotate(Point2 v) const { return {cos_angle * v.x - sin_angle * v.y, sin_angle * v.x + cos_angle * v.y}; }
  Point2 unrotate(Point2 v) const { return {cos_angle * v.x + sin_angle * v.y, -sin_angle * v.x + cos_angle * v.y}; }
  Point2 to_world(Point2 own) const { return pivot + displacement + rotate(own - pivot); }
  Point2 to_own(Point2 world) const { return pivot + unrotate(world - pivot - displacement); }
};

class Container {
 public:
  // Builds a container from a scenario's "container" object. `where` is the JSON path used in error
  // messages (e.g. "experiments/dam_break.json: /container"). Throws wallbench::InputError.
  static std::shared_ptr<const Container> from_json(const nlohmann::json& spec, const std::string& where);

  // Convenience constructors (also used by tests).
  static std::shared_ptr<const Container> box(double width, double height, Point2 origin = {0, 0}, double rotation_deg = 0.0);
  static std::shared_ptr<const Container> polygon(std::vector<Point2> points);  // any orientation
  static std::shared_ptr<const Container> catenary_well(const CatenaryWellShape& shape);
  // A view of `own` (in its own frame) placed rigidly: every query is answered in the own frame
  // and mapped back, so nothing is rebuilt (no CGAL structure per time level). Its catenary_shape()
  // is the own frame's (a plugin that fits the analytic curve works in the own frame).
  static std::shared_ptr<const Container> placed(std::shared_ptr<const Container> own, const Placement& placement);
  // A solid wall body (a piston plate, a gate, a flap) as a wall: the fluid lies OUTSIDE `polygon`'s
  // closed curve. Every query keeps the conventions above read from the fluid's side: inside() is
  // the fluid side, signed_distance() > 0 there, normals point out of the solid into the fluid, the
  // curve is walked clockwise round the solid, and offset(d > 0) moves behind the wall, into the
  // solid (refused once a thin body's faces meet). Corners are measured through the fluid (a box
  // body's corners are 270°, re-entrant); area() is the solid's. `where` names the body in
  // messages (its JSON path).
  static std::shared_ptr<const Container> solid(std::shared_ptr<const Container> polygon, const std::string& where = "a solid body");
  // Reads a wall body's "shape" (docs/scenario.md "Wall bodies"): a "box" or "polygon" as for a
  // container, or a "plate" {"from": [x, y], "to": [x, y], "thickness": t} (the rectangle about the
  // segment); returned as a solid view. Throws InputError naming where + "/key".
  static std::shared_ptr<const Container> solid_from_json(const nlohmann::json& spec, const std::string& where);

  virtual ~Container() = default;

  // Strictly inside (a point on the curve is NOT inside). Exact predicate.
  virtual bool inside(Point2 p) const = 0;
  // Signed distance to the curve: > 0 inside, < 0 outside.
  virtual double signed_distance(Point2 p) const = 0;
  // Closest wall point with its inward normal and tangent.
  virtual WallPoint closest(Point2 p) const = 0;

  // Equal-arc-length sampling of the curve at spacing <= `spacing`. Sharp corners (turning angle
  // above `corner_angle_deg`) are always sampled; each smooth piece between corners is divided
  // into equal arcs of length <= spacing, so no gap along the curve exceeds `spacing`.
  virtual std::vector<WallSample> sample_by_arc_length(double spacing, double corner_angle_deg = 30.0) const = 0;
  // Equal-Δx sampling (the naive placement the dissertation's fig. 20 warns about); tests only.
  virtual std::vector<WallSample> sample_by_equal_dx(double dx) const = 0;

  // The curve moved outward (d > 0) or inward (d < 0) by |d| along its normal (mitred at corners).
  // Used to place layers of wall particles behind the wall.
  virtual std::shared_ptr<const Container> offset(double d) const = 0;

  // Polyline vertices (counter-clockwise), sharp corners (turning angle above `corner_angle_deg`,
  // the threshold sample_by_arc_length uses), bounding box, lengths.
  virtual const std::vector<Point2>& vertices() const = 0;
  virtual std::vector<Corner> corners(double corner_angle_deg = 30.0) const = 0;
  virtual Point2 lower_left() const = 0;  // bounding box
  virtual Point2 upper_right() const = 0;
  virtual double perimeter() const = 0;
  virtual double area() const = 0;
  // Lowest point along the direction of gravity g (for the potential energy's zero).
  virtual double lowest_height(Point2 gravity) const = 0;

  // The analytic 2nP well if this container is one (so a plugin can use the exact curve).
  virtual std::optional<CatenaryWellShape> catenary_shape() const = 0;
  // "box", "polygon", "catenary_well"
  virtual std::string kind() const = 0;
  // A JSON description with all defaults filled in (for run.json).
  virtual nlohmann::json describe() const = 0;
};

using ContainerPtr = std::shared_ptr<const Container>;

}  // namespace wallbench::geometry
