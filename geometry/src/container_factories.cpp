// Box, polygon and catenary-well containers: vertices, checks, descriptions.
#include <cmath>
#include <sstream>

#include "builders.hpp"
#include "catenary_polyline.hpp"
#include "polyline_container.hpp"
#include "wallbench/errors.hpp"

namespace wallbench::geometry {
namespace detail {

namespace {

std::string num(double v) {
  std::ostringstream o;
  o.precision(10);
  o << v;
  return o.str();
}

void require_positive(double v, const std::string& where, const std::string& fix) {
  if (!(v > 0.0) || !std::isfinite(v)) throw InputError(where, "must be a positive number, got " + num(v), fix);
}

void require_finite(double v, const std::string& where, const std::string& fix) {
  if (!std::isfinite(v)) throw InputError(where, "must be a finite number, got " + num(v), fix);
}

}  // namespace

Point2 rotated(Point2 p, double deg) {
  if (deg == 0.0) return p;
  const double a = deg * M_PI / 180.0, c = std::cos(a), s = std::sin(a);
  return {c * p.x - s * p.y, s * p.x + c * p.y};
}

nlohmann::json polygon_description(const std::vector<Point2>& points, Point2 translate, double rotation_deg) {
  nlohmann::json pts = nlohmann::json::array();
  for (const auto& p : points) pts.push_back({p.x, p.y});
  return {{"type", "polygon"}, {"points", pts}, {"translate", {translate.x, translate.y}}, {"rotation_deg", rotation_deg}};
}

ContainerPtr build_box(double width, double height, Point2 origin, double rotation_deg, const std::string& where) {
  require_positive(width, where + "/width", "set container.width to the tank width in metres");
  require_positive(height, where + "/height", "set container.height to the tank height in metres");
  require_finite(origin.x, where + "/origin/0", "give the lower-left corner as [x, y] in metres");
  require_finite(origin.y, where + "/origin/1", "give the lower-left corner as [x, y] in metres");
  require_finite(rotation_deg, where + "/rotation_deg", "give the rotation about the origin in degrees");
  // Counter-clockwise from the lower-left corner, rotated about it.
  std::vector<Point2> v;
  for (Point2 c : {Point2{0, 0}, Point2{width, 0}, Point2{width, height}, Point2{0, height}})
    v.push_back(origin + rotated(c, rotation_deg));
  nlohmann::json d = {
      {"type", "box"}, {"width", width}, {"height", height}, {"origin", {origin.x, origin.y}}, {"rotation_deg", rotation_deg}};
  return std::make_shared<PolylineContainer>(make_polyline(std::move(v), where), "box", std::move(d));
}

ContainerPtr build_polygon(std::vector<Point2> points, Point2 translate, double rotation_deg, const std::string& where) {
  require_finite(translate.x, where + "/translate/0", "give the translation as [dx, dy] in metres");
  require_finite(translate.y, where + "/translate/1", "give the translation as [dx, dy] in metres");
  require_finite(rotation_deg, where + "/rotation_deg", "give the rotation about (0, 0) in degrees");
  // The points are rotated about (0, 0) first, then translated.
  std::vector<Point2> v;
  v.reserve(points.size());
  for (const auto& p : points) v.push_back(rotated(p, rotation_deg) + translate);
  nlohmann::json d = polygon_description(points, translate, rotation_deg);
  return std::make_shared<PolylineContainer>(make_polyline(std::move(v), where + "/points"), "polygon", std::move(d));
}

ContainerPtr build_catenary_well(const CatenaryWellShape& w, const std::string& where) {
  require_positive(w.alpha, where + "/alpha", "set α of eq. 5.6 (> 0; the dissertation uses 1)");
  require_positive(w.beta, where + "/beta", "set β of eq. 5.6 (> 0; the dissertation uses 1)");
  if (w.n < 1 || w.n > 1000)
    throw InputError(where + "/n", "must be an integer from 1 to 1000, got " + std::to_string(w.n),
                     "use n = 4 for a rounded well or n = 36 for an almost-box (eq. 5.6); for a real box use type \"box\"");
  require_positive(w.scale, where + "/scale", "set the well's horizontal scale in metres (its half-width is ≈ scale)");
  require_positive(w.truncation_height, where + "/truncation_height", "set the lid height above the bottom in metres");
  require_finite(w.center_x, where + "/center_x", "give the well axis x in metres");
  require_finite(w.bottom_y, where + "/bottom_y", "give the bottom height in metres");
  require_finite(w.rotation_deg, where + "/rotation_deg", "give the rotation about (center_x, bottom_y) in degrees");
  if (!std::isfinite(w.half_width()) || !(w.half_width() > 0.0))
    throw InputError(where, "the well's half-width is not finite for these α, β, scale and truncation_height",
                     "use values of order 1 (the dissertation: α = β = 1, scale = 1 m)");
  nlohmann::json d = {{"type", "catenary_well"},
                      {"alpha", w.alpha},
                      {"beta", w.beta},
                      {"n", w.n},
                      {"scale", w.scale},
                      {"truncation_height", w.truncation_height},
                      {"center_x", w.center_x},
                      {"bottom_y", w.bottom_y},
                      {"rotation_deg", w.rotation_deg}};
  return std::make_shared<PolylineContainer>(make_polyline(catenary_polyline(w), where), "catenary_well", std::move(d), w);
}

}  // namespace detail

ContainerPtr Container::box(double width, double height, Point2 origin, double rotation_deg) {
  return detail::build_box(width, height, origin, rotation_deg, "Container::box");
}

ContainerPtr Container::polygon(std::vector<Point2> points) {
  return detail::build_polygon(std::move(points), {0, 0}, 0.0, "Container::polygon");
}

ContainerPtr Container::catenary_well(const CatenaryWellShape& shape) {
  return detail::build_catenary_well(shape, "Container::catenary_well");
}

}  // namespace wallbench::geometry
