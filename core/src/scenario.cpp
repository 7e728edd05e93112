// Scenario loading: JSON syntax, --set overrides, strict validation with file + JSON path messages.
#include "wallbench/scenario.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>

#include "wallbench/json_reader.hpp"

namespace wallbench {
namespace fs = std::filesystem;
using nlohmann::json;

void apply_overrides(json& doc, const std::vector<std::string>& overrides, const std::string& file) {
  for (const auto& item : overrides) {
    const auto eq = item.find('=');
    const std::string where = "--set " + item;
    if (eq == std::string::npos || eq == 0)
      throw InputError(where, "is not of the form key.path=value", "write e.g. --set time.end=0.5");
    const std::string key = item.substr(0, eq), text = item.substr(eq + 1);
    json value;
    try {
      value = json::parse(text);
    } catch (const json::exception&) {
      value = text;  // a bare word is a string: --set boundary.name=<plugin>
    }
    json* node = &doc;
    std::size_t start = 0;
    while (true) {
      const std::size_t dot = key.find('.', start);
      const std::string part = key.substr(start, dot == std::string::npos ? std::string::npos : dot - start);
      if (part.empty()) throw InputError(where, "has an empty key segment", "write keys like time.end");
      if (node->is_array()) {
        std::size_t index = 0;
        try { index = std::stoul(part); } catch (...) {
          throw InputError(where, "'" + part + "' indexes an array in " + file + " but is not a number", "use a 0-based index, e.g. fluid.0.max");
        }
        if (index >= node->size()) throw InputError(where, "index " + part + " is past the end of the array", "use an index below " + std::to_string(node->size()));
        node = &(*node)[index];
      } else {
        if (!node->is_object() && !node->is_null())
          throw InputError(where, "'" + part + "' descends into a value that is not an object", "check the key path against " + file);
        node = &(*node)[part];
      }
      if (dot == std::string::npos) break;
      start = dot + 1;
    }
    *node = value;
  }
}

Reference read_reference(const fs::path& file, const std::string& where) {
  std::ifstream in(file);
  if (!in) throw InputError(where, "cannot open reference data " + file.string(), "check the path (relative to the scenario file)");
  Reference ref;
  ref.file = file.string();
  std::string line;
  bool header_seen = false;
  while (std::getline(in, line)) {
    if (line.empty()) continue;
    if (line[0] == '#') {
      if (ref.source.empty()) ref.source = line.substr(line.find_first_not_of("# "));
      continue;
    }
    if (!header_seen) { header_seen = true; continue; }  // column names
    std::stringstream ss(line);
    double a, b;
    char comma;
    if (ss >> a >> comma >> b) ref.points.emplace_back(a, b);
  }
  if (ref.points.empty()) throw InputError(where, "reference data " + file.string() + " has no data rows", "give a CSV: comment lines, a header, x,y rows");
  return ref;
}

namespace {

Kernel::Type kernel_type(const std::string& name) {
  return name == "cubic_spline" ? Kernel::Type::cubic_spline : Kernel::Type::wendland_c2;
}

void read_fluid(Scenario& s, JsonReader& top, const std::string& where) {
  const json& blocks = top.raw("fluid");
  if (blocks.is_null() || (blocks.is_array() && blocks.empty()))
    throw InputError(where + "/fluid", "no fluid: the scenario needs at least one fluid block", "add \"fluid\": [{\"min\": [x0, y0], \"max\": [x1, y1]}]");
  if (!blocks.is_array()) throw InputError(where + "/fluid", "must be an array of blocks", "write \"fluid\": [{\"min\": [..], \"max\": [..]}]");
  json resolved = json::array();
  for (std::size_t i = 0; i < blocks.size(); ++i) {
    JsonReader b(blocks[i], where + "/fluid/" + std::to_string(i));
    b.choice("type", "rectangle", {"rectangle"});
    const auto lo = b.numbers("min", 2, {}), hi = b.numbers("max", 2, {});
    if (lo.empty() || hi.empty()) throw InputError(b.where(), "needs \"min\" and \"max\" corners", "write {\"min\": [x0, y0], \"max\": [x1, y1]} in metres");
    if (!(hi[0] > lo[0] && hi[1] > lo[1])) throw InputError(b.path("max"), "must be above and to the right of min", "swap or fix the corners");
    const auto vel = b.numbers("velocity", 2, {0.0, 0.0});
    const double omega = b.number("angular_velocity", 0.0);
    FluidBlock block{{lo[0], lo[1]}, {hi[0], hi[1]}, {vel[0], vel[1]}, omega};
    block.rotation_deg = b.number("rotation_deg", 0.0);
    if (!std::isfinite(block.rotation_deg) || std::abs(block.rotation_deg) > 360.0)
      throw InputError(b.path("rotation_deg"), "must be an angle in [-360, 360] degrees", "give the block's tilt in degrees (default 0)");
    const auto pivot = b.numbers("pivot", 2, {lo[0], lo[1]});
    block.pivot = {pivot[0], pivot[1]};
    block.clip_to_container = b.boolean("clip_to_container", false);
    b.finish();
    s.fluid.push_back(block);
    resolved.push_back(b.resolved());
  }
  top.set_resolved("fluid", resolved);
}

void read_validation(Scenario& s, JsonReader& top, const std::string& where, const fs::path& base) {
  JsonReader v(top.raw("validation"), where + "/validation");
  json out = json::object();
  if (v.has("surge_front")) {
    JsonReader f(v.raw("surge_front"), v.path("surge_front"));
    s.surge_front.enabled = true;
    const std::string data = f.text("data", "data/martin_moyce_1952_surge_n2_2.csv");
    s.surge_front.origin_x = f.number("origin_x", 0.0);
    // The column's width a and height n²a default to the first fluid block's (the column).
    s.surge_front.column_width = f.positive("column_width", s.fluid.front().max.x - s.fluid.front().min.x);
    s.surge_front.column_height = f.positive("column_height", s.fluid.front().max.y - s.fluid.front().min.y);
    s.surge_front.t_max_nondim = f.positive("T_max", 3.0);
    f.finish();
    s.surge_front.reference = read_reference(base / data, f.path("data"));
    out["surge_front"] = f.resolved();
  }
  if (v.has("residual_height")) {
    JsonReader f(v.raw("residual_height"), v.path("residual_height"));
    s.residual_height.enabled = true;
    const std::string data = f.text("data", "data/martin_moyce_1952_height_n2_2.csv");
    s.residual_height.origin_x = f.number("origin_x", 0.0);
    s.residual_height.column_width = f.positive("column_width", 1.0);
    s.residual_height.column_height = f.positive("column_height", 2.0);
    s.residual_height.tau_max = f.positive("tau_max", 3.0);
    f.finish();
    s.residual_height.reference = read_reference(base / data, f.path("data"));
    out["residual_height"] = f.resolved();
  }
  if (v.has("hydrostatic")) {
    JsonReader f(v.raw("hydrostatic"), v.path("hydrostatic"));
    s.hydrostatic.enabled = true;
    s.hydrostatic.depth = f.required_positive("depth");
    s.hydrostatic.settle_time = f.number("settle_time", 1.0);
    const auto range = f.numbers("x_range", 2, {s.container->lower_left().x, s.container->upper_right().x});
    s.hydrostatic.x_min = range[0];
    s.hydrostatic.x_max = range[1];
    f.finish();
    out["hydrostatic"] = f.resolved();
  }
  v.finish();
  top.set_resolved("validation", out);
}

void read_probes(Scenario& s, JsonReader& top, const std::string& where, const fs::path& base) {
  const json& probes = top.raw("probes");
  if (probes.is_null()) return;
  if (!probes.is_array()) throw InputError(where + "/probes", "must be an array", "write \"probes\": [{\"name\": \"P1\", \"point\": [x, y], \"radius\": r}]");
  json resolved = json::array();
  for (std::size_t i = 0; i < probes.size(); ++i) {
    const std::string pw = where + "/probes/" + std::to_string(i);
    SensorSpec spec = read_sensor(probes[i], pw, 2.0 * s.physics.h, s.physics.dx, "P" + std::to_string(i + 1));
    load_sensor_reference(spec, base, pw);
    spec.tangent = s.container->closest(spec.point).tangent;  // the wall does not move: once
    resolved.push_back(spec.resolved);
    s.probes.push_back(std::move(spec));
  }
  top.set_resolved("probes", resolved);
}

// Distance from `from` to the wall along the unit direction `dir`, by sphere tracing on the signed
// distance (a step of the distance to the nearest wall can never cross it). 0 if `from` is not
// strictly inside.
double distance_to_wall_along(const geometry::Container& c, geometry::Point2 from, geometry::Point2 dir) {
  const double limit = (c.upper_right() - c.lower_left()).norm();
  double t = 0.0;
  for (int k = 0; k < 1000 && t < limit; ++k) {
    const double d = c.signed_distance(from + dir * t);
    if (d <= 1e-9 * limit) return t;
    t += d;
  }
  return std::min(t, limit);
}

// The plane of face (axis, side) of a block, in the world frame (GateFace).
GateFace gate_of(const FluidBlock& blk, std::size_t b, int axis, int side) {
  GateFace gate;
  gate.block = b;
  gate.axis = axis;
  gate.side = side;
  gate.normal = blk.direction_to_world(axis == 0 ? geometry::Point2{double(side), 0.0} : geometry::Point2{0.0, double(side)});
  const geometry::Point2 on_face = side > 0 ? blk.max : blk.min;
  gate.offset = gate.normal.dot(blk.to_world(on_face));
  gate.gap = NAN;
  return gate;
}

// The fair start's gates. A block face gets a gate when the container does not hold it: the wall
// lies farther out along the face's outward normal than gate_gap_fraction × the block's extent
// across that face (largest gap over points along the face). The face looking up against gravity
// is the free surface and never gets one.
std::vector<GateFace> automatic_gates(const Scenario& s, double gap_fraction) {
  std::vector<GateFace> gates;
  const geometry::Point2 g{s.physics.gx, s.physics.gy};
  const double gmag = g.norm();
  for (std::size_t b = 0; b < s.fluid.size(); ++b) {
    const auto& blk = s.fluid[b];
    for (int axis = 0; axis < 2; ++axis)
      for (int side : {-1, 1}) {
        GateFace gate = gate_of(blk, b, axis, side);
        if (gmag > 0 && -gate.normal.dot(g) / gmag > 0.5) continue;  // the free surface
        const double position = axis == 0 ? (side > 0 ? blk.max.x : blk.min.x) : (side > 0 ? blk.max.y : blk.min.y);
        const double lo = axis == 0 ? blk.min.y : blk.min.x, hi = axis == 0 ? blk.max.y : blk.max.x;
        const double extent = axis == 0 ? blk.max.x - blk.min.x : blk.max.y - blk.min.y;
        double gap = 0.0;
        const int samples = 33;
        for (int k = 0; k < samples; ++k) {
          const double u = lo + (hi - lo) * (k + 0.5) / samples;
          const geometry::Point2 at = axis == 0 ? geometry::Point2{position, u} : geometry::Point2{u, position};
          gap = std::max(gap, distance_to_wall_along(*s.container, blk.to_world(at), gate.normal));
        }
        gate.gap = gap;
        if (gap > gap_fraction * extent) gates.push_back(gate);
      }
  }
  return gates;
}

const char* face_name(int axis, int side) { return axis == 0 ? (side > 0 ? "x_max" : "x_min") : (side > 0 ? "y_max" : "y_min"); }

void read_settle(Scenario& s, JsonReader& top) {
  JsonReader st(top.raw("settle"), top.path("settle"));
  // "auto" (the default): on when every block starts at rest under gravity — a column to be
  // released; a thrown blob cannot be held and starts as given.
  const json& mode = st.raw("enabled");
  bool at_rest = s.physics.gravity_magnitude() > 0;
  for (const auto& b : s.fluid) at_rest = at_rest && b.velocity.norm() == 0.0 && b.angular_velocity == 0.0;
  if (mode.is_null() || (mode.is_string() && mode.get<std::string>() == "auto")) s.settle.enabled = at_rest;
  else if (mode.is_boolean()) s.settle.enabled = mode.get<bool>();
  else throw InputError(st.path("enabled"), "must be true, false or \"auto\"", "omit it for auto (on when the fluid starts at rest under gravity)");
  const double H = s.physics.max_fall_height, c0 = s.physics.eos.c0;
  // Three times the critical damping time of the column's lowest acoustic mode (ω = π c0/(2H),
  // τ_c = 1/(2ω) = H/(π c0)): damping ratio 1/3 for that mode, so the slower settling of a
  // repulsive wall's standoff is not overdamped into a creep. Measured on the dam break (dx 0.02,
  // monaghan_kos, docs/core.md): τ_c releases at 0.55 s before the standoff has converged (W(0.1 s)
  // = 0.022 E0), 3τ_c converges by 0.30 s (0.018 E0), 10τ_c by 1.0 s (0.018 E0).
  s.settle.damping_time = st.positive("damping_time", 3.0 * H / (M_PI * c0));
  s.settle.kinetic_fraction = st.positive("kinetic_fraction", 1e-5);
  s.settle.min_time = st.number("min_time", 5.0 * s.settle.damping_time);
  s.settle.max_time = st.positive("max_time", 50.0 * s.settle.damping_time);
  s.settle.gate_gap_fraction = st.positive("gate_gap_fraction", 0.25);
  if (s.settle.min_time < 0 || s.settle.min_time > s.settle.max_time)
    throw InputError(st.path("min_time"), "must lie in [0, max_time]", "omit it (10 damping times) or lower it below settle.max_time");
  const json& gates = st.raw("gates");
  if (gates.is_null() || (gates.is_string() && gates.get<std::string>() == "auto")) {
    s.settle.gates = automatic_gates(s, s.settle.gate_gap_fraction);
  } else if (gates.is_array()) {
    for (std::size_t k = 0; k < gates.size(); ++k) {
      JsonReader gr(gates[k], st.path("gates") + "/" + std::to_string(k));
      const int block = gr.integer("block", 0);
      const std::string face = gr.choice("face", "x_max", {"x_min", "x_max", "y_min", "y_max"});
      gr.finish();
      if (block < 0 || static_cast<std::size_t>(block) >= s.fluid.size())
        throw InputError(gr.path("block"), "names no fluid block", "use an index below " + std::to_string(s.fluid.size()));
      const int axis = face[0] == 'x' ? 0 : 1, side = face.substr(2) == "max" ? 1 : -1;
      s.settle.gates.push_back(gate_of(s.fluid[block], static_cast<std::size_t>(block), axis, side));
    }
  } else {
    throw InputError(st.path("gates"), "must be \"auto\" or a list of {\"block\": i, \"face\": \"x_max\"}", "omit it for auto");
  }
  st.finish();
  json resolved = st.resolved();
  resolved["enabled"] = s.settle.enabled;
  json faces = json::array();
  for (const auto& g : s.settle.gates) {
    json f = {{"block", g.block}, {"face", face_name(g.axis, g.side)}, {"normal", {g.normal.x, g.normal.y}}, {"offset", g.offset}};
    if (std::isfinite(g.gap)) f["gap_to_wall"] = g.gap;
    faces.push_back(f);
  }
  resolved["gates"] = faces;
  top.set_resolved("settle", resolved);
}

}  // namespace

Scenario load_scenario(const fs::path& file, const std::vector<std::string>& overrides, const std::string& boundary_override) {
  Scenario s;
  s.file = file;
  const std::string where = file.string() + ": ";
  std::ifstream in(file);
  if (!in) throw InputError(file.string(), "cannot open the scenario file", "check the path");
  json doc;
  try {
    doc = json::parse(in, nullptr, true, /*ignore_comments=*/true);
  } catch (const json::parse_error& e) {
    throw InputError(file.string(), std::string("is not valid JSON: ") + e.what(), "fix the syntax at the byte position given");
  }
  if (!doc.is_object()) throw InputError(where + "/", "the scenario must be a JSON object", "start the file with {");
  // Overrides of boundary.params are meant for the boundary that runs (also under --boundary X,
  // where the file's own params, written for another plugin, are dropped): keep them apart.
  std::vector<std::string> general, param_overrides;
  for (const auto& o : overrides) {
    const std::string prefix = "boundary.params.";
    if (o.rfind(prefix, 0) == 0) param_overrides.push_back(o.substr(prefix.size()));
    else general.push_back(o);
  }
  apply_overrides(doc, general, file.string());
  json set_params = json::object();
  apply_overrides(set_params, param_overrides, file.string());
  const fs::path base = file.parent_path();

  JsonReader top(doc, where);
  s.name = top.text("name", file.stem().string());
  s.description = top.text("description", "");
  top.text("documentation", "");  // free text explaining the case (sources, choices)

  // Container (geometry/ validates its own keys).
  if (!top.has("container")) throw InputError(where + "/container", "is required", "add e.g. \"container\": {\"type\": \"box\", \"width\": 4, \"height\": 3}");
  s.container = geometry::Container::from_json(top.raw("container"), top.path("container"));
  top.set_resolved("container", s.container->describe());

  // Resolution.
  JsonReader res(top.raw("resolution"), top.path("resolution"));
  s.physics.dx = res.required_positive("dx");
  const double h_over_dx = res.in_range("h_over_dx", 1.3, 1.0, 3.0, "", "1.3 (PySPH, DualSPHysics) to 2; below 1 a particle has too few neighbours");
  res.finish();
  top.set_resolved("resolution", res.resolved());
  s.physics.h = h_over_dx * s.physics.dx;

  read_fluid(s, top, where);

  // Physics.
  JsonReader ph(top.raw("physics"), top.path("physics"));
  // Admissible ranges (docs/scenario.md): wide enough for any weakly compressible case, narrow
  // enough that a typo (1e300, a sign) is refused before it hangs or blows up the run.
  s.physics.eos.rho0 = ph.in_range("rho0", 1000.0, 1e-3, 1e5, "kg/m³", "1000 for water");
  const auto g = ph.numbers("gravity", 2, {0.0, -9.81});
  for (int k = 0; k < 2; ++k)
    if (!(std::abs(g[k]) <= 1000.0))
      throw InputError(ph.path("gravity") + "/" + std::to_string(k), "must lie in [-1000, 1000] m/s², got " + nlohmann::json(g[k]).dump(),
                       "[0, -9.81] for Earth");
  s.physics.gx = g[0];
  s.physics.gy = g[1];
  s.physics.eos.gamma = ph.in_range("gamma", 7.0, 1.0, 10.0, "", "7 for water (Batchelor 1967; Monaghan 1994)");
  const double c0_given = ph.in_range("c0", 0.0, 0.0, 1e5, "m/s", "omit it (0) for c0 = c0_factor·√(2 g H)");
  const double c0_factor = ph.in_range("c0_factor", 10.0, 1.0, 1000.0, "",
                                       "10 (Mach ≈ 0.1: density within ~1 %, Monaghan 1994)");
  s.physics.kernel.type = kernel_type(ph.choice("kernel", "wendland_c2", {"wendland_c2", "cubic_spline"}));
  s.physics.kernel.h = s.physics.h;
  s.physics.alpha = ph.in_range("alpha", 0.1, 0.0, 10.0, "", "alpha ≈ 0.01–0.1 for water");
  s.physics.beta = ph.in_range("beta", 0.0, 0.0, 10.0, "", "beta = 0 for water, 2 alpha for shocks (Monaghan 1992)");
  s.physics.eta_factor = ph.in_range("eta_factor", 0.1, 1e-6, 1.0, "", "0.1 (Monaghan 1992: ϕ = 0.1 h)");
  s.physics.delta_sph = ph.in_range("delta_sph", 0.0, 0.0, 1.0, "", "0 (off) or ≈ 0.1 (Molteni & Colagrossi 2009)");
  s.physics.delta_hydrostatic = ph.choice("delta_sph_variant", "molteni_colagrossi", {"molteni_colagrossi", "fourtakas"}) == "fourtakas";
  s.hydrostatic_initial_density = ph.boolean("hydrostatic_initial_density", true);

  // Highest fluid point above the container's lowest point: the fall height H.
  const geometry::Point2 gvec{s.physics.gx, s.physics.gy};
  const double gmag = std::max(1e-12, gvec.norm());
  const double lowest = s.container->lowest_height(gvec);
  double hmax = 0.0;
  for (const auto& b : s.fluid)
    for (const geometry::Point2 corner : b.world_corners()) hmax = std::max(hmax, -(gvec.dot(corner)) / gmag - lowest);
  s.physics.max_fall_height = std::max(hmax, s.physics.dx);
  s.physics.delta_reference_height = lowest + s.physics.max_fall_height;
  s.physics.eos.c0 = c0_given > 0 ? c0_given : c0_factor * std::sqrt(2.0 * gmag * s.physics.max_fall_height);
  if (gmag < 1e-12 && c0_given <= 0)
    throw InputError(ph.path("c0"), "cannot be derived without gravity", "set physics.c0 explicitly for a case without gravity");
  ph.finish();
  json phys = ph.resolved();
  phys["c0_used"] = s.physics.eos.c0;
  phys["h"] = s.physics.h;
  top.set_resolved("physics", phys);
  s.physics.fluid_mass = s.physics.eos.rho0 * s.physics.dx * s.physics.dx;

  // Time.
  JsonReader t(top.raw("time"), top.path("time"));
  s.time.end = t.required_positive("end");
  s.time.cfl = t.in_range("cfl", 0.25, 1e-6, 1.0, "", "0.25; the dam break turns unstable between 0.30 and 0.35 (docs/performance.md)");
  s.time.force_factor = t.in_range("force_factor", 0.25, 1e-6, 100.0, "", "0.25 (a large value switches the force criterion off)");
  s.time.output_interval = t.positive("output_interval", std::max(s.time.end / 40.0, 1e-6));
  s.time.series_interval = t.positive("series_interval", std::max(s.time.end / 400.0, 1e-7));
  s.time.max_steps = static_cast<std::int64_t>(t.positive("max_steps", 5.0e7));
  s.time.sort_every = t.integer("sort_every", 25);
  s.time.checkpoint_at = t.number("checkpoint_at", -1.0);
  s.time.dt_floor_fraction = t.positive("dt_floor_fraction", 1e-3);
  if (s.time.dt_floor_fraction >= 1.0)
    throw InputError(t.path("dt_floor_fraction"), "must lie in (0, 1), got " + std::to_string(s.time.dt_floor_fraction),
                     "omit it (1e-3: the run stops when dt falls below a thousandth of its first value)");
  t.finish();
  top.set_resolved("time", t.resolved());
  if (s.time.cfl > 1.0) throw InputError(t.path("cfl"), "a Courant number above 1 is unstable", "use 0.1–0.3");
  read_settle(s, top);

  // Boundary choice.
  JsonReader bd(top.raw("boundary"), top.path("boundary"));
  const std::string named = bd.text("name", "");  // no default: the core names no treatment
  const json& params = bd.raw("params");
  const json& by_plugin = bd.raw("params_by_plugin");
  bd.finish();
  if (!by_plugin.is_null() && !by_plugin.is_object())
    throw InputError(bd.path("params_by_plugin"), "must be an object {plugin name: {params}}", "write \"params_by_plugin\": {\"lennard_jones\": {\"p1\": 12}}");
  s.boundary_name = boundary_override.empty() ? named : boundary_override;
  json chosen = json::object();
  if (by_plugin.is_object() && by_plugin.contains(s.boundary_name)) chosen = by_plugin.at(s.boundary_name);
  if (s.boundary_name == named && params.is_object()) chosen.update(params);
  chosen.update(set_params);
  if (!params.is_null() && !params.is_object()) throw InputError(bd.path("params"), "must be an object", "write \"params\": {\"name\": value}");
  s.boundary_params = chosen;
  top.set_resolved("boundary", {{"name", s.boundary_name}, {"params", chosen}});

  // Explicit plugin libraries.
  const json& plugins = top.raw("plugins");
  if (!plugins.is_null()) {
    if (!plugins.is_array()) throw InputError(top.path("plugins"), "must be an array of library paths", "write \"plugins\": [\"path/to/libwallbench_x.so\"]");
    for (std::size_t i = 0; i < plugins.size(); ++i) {
      if (!plugins[i].is_string()) throw InputError(top.path("plugins") + "/" + std::to_string(i), "must be a string path", "quote the path");
      fs::path p = plugins[i].get<std::string>();
      if (!p.is_absolute()) p = base / p;
      if (!fs::exists(p))
        throw InputError(top.path("plugins") + "/" + std::to_string(i), "plugin library " + p.string() + " does not exist",
                         "give the path of a built plugin (relative paths start at the scenario's folder)");
      s.plugin_files.push_back(p);
    }
  }

  read_probes(s, top, where, base);
  read_validation(s, top, where, base);
  s.symmetric = top.boolean("symmetric", false);
  const json& cmp = top.raw("compare");
  if (!cmp.is_null()) {
    if (!cmp.is_object()) throw InputError(top.path("compare"), "must be an object", "see docs/scenario.md");
    s.compare = cmp;
  }
  top.finish();
  s.resolved = top.resolved();
  return s;
}

}  // namespace wallbench
