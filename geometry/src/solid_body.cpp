// Container::solid and Container::solid_from_json: a wall body whose fluid lies outside its closed
// curve (container.hpp). Every query is the polygon's own, read from the other side: the distance
// and the normal change sign, the curve is walked the other way (so the tangent keeps being the
// normal rotated by −90°), and an offset behind the wall goes into the solid.
#include <algorithm>
#include <cmath>
#include <string>

#include <nlohmann/json.hpp>

#include "builders.hpp"
#include "wallbench/errors.hpp"

namespace wallbench::geometry {
namespace {

class SolidBody final : public Container {
 public:
  SolidBody(std::shared_ptr<const Container> polygon, std::string where) : polygon_(std::move(polygon)), where_(std::move(where)) {
    const auto& v = polygon_->vertices();
    vertices_.assign(v.rbegin(), v.rend());
  }
  // The fluid side: strictly outside the polygon (a point on its curve is on the wall).
  bool inside(Point2 p) const override { return polygon_->signed_distance(p) < 0.0; }
  double signed_distance(Point2 p) const override { return -polygon_->signed_distance(p); }
  WallPoint closest(Point2 p) const override {
    WallPoint w = polygon_->closest(p);
    w.normal = w.normal * -1.0;
    w.tangent = w.tangent * -1.0;
    w.distance = -w.distance;
    w.arc_length = reversed_arc(w.arc_length);
    w.segment = static_cast<int>(vertices_.size()) - 1 - w.segment;  // the same segment, walked backwards
    return w;
  }
  std::vector<WallSample> sample_by_arc_length(double spacing, double corner_angle_deg) const override {
    return reversed(polygon_->sample_by_arc_length(spacing, corner_angle_deg));
  }
  std::vector<WallSample> sample_by_equal_dx(double dx) const override { return reversed(polygon_->sample_by_equal_dx(dx)); }
  // Behind the wall is inside the polygon: its inward offset, which fails once the two faces of a
  // thin body meet.
  std::shared_ptr<const Container> offset(double d) const override {
    try {
      return solid(polygon_->offset(-d), where_);
    } catch (const InputError&) {
      throw InputError(where_,
                       "the wall body is too thin for a layer of wall particles " + std::to_string(d) +
                           " m behind its surface (its faces meet within twice that depth)",
                       "make the body at least twice as thick as the treatment's deepest layer (e.g. 6 dx for three layers at 0.5, "
                       "1.5, 2.5 dx)");
    }
  }
  const std::vector<Point2>& vertices() const override { return vertices_; }
  std::vector<Corner> corners(double corner_angle_deg) const override {
    auto c = polygon_->corners(corner_angle_deg);
    const int n = static_cast<int>(vertices_.size());
    for (auto& k : c) {
      k.interior_angle_deg = 360.0 - k.interior_angle_deg;  // measured through the fluid
      k.vertex = n - 1 - k.vertex;
    }
    return c;
  }
  Point2 lower_left() const override { return polygon_->lower_left(); }
  Point2 upper_right() const override { return polygon_->upper_right(); }
  double perimeter() const override { return polygon_->perimeter(); }
  double area() const override { return polygon_->area(); }  // the solid's own area
  double lowest_height(Point2 g) const override { return polygon_->lowest_height(g); }
  std::optional<CatenaryWellShape> catenary_shape() const override { return std::nullopt; }
  std::string kind() const override { return "solid_" + polygon_->kind(); }
  nlohmann::json describe() const override { return polygon_->describe(); }

 private:
  double reversed_arc(double s) const {
    const double P = polygon_->perimeter();
    const double r = P - s;
    return r >= P ? r - P : r;
  }
  std::vector<WallSample> reversed(std::vector<WallSample> s) const {
    std::reverse(s.begin(), s.end());
    for (auto& w : s) {
      w.normal = w.normal * -1.0;
      w.tangent = w.tangent * -1.0;
      w.arc_length = reversed_arc(w.arc_length);
      std::swap(w.spacing_prev, w.spacing_next);
    }
    return s;
  }
  std::shared_ptr<const Container> polygon_;
  std::string where_;  // the body's JSON path, for messages
  std::vector<Point2> vertices_;
};

}  // namespace

std::shared_ptr<const Container> Container::solid(std::shared_ptr<const Container> polygon, const std::string& where) {
  return std::make_shared<SolidBody>(std::move(polygon), where);
}

std::shared_ptr<const Container> Container::solid_from_json(const nlohmann::json& spec, const std::string& where) {
  if (spec.is_object() && spec.value("type", std::string()) == "plate") {
    const std::string fix = "write {\"type\": \"plate\", \"from\": [x, y], \"to\": [x, y], \"thickness\": t} in metres";
    for (const auto& [key, value] : spec.items())
      if (key != "type" && key != "from" && key != "to" && key != "thickness")
        throw InputError(where + "/" + key, "unknown key \"" + key + "\" for a body of type \"plate\"",
                         "use only the known keys: type, from, to, thickness");
    const auto pair = [&](const char* key) {
      const std::string w = where + "/" + key;
      if (!spec.contains(key)) throw InputError(w, "is required", fix);
      const auto& v = spec.at(key);
      if (!v.is_array() || v.size() != 2 || !v[0].is_number() || !v[1].is_number() || !std::isfinite(v[0].get<double>()) ||
          !std::isfinite(v[1].get<double>()) || std::abs(v[0].get<double>()) > 1e6 || std::abs(v[1].get<double>()) > 1e6)
        throw InputError(w, "must be a pair [x, y] of coordinates within 10^6 m, got " + v.dump(), fix);
      return Point2{v[0].get<double>(), v[1].get<double>()};
    };
    const Point2 a = pair("from"), b = pair("to");
    if (!spec.contains("thickness") || !spec.at("thickness").is_number())
      throw InputError(where + "/thickness", "is required and must be a number", fix);
    const double t = spec.at("thickness").get<double>();
    if (!(t > 0.0) || t > 1e4) throw InputError(where + "/thickness", "must lie in (0, 10^4] m, got " + std::to_string(t), fix);
    const double len = (b - a).norm();
    if (!(len > 0.0)) throw InputError(where + "/to", "is the same point as \"from\": a plate needs a length", fix);
    // The rectangle whose centre line runs from `from` to `to`, half the thickness each side.
    const Point2 n = Point2{-(b - a).y, (b - a).x} * (0.5 * t / len);
    auto body = detail::build_polygon({a - n, b - n, b + n, a + n}, {0, 0}, 0.0, where);
    return solid(std::move(body), where);
  }
  if (spec.is_object() && spec.value("type", std::string()) == "catenary_well")
    throw InputError(where + "/type", "a wall body cannot be a catenary well", "use \"box\", \"polygon\" or \"plate\"");
  return solid(from_json(spec, where), where);
}

}  // namespace wallbench::geometry
