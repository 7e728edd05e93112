// Container::from_json: strict reading of a scenario's "container" object.
// Every error names the JSON path (where + "/key"), what is wrong and how to fix it; unknown keys are
// errors (a typo like "widht" must not silently fall back to a default).
#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "builders.hpp"
#include "wallbench/errors.hpp"

namespace wallbench::geometry {
namespace {

using nlohmann::json;

// JSON-pointer escaping of a key (RFC 6901), so odd keys still give a valid path.
std::string escape(const std::string& key) {
  std::string out;
  for (char c : key) out += c == '~' ? "~0" : c == '/' ? "~1" : std::string(1, c);
  return out;
}

// A value as a message shows it: at most 60 characters (a pasted megabyte array stays one short line).
std::string brief(const json& v) {
  std::string s = v.dump(-1, ' ', false, json::error_handler_t::replace);
  if (s.size() <= 60) return s;
  std::size_t cut = 57;
  while (cut > 0 && (static_cast<unsigned char>(s[cut]) & 0xC0) == 0x80) --cut;  // not inside a UTF-8 character
  return s.substr(0, cut) + "...";
}

std::string joined(const std::vector<std::string>& keys) {
  std::string s;
  for (const auto& k : keys) s += (s.empty() ? "" : ", ") + k;
  return s;
}

// Reads the keys of one container object, with defaults, checking types. Value checks (positive
// sizes, a simple polygon) are made by the builders (builders.hpp), shared with the factories.
class Reader {
 public:
  Reader(const json& obj, std::string where, const std::string& type, std::vector<std::string> known)
      : obj_(obj), where_(std::move(where)) {
    for (const auto& [key, value] : obj.items()) {
      if (std::find(known.begin(), known.end(), key) == known.end())
        throw InputError(path(key), "unknown key " + brief(json(key)) + " for a container of type \"" + type + "\"",
                         "use only the known keys: " + joined(known));
    }
  }

  std::string path(const std::string& key) const { return where_ + "/" + escape(key); }

  double number(const std::string& key, double fallback, const std::string& fix) const {
    if (!obj_.contains(key)) return fallback;
    return as_number(obj_.at(key), path(key), fix);
  }
  double required_number(const std::string& key, const std::string& fix) const {
    if (!obj_.contains(key)) throw InputError(path(key), "is required", fix);
    return as_number(obj_.at(key), path(key), fix);
  }
  int integer(const std::string& key, int fallback, const std::string& fix) const {
    if (!obj_.contains(key)) return fallback;
    const json& v = obj_.at(key);
    const double d = as_number(v, path(key), fix);
    if (std::floor(d) != d || std::abs(d) > 1e9) throw InputError(path(key), "must be an integer, got " + brief(v), fix);
    return static_cast<int>(d);
  }
  Point2 pair(const std::string& key, Point2 fallback, const std::string& fix) const {
    if (!obj_.contains(key)) return fallback;
    return as_pair(obj_.at(key), path(key), fix);
  }
  std::vector<Point2> points(const std::string& key, const std::string& fix) const {
    if (!obj_.contains(key)) throw InputError(path(key), "is required", fix);
    const json& v = obj_.at(key);
    if (!v.is_array()) throw InputError(path(key), "must be an array of [x, y] points, got " + brief(v), fix);
    std::vector<Point2> out;
    for (std::size_t i = 0; i < v.size(); ++i) out.push_back(as_pair(v[i], path(key) + "/" + std::to_string(i), fix));
    return out;
  }

  static double as_number(const json& v, const std::string& where, const std::string& fix) {
    if (!v.is_number()) throw InputError(where, "must be a number, got " + brief(v), fix);
    return v.get<double>();
  }
  static Point2 as_pair(const json& v, const std::string& where, const std::string& fix) {
    if (!v.is_array() || v.size() != 2) throw InputError(where, "must be a pair [x, y] of numbers, got " + brief(v), fix);
    return {as_number(v[0], where + "/0", fix), as_number(v[1], where + "/1", fix)};
  }

 private:
  const json& obj_;
  std::string where_;
};

const std::vector<std::string> kTypes = {"box", "polygon", "catenary_well"};

// Admissible ranges of a scenario's container (docs/scenario.md), checked here rather than in the
// builders, which also serve shapes computed in code (a plugin's fitted well). A 10 km tank and a
// coordinate of 1000 km bound any 2D SPH case; a typo (1e300, a sign) is refused before the wall
// sampling or CGAL's exact predicates meet it.
constexpr double kMaxLength = 1e4;      // m
constexpr double kMaxCoordinate = 1e6;  // m

std::string shown(double v) { return json(v).dump(); }

double in_range(double v, const std::string& where, double lo, double hi, const std::string& unit, const std::string& fix,
                bool open_lo = false) {
  if (open_lo && v <= lo) return v;  // a size <= 0: the builder refuses it ("must be a positive number")
  if ((open_lo ? v > lo : v >= lo) && v <= hi) return v;
  throw InputError(where,
                   "must lie in " + std::string(open_lo ? "(" : "[") + shown(lo) + ", " + shown(hi) + "]" +
                       (unit.empty() ? "" : " " + unit) + ", got " + shown(v),
                   fix);
}

Point2 coordinate(Point2 p, const std::string& where, const std::string& fix) {
  in_range(p.x, where + "/0", -kMaxCoordinate, kMaxCoordinate, "m", fix);
  in_range(p.y, where + "/1", -kMaxCoordinate, kMaxCoordinate, "m", fix);
  return p;
}

}  // namespace

std::shared_ptr<const Container> Container::from_json(const json& spec, const std::string& where) {
  const std::string type_fix = "set \"type\" to one of \"box\", \"polygon\", \"catenary_well\"";
  if (!spec.is_object())
    throw InputError(where, "the container must be a JSON object, got " + brief(spec),
                     "write e.g. {\"type\": \"box\", \"width\": 4, \"height\": 3}");
  if (!spec.contains("type")) throw InputError(where + "/type", "is required", type_fix);
  const json& t = spec.at("type");
  if (!t.is_string() || std::find(kTypes.begin(), kTypes.end(), t.get<std::string>()) == kTypes.end())
    throw InputError(where + "/type", "unknown container type " + brief(t), type_fix);
  const std::string type = t.get<std::string>();

  if (type == "box") {
    const Reader r(spec, where, type, {"type", "width", "height", "origin", "rotation_deg"});
    const std::string wfix = "set container.width to the tank width in metres";
    const std::string hfix = "set container.height to the tank height in metres";
    const double w = in_range(r.required_number("width", wfix), r.path("width"), 0.0, kMaxLength, "m", wfix, true);
    const double h = in_range(r.required_number("height", hfix), r.path("height"), 0.0, kMaxLength, "m", hfix, true);
    const std::string ofix = "give the lower-left corner as [x, y] in metres (default [0, 0])";
    const Point2 origin = coordinate(r.pair("origin", {0, 0}, ofix), r.path("origin"), ofix);
    const std::string rfix = "give the rotation about the origin in degrees (default 0)";
    const double rot = in_range(r.number("rotation_deg", 0.0, rfix), r.path("rotation_deg"), -360.0, 360.0, "°", rfix);
    return detail::build_box(w, h, origin, rot, where);
  }

  if (type == "polygon") {
    const Reader r(spec, where, type, {"type", "points", "translate", "rotation_deg"});
    const std::string pfix = "list the corners as [[x, y], ...] in metres, 3 or more, in order along the boundary";
    auto pts = r.points("points", pfix);
    for (std::size_t i = 0; i < pts.size(); ++i) coordinate(pts[i], r.path("points") + "/" + std::to_string(i), pfix);
    const std::string tfix = "give the translation as [dx, dy] in metres (default [0, 0])";
    const Point2 tr = coordinate(r.pair("translate", {0, 0}, tfix), r.path("translate"), tfix);
    const std::string rfix = "give the rotation about (0, 0) in degrees (default 0)";
    const double rot = in_range(r.number("rotation_deg", 0.0, rfix), r.path("rotation_deg"), -360.0, 360.0, "°", rfix);
    return detail::build_polygon(std::move(pts), tr, rot, where);
  }

  // catenary_well (eq. 5.6)
  const Reader r(spec, where, type, {"type", "alpha", "beta", "n", "scale", "truncation_height", "center_x", "bottom_y", "rotation_deg"});
  CatenaryWellShape w;
  // α and β scale the wall height (cosh(β u^{2n}) − 1)/α: beyond 10^±3 the well is a slit or a
  // plate, not a tank (the dissertation uses 1).
  const auto ranged = [&](const std::string& key, double fallback, double lo, double hi, const std::string& unit, const std::string& fix,
                          bool open_lo) { return in_range(r.number(key, fallback, fix), r.path(key), lo, hi, unit, fix, open_lo); };
  w.alpha = ranged("alpha", w.alpha, 1e-3, 1e3, "", "set α of eq. 5.6 (the dissertation uses 1)", false);
  w.beta = ranged("beta", w.beta, 1e-3, 1e3, "", "set β of eq. 5.6 (the dissertation uses 1)", false);
  w.n = r.integer("n", w.n, "use an integer n ≥ 1 (4 for a rounded well, 36 for an almost-box)");
  w.scale = ranged("scale", w.scale, 0.0, kMaxLength, "m", "set the well's horizontal scale in metres", true);
  w.truncation_height =
      ranged("truncation_height", w.truncation_height, 0.0, kMaxLength, "m", "set the lid height above the bottom in metres", true);
  w.center_x = ranged("center_x", w.center_x, -kMaxCoordinate, kMaxCoordinate, "m", "give the well axis x in metres", false);
  w.bottom_y = ranged("bottom_y", w.bottom_y, -kMaxCoordinate, kMaxCoordinate, "m", "give the bottom height in metres", false);
  w.rotation_deg =
      ranged("rotation_deg", w.rotation_deg, -360.0, 360.0, "°", "give the rotation about (center_x, bottom_y) in degrees", false);
  return detail::build_catenary_well(w, where);
}

}  // namespace wallbench::geometry
