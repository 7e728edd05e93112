// Tables of `wallbench compare`. The metric definitions are the contract in docs/metrics.md;
// docs/metrics.md explains them at length, the legend here in one line each.
#include "wallbench/driver/report.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <stdexcept>

namespace wallbench::driver {

namespace {

enum class Kind { Text, Int, Rel, Err, Seconds, Rate, MB };

struct Column {
  std::string key;      // CSV header (stable, machine-readable)
  std::string header;   // markdown header (short)
  std::string pointer;  // JSON pointer into the row
  Kind kind;
  std::string legend;  // definition and unit, for the markdown legend
  // A paired figure shown in the same markdown cell as "value / value2" (e.g. simulation / experiment);
  // the CSV has it as a column of its own, key2. Empty: a single figure.
  std::string pointer2 = {};
  std::string key2 = {};
};

std::string fmt(const char* f, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, f, v);
  return buf;
}

std::string format_cell(const nlohmann::json* v, Kind kind, bool full_precision) {
  if (!v || v->is_null()) return full_precision ? "" : "–";
  if (v->is_string()) return v->get<std::string>();
  if (v->is_boolean()) return v->get<bool>() ? "true" : "false";
  if (!v->is_number()) return v->dump();
  const double x = v->get<double>();
  if (!std::isfinite(x)) return x != x ? "nan" : (x > 0 ? "inf" : "-inf");
  if (full_precision) {
    if (v->is_number_integer()) return std::to_string(v->get<long long>());
    return fmt("%.9g", x);
  }
  switch (kind) {
    case Kind::Int:
      return v->is_number_integer() ? std::to_string(v->get<long long>()) : fmt("%.0f", x);
    case Kind::Rel:
      return x == 0.0 ? "0" : fmt("%+.2e", x);
    case Kind::Err:
      return fmt("%.3f", x);
    case Kind::Seconds:
      return x < 10 ? fmt("%.2f", x) : fmt("%.1f", x);
    case Kind::Rate:
      return format_number(x, 3);
    case Kind::MB:
      return fmt("%.0f", x);
    case Kind::Text:
      break;
  }
  return fmt("%g", x);
}

std::string csv_escape(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string out = "\"";
  for (char c : s) out += (c == '"') ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

std::string md_escape(std::string s) {
  std::string out;
  for (char c : s) out += (c == '|') ? std::string("\\|") : std::string(1, c);
  return out;
}

bool has_figure(const nlohmann::json& row, const std::string& pointer) {
  if (pointer.empty()) return false;
  const auto* v = find_value(row, pointer);
  return v && !v->is_null();
}

bool any_row_has(const std::vector<nlohmann::json>& rows, const std::string& pointer) {
  for (const auto& r : rows)
    if (has_figure(r, pointer)) return true;
  return false;
}

bool any_row_has(const std::vector<nlohmann::json>& rows, const Column& c) {
  return any_row_has(rows, c.pointer) || any_row_has(rows, c.pointer2);
}

// Every column a table can show, defined once (key, header, JSON pointer, format, legend). The
// per-probe columns are made by probe_columns() below, from the same pattern for every probe.
const std::vector<Column>& column_catalogue() {
  static const std::vector<Column> all = {
      {"boundary", "boundary", "/boundary", Kind::Text, "the wall treatment (plugin name)"},
      {"status", "status", "/status", Kind::Text,
       "ok | unbalanced (reached its end time, but |energy residual| exceeded time.energy_residual_bound: not a result) | "
       "diverged (the run stopped on a blown-up state) | timeout (killed after --case-timeout) | "
       "crashed (signal) | failed (error exit, see log.txt)"},
      {"fluid_particles", "fluid", "/fluid_particles", Kind::Int, "number of fluid particles"},
      {"wall_particles", "wall", "/wall_particles", Kind::Int, "number of wall particles (0 for force-only walls)"},
      {"steps", "steps", "/steps", Kind::Int, "time steps taken"},
      {"wall_seconds", "wall s", "/wall_seconds", Kind::Seconds, "wall-clock time of the run (s)"},
      {"particle_steps_per_second", "p-steps/s", "/particle_steps_per_second", Kind::Rate,
       "fluid particles x steps / wall seconds (1/s), higher is cheaper"},
      {"peak_memory_mb", "mem MB", "/peak_memory_mb", Kind::MB, "peak resident memory of the run (MB)"},
      // ---- penetration: after the constraint stage (escaped, out max, out end) and before it
      {"escaped_total", "escaped", "/penetration/escaped_total", Kind::Int,
       "distinct fluid particles that were ever outside the container, checked every step AFTER the plugin's "
       "constraint stage (what the wall finally let through; particles)"},
      {"crossings", "crossings", "/penetration/crossings", Kind::Int,
       "particle-steps that ended outside the container BEFORE the plugin's constraint stage (a particle "
       "outside at the end of 3 steps counts 3): what the integrator and the wall forces let through, "
       "whether or not a constraint then returned it (particle-steps)"},
      {"crossed_particles", "crossed", "/penetration/crossed_particles", Kind::Int,
       "distinct fluid particles that ended at least one step outside BEFORE the constraint stage (particles)"},
      {"max_depth_over_dx", "depth/dx", "/penetration/max_depth_over_dx", Kind::Err,
       "deepest distance behind the wall that a fluid particle reached BEFORE the constraint stage, divided "
       "by the spacing dx (0: none crossed) (1)"},
      {"outside_max", "out max", "/penetration/outside_max", Kind::Int,
       "largest number of fluid particles outside at one time (after the constraint stage)"},
      {"outside_final", "out end", "/penetration/outside_final", Kind::Int,
       "fluid particles outside at the end (after the constraint stage)"},
      {"mass_rel", "mass drift", "/drift/mass_rel", Kind::Rel, "(M_end - M_0)/M_0, total fluid mass (1)"},
      // ---- energy ledger
      {"energy_mech_rel", "E drift", "/drift/energy_mech_rel", Kind::Rel,
       "(K + Φ + U - E0)/E0 at the end: kinetic + potential + internal energy change (1)"},
      {"energy_residual_rel", "E residual", "/drift/energy_residual_rel", Kind::Rel,
       "(K + Φ + U + D - W - E0)/E0 at the end: energy created (+) or destroyed (-) without accounting, "
       "D = viscous dissipation, W = W_force + W_constr the wall work (1)"},
      {"energy_residual_max_rel", "E res max", "/drift/energy_residual_max_rel", Kind::Rel,
       "largest |K + Φ + U + D - W - E0|/E0 over the run (1)"},
      {"wall_work_force_rel", "W_force", "/drift/wall_work_force_rel", Kind::Rel,
       "wall work of forces, / E0 at the end: time integral of the power of the wall's accelerations and "
       "density rates on the fluid (wall particles in the sums and wall terms), booked by the core; < 0: "
       "the wall took energy out of the fluid (1)"},
      {"wall_work_constraint_rel", "W_constr", "/drift/wall_work_constraint_rel", Kind::Rel,
       "wall work of the constraint stage, / E0 at the end: the change of K + Φ made by the plugin's "
       "position/velocity corrections, summed over the steps (0 for plugins without a constraint) (1)"},
      {"early_wall_work_rel", "W 0.1 s", "/fair_start/early/wall_work_rel", Kind::Rel,
       "wall work W_force + W_constr from the release to t = 0.1 s, / E0 (summary fair_start.early): how "
       "much of the wall work is the start-up transient (1)"},
      {"momentum_x_rel", "Px drift", "/drift/momentum_x_rel", Kind::Rel,
       "horizontal momentum at the end, P_x / (M √(g H)), M fluid mass, H fall height (1); the "
       "scenario is symmetric, so P_x should stay 0"},
      // ---- resolution study
      {"dx", "dx (m)", "/driver/dx", Kind::Rate, "initial fluid particle spacing (m)"},
      {"order_energy_residual", "E res order", "/driver/order_energy_residual", Kind::Err,
       "observed order of the energy residual against the next coarser spacing, ln(|e_coarse|/|e|)/ln(dx_coarse/dx); "
       "the time integration alone would give ~2 at fixed CFL (1)"},
      {"order_energy_mech", "E drift order", "/driver/order_energy_mech", Kind::Err,
       "observed order of the mechanical-energy loss against the next coarser spacing (the artificial viscosity's "
       "dissipation, which shrinks with h at a rate set by the flow) (1)"},
      // ---- surge front against Martin & Moyce (1952)
      {"surge_front_rms_error_Z", "front rms", "/validation/surge_front/rms_error_Z", Kind::Err,
       "RMS of Z_sim - Z_M&M, Z = x_front/a, over the Martin & Moyce points with T = t√(n²g/a) ≤ T_max, "
       "no time shift (1)"},
      {"surge_front_max_error_Z", "front max", "/validation/surge_front/max_error_Z", Kind::Err,
       "largest |Z_sim - Z_M&M| over the same points, no time shift (1)"},
      {"surge_front_time_shift_T", "front shift T", "/validation/surge_front/time_shift_T", Kind::Err,
       "best-fit time shift s (T units) minimising the RMS of Z_sim(T - s) - Z_M&M; s > 0: the simulated "
       "front is AHEAD of the experiment (1)"},
      {"surge_front_rms_error_Z_shifted", "front rms@shift", "/validation/surge_front/rms_error_Z_shifted", Kind::Err,
       "RMS of Z_sim(T - s) - Z_M&M after that shift: the error of the front's shape once the start-up "
       "offset is removed (1)"},
      {"surge_front_slope_dZdT", "front dZ/dT sim / M&M", "/validation/surge_front/slope_dZdT", Kind::Err,
       "front speed: least-squares slope dZ/dT of the simulated front / of the Martin & Moyce points, over "
       "the points' window (1)",
       "/validation/surge_front/slope_dZdT_reference", "surge_front_slope_dZdT_reference"},
      {"residual_height_rms_error_H", "height rms", "/validation/residual_height/rms_error_H", Kind::Err,
       "RMS of H_sim - H_M&M, H = η/(n²a) residual column height, vs τ = t√(g/a), M&M table 6 (1)"},
      // ---- hydrostatic tank: the field (interior fit) and, apart, the row next to the wall
      {"hydrostatic_intercept_rel_error", "p intercept err", "/validation/hydrostatic_field/intercept_rel_error", Kind::Rel,
       "a/(ρ0 g η) - 1, a the intercept of p = a + b z fitted to the interior particles (more than 2h "
       "from every wall and from the free surface, in x_range), η the free-surface height, time-averaged "
       "after settle_time (1)"},
      {"hydrostatic_slope_rel_error", "p slope err", "/validation/hydrostatic_field/slope_rel_error", Kind::Rel,
       "-b/(ρ0 g) - 1 for the slope b of the same interior fit (1)"},
      {"hydrostatic_wall_load_rel_error", "wall-load err", "/validation/hydrostatic_field/wall_load_rel_error", Kind::Rel,
       "F·(-ĝ)/(M g) - 1: the walls' total force on the fluid along -g against the fluid's weight (1)"},
      {"hydrostatic_near_wall_row_anomaly", "row-1 anomaly", "/validation/hydrostatic_field/near_wall_row_anomaly", Kind::Rel,
       "p_row/(ρ0 g (η - z_row)) - 1 for the FIRST particle row next to the bottom wall only (within dx/2 of "
       "the lowest particle): the wall treatment's pressure in its contact row, not the field (the field is "
       "p intercept err and p slope err) (1)"},
      {"spurious_velocity", "v_spurious", "/validation/spurious_velocity/max_over_sqrt_gH", Kind::Rel,
       "largest fluid speed / √(gH) in a tank that should stay at rest (1)"},
      // ---- free standing wave: the first sloshing mode against linear theory (docs/metrics.md)
      {"standing_wave_period_rel_error", "T err", "/validation/standing_wave/period_rel_error", Kind::Rel,
       "T_sim/T_lin - 1: the first mode's period, a damped sinusoid fitted to the fluid's horizontal momentum, "
       "against T_lin = 2π/√(g k tanh k h), k = π/L (negative: the wave runs fast) (1)"},
      {"standing_wave_decay_rate", "decay 1/s", "/validation/standing_wave/decay_rate_per_s", Kind::Rel,
       "γ of the same fit: the amplitude decays as e^(-γ t) (1/s)"},
      {"standing_wave_decay_ratio", "decay / 2νk²", "/validation/standing_wave/decay_ratio", Kind::Rel,
       "γ against the free-slip viscous decay 2νk² with the artificial viscosity's ν = α h c0/8 (Monaghan 2005); "
       "no-slip walls add boundary-layer damping, so above 1 is expected for wall-particle methods (1)"},
      {"standing_wave_fit_rms", "T fit rms", "/validation/standing_wave/fit_rms_rel", Kind::Rel,
       "RMS of the fit's residual / its amplitude: large when the signal is not one damped mode (1)"},
      // ---- moving walls (docs/metrics.md "Wall loads", "Accelerating tank", "Forced sloshing")
      {"accel_slope_rel_error", "slope err", "/validation/accelerating_tank/slope_rel_error", Kind::Rel,
       "(s - s_exp)/|s_exp|: the free surface's slope through the surface probes in the tank's frame, averaged over the window, "
       "against -a_x/(g + a_y) (1)"},
      {"accel_pressure_gradient_rel_error", "∇p err", "/validation/accelerating_tank/pressure_gradient_rel_error", Kind::Rel,
       "|G - ρ0(g - a)| / |ρ0(g - a)|: the interior pressure gradient (a plane fitted to the particles 2h from walls and surface) (1)"},
      {"forced_sloshing_peak_ratio", "η peak sim/lin", "/validation/forced_sloshing/peak_ratio", Kind::Rel,
       "the largest elevation at the forced-sloshing probe over linear theory's (1)"},
      {"forced_sloshing_rms_error_rel", "η rms/peak", "/validation/forced_sloshing/rms_error_rel", Kind::Rel,
       "RMS of η - η_lin at the probe over linear theory's peak (1)"},
      {"forced_sloshing_natural_period_rel_error", "T1 err", "/validation/forced_sloshing/natural_period_rel_error", Kind::Rel,
       "T1_fit/T1_lin - 1: the free mode's period fitted to the forced response, against 2π/√(g k tanh k h) (1)"},
      {"drive_work_rel", "W_drive/E0", "/moving_walls/drive_work_rel", Kind::Rel,
       "the work the moving wall's drive did on the fluid, ∫ Σ m a_wall·v_wall dt, / E0 (part of W_force) (1)"},
      {"wall_work_own_frame_rel", "W_own/E0", "/moving_walls/wall_work_own_frame_rel", Kind::Rel,
       "(W_force - W_drive)/E0: the wall's work in its own frame, ~0 for a wall that neither creates nor destroys energy (1)"},
      {"relative_speed_max", "|v-v_w| max", "/moving_walls/relative_speed_max", Kind::Rel,
       "the fluid's largest speed relative to the container's rigid motion over the run: the spurious speed of a tank moving "
       "with its water (m/s)"},
      {"container_fx_abs_max", "|Fx| max", "/moving_walls/container_fx_abs_max", Kind::Rel,
       "the largest |horizontal force| of the fluid on the container (N per m)"},
      {"wavemaker_H_rel_error", "H err", "/validation/wavemaker/H_rel_error", Kind::Rel,
       "H/H_lin - 1 at the first probe: the wave height (least-squares first harmonic over the window) against linear "
       "wavemaker theory's H/S times the stroke (1)"},
      {"wavemaker_H_second_over_first", "H2/H1", "/validation/wavemaker/H_second_over_first", Kind::Rel,
       "the wave height at the second probe over the first's: 1 for an undamped wave, below it the scheme's damping (1)"},
      {"wavemaker_wavelength_rel_error", "λ err", "/validation/wavemaker/wavelength_rel_error", Kind::Rel,
       "λ/λ_lin - 1: the wavelength from the phase lag between the two probes against ω² = g k tanh kh (1)"},
      // ---- the plugin's own facts
      {"n_used", "n_used", "/boundary_summary/fitted_shape/n", Kind::Int,
       "exponent n of the 2nP well that catenary_2np fitted to, and used as, a container that is not a 2nP "
       "well (boundary_summary.fitted_shape.n; – for every other plugin) (1)"},
  };
  return all;
}

// The columns of one pressure probe: RMS against the experiment, the first peak (value and T)
// beside the experiment's, and the largest value.
std::vector<Column> probe_columns(const std::string& name) {
  const std::string at = "/validation/probes/" + name + "/";
  return {
      {"probe_" + name + "_rms_error_over_rhogH", name + " rms/ρgH", at + "rms_error_over_rhogH", Kind::Err,
       "RMS of p/(ρgH) at probe " + name +
           " minus the experiment's, at the experiment's points T = t√(g/H) "
           "in the impact window (1)"},
      {"probe_" + name + "_first_peak_p_over_rhogH", name + " peak/ρgH sim / exp", at + "first_peak_p_over_rhogH", Kind::Err,
       "first pressure peak at probe " + name +
           ", p/(ρgH): the largest value within ΔT = 0.5 after the "
           "arrival (first T with p/(ρgH) > 0.1), simulation / experiment (the same rule for both) (1)",
       at + "reference_first_peak_p_over_rhogH", "probe_" + name + "_reference_first_peak_p_over_rhogH"},
      {"probe_" + name + "_first_peak_T", name + " peak T sim / exp", at + "first_peak_T", Kind::Err,
       "T = t√(g/H) of that first peak, simulation / experiment (1)", at + "reference_first_peak_T",
       "probe_" + name + "_reference_first_peak_T"},
      {"probe_" + name + "_max_p_over_rhogH", "p_max " + name + "/ρgH", at + "max_p_over_rhogH", Kind::Err,
       "largest pressure at probe " + name + " over the run, divided by ρgH (1)"},
  };
}

std::vector<Column> columns(std::initializer_list<const char*> keys) {
  std::vector<Column> out;
  for (const char* k : keys) {
    const auto& all = column_catalogue();
    const auto it = std::find_if(all.begin(), all.end(), [&](const Column& c) { return c.key == k; });
    if (it == all.end()) throw std::logic_error(std::string("report: no column '") + k + "'");
    out.push_back(*it);
  }
  return out;
}

// Appends the columns of `keys` that some row has a figure for.
void add_present(std::vector<Column>& cols, const std::vector<nlohmann::json>& rows, std::initializer_list<const char*> keys) {
  for (const auto& c : columns(keys))
    if (any_row_has(rows, c)) cols.push_back(c);
}

// The keys of the object at `pointer` in any row (the pressure probes, the wall bodies).
std::set<std::string> keys_in_any_row(const std::vector<nlohmann::json>& rows, const std::string& pointer) {
  std::set<std::string> keys;
  for (const auto& r : rows) {
    const auto* o = find_value(r, pointer);
    if (o && o->is_object())
      for (auto it = o->begin(); it != o->end(); ++it) keys.insert(it.key());
  }
  return keys;
}
std::set<std::string> probe_names(const std::vector<nlohmann::json>& rows) { return keys_in_any_row(rows, "/validation/probes"); }

// The columns of the comparison table, in order. The figures that not every summary has (newer
// penetration and energy figures, validation, momentum, the plugin's own facts) appear only when
// some row has them.
std::vector<Column> comparison_columns(const std::vector<nlohmann::json>& rows, bool symmetric) {
  std::vector<Column> cols = columns({"boundary", "status", "fluid_particles", "wall_particles", "steps", "wall_seconds",
                                      "particle_steps_per_second", "peak_memory_mb", "escaped_total"});
  add_present(cols, rows, {"crossings", "crossed_particles", "max_depth_over_dx"});
  cols.push_back(columns({"outside_max"}).front());
  cols.push_back(columns({"outside_final"}).front());
  cols.push_back(columns({"mass_rel"}).front());
  cols.push_back(columns({"energy_mech_rel"}).front());
  cols.push_back(columns({"energy_residual_rel"}).front());
  add_present(cols, rows, {"energy_residual_max_rel", "wall_work_force_rel", "wall_work_constraint_rel", "early_wall_work_rel"});
  bool sym = symmetric;
  for (const auto& r : rows) sym = sym || (r.contains("symmetric") && r["symmetric"].is_boolean() && r["symmetric"].get<bool>());
  if (sym) cols.push_back(columns({"momentum_x_rel"}).front());
  add_present(cols, rows,
              {"surge_front_rms_error_Z",
               "surge_front_max_error_Z",
               "surge_front_time_shift_T",
               "surge_front_rms_error_Z_shifted",
               "surge_front_slope_dZdT",
               "residual_height_rms_error_H",
               "hydrostatic_intercept_rel_error",
               "hydrostatic_slope_rel_error",
               "hydrostatic_wall_load_rel_error",
               "hydrostatic_near_wall_row_anomaly",
               "spurious_velocity",
               "standing_wave_period_rel_error",
               "standing_wave_decay_rate",
               "standing_wave_decay_ratio",
               "standing_wave_fit_rms",
               "accel_slope_rel_error",
               "accel_pressure_gradient_rel_error",
               "forced_sloshing_peak_ratio",
               "forced_sloshing_rms_error_rel",
               "forced_sloshing_natural_period_rel_error",
               "drive_work_rel",
               "wall_work_own_frame_rel",
               "relative_speed_max",
               "container_fx_abs_max",
               "wavemaker_H_rel_error",
               "wavemaker_H_second_over_first",
               "wavemaker_wavelength_rel_error"});
  for (const auto& name : keys_in_any_row(rows, "/moving_walls/bodies")) {
    const Column c{"body_" + name + "_fx_abs_max", name + " |Fx| max", "/moving_walls/bodies/" + name + "/fx_abs_max", Kind::Rel,
                   "the largest |horizontal force| of the fluid on wall body " + name + " (N per m; docs/metrics.md \"Wall loads\")"};
    if (any_row_has(rows, c)) cols.push_back(c);
  }
  for (const auto& name : probe_names(rows))
    for (const auto& c : probe_columns(name))
      if (any_row_has(rows, c)) cols.push_back(c);
  add_present(cols, rows, {"n_used"});
  return cols;
}

std::string pointer_escape(const std::string& key) {
  std::string out;
  for (char c : key) out += c == '~' ? std::string("~0") : c == '/' ? std::string("~1") : std::string(1, c);
  return out;
}

// One column per swept key, in --sweep order, right after the boundary (docs/compare.md "Sweeps").
std::vector<Column> sweep_columns(const std::vector<CaseResult>& results) {
  std::vector<Column> cols;
  for (const auto& r : results)
    for (const auto& v : r.spec.sweep) {
      if (std::any_of(cols.begin(), cols.end(), [&](const Column& c) { return c.key == v.key; })) continue;
      cols.push_back({v.key, v.name, "/driver/sweep/" + pointer_escape(v.key), Kind::Text,
                      "swept value of the scenario key " + v.key + " (--sweep); – where the key does not apply to the plugin"});
    }
  return cols;
}

void insert_after_boundary(std::vector<Column>& cols, const std::vector<Column>& extra) {
  cols.insert(cols.begin() + 1, extra.begin(), extra.end());
}

void write_csv(const std::filesystem::path& file, const std::vector<Column>& cols, const std::vector<nlohmann::json>& rows,
               const std::vector<std::string>& extra_keys) {
  std::ofstream out(file);
  bool first = true;
  for (const auto& c : cols) {
    out << (first ? "" : ",") << c.key;
    if (!c.pointer2.empty()) out << "," << c.key2;
    first = false;
  }
  for (const auto& k : extra_keys) out << "," << k;
  out << "\n";
  for (const auto& r : rows) {
    first = true;
    for (const auto& c : cols) {
      out << (first ? "" : ",") << csv_escape(format_cell(find_value(r, c.pointer), c.kind, true));
      if (!c.pointer2.empty()) out << "," << csv_escape(format_cell(find_value(r, c.pointer2), c.kind, true));
      first = false;
    }
    for (const auto& k : extra_keys) out << "," << csv_escape(format_cell(find_value(r, "/driver/" + k), Kind::Text, true));
    out << "\n";
  }
}

std::string markdown_cell(const nlohmann::json& row, const Column& c) {
  std::string cell = format_cell(find_value(row, c.pointer), c.kind, false);
  if (!c.pointer2.empty()) cell += " / " + format_cell(find_value(row, c.pointer2), c.kind, false);
  return md_escape(cell);
}

std::string markdown_table(const std::vector<Column>& cols, const std::vector<nlohmann::json>& rows) {
  std::ostringstream md;
  md << "|";
  for (const auto& c : cols) md << " " << md_escape(c.header) << " |";
  md << "\n|";
  for (const auto& c : cols) md << (c.kind == Kind::Text ? ":---|" : "---:|");
  md << "\n";
  for (const auto& r : rows) {
    md << "|";
    for (const auto& c : cols) md << " " << markdown_cell(r, c) << " |";
    md << "\n";
  }
  return md.str();
}

std::string legend(const std::vector<Column>& cols) {
  std::ostringstream md;
  md << "\nLegend (definitions: docs/metrics.md):\n\n";
  for (const auto& c : cols) md << "- **" << c.header << "**: " << c.legend << "\n";
  md << "- **–**: not measured (the run did not produce the figure, e.g. it timed out or crashed)\n";
  return md.str();
}

std::string context_line(const ComparisonContext& ctx) {
  std::ostringstream s;
  s << "Scenario `" << ctx.scenario_name << "` (" << ctx.scenario_path << "), dx = " << format_number(ctx.dx, 4)
    << " m, t_end = " << format_number(ctx.t_end, 4) << " s";
  if (!ctx.sets.empty()) {
    s << ", overrides:";
    for (const auto& x : ctx.sets) s << " `" << x << "`";
  }
  if (!ctx.sweeps.empty()) {
    s << ", sweeps:";
    for (const auto& x : ctx.sweeps) s << " `" << x << "`";
  }
  if (ctx.ranks > 1)
    s << "; over " << ctx.ranks << " MPI ranks, one case at a time each, ";
  else
    s << "; " << ctx.jobs << " case(s) at a time, ";
  s << ctx.threads_per_case << " thread(s) each.\n";
  return s.str();
}

}  // namespace

std::string CaseSpec::label() const {
  if (sweep.empty()) return boundary;
  std::string s = boundary + "[";
  for (std::size_t k = 0; k < sweep.size(); ++k)
    s += (k ? "," : "") + sweep[k].name + "=" + (sweep[k].value.is_string() ? sweep[k].value.get<std::string>() : sweep[k].value.dump());
  return s + "]";
}

const nlohmann::json* find_value(const nlohmann::json& row, const std::string& pointer) {
  try {
    nlohmann::json::json_pointer p(pointer);
    if (!row.contains(p)) return nullptr;
    return &row.at(p);
  } catch (const std::exception&) {
    return nullptr;
  }
}

std::string format_number(double v, int significant) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*g", significant, v);
  return buf;
}

nlohmann::json case_row(const CaseResult& r) {
  nlohmann::json row = r.summary.is_object() ? r.summary : nlohmann::json::object();
  if (row.contains("status") && row["status"] != r.status) row["run_status"] = row["status"];
  row["boundary"] = r.spec.boundary;
  row["status"] = r.status;
  row["driver"] = {{"exit_code", r.exit_code},
                   {"signal", r.signal},
                   {"note", r.note},
                   {"log", (r.spec.out_dir / "log.txt").string()},
                   {"run_dir", r.spec.out_dir.string()},
                   {"elapsed_s", r.elapsed_s},
                   {"timeout_s", r.spec.timeout_s},
                   {"threads", r.spec.threads},
                   {"level", r.spec.level},
                   {"dx", r.spec.dx}};
  if (!r.spec.sweep.empty()) {
    nlohmann::json sweep = nlohmann::json::object();
    for (const auto& v : r.spec.sweep) sweep[v.key] = v.value;
    row["driver"]["sweep"] = sweep;
    row["driver"]["label"] = r.spec.label();
  }
  if (!r.spec.scenario.empty()) row["driver"]["scenario"] = r.spec.scenario;
  return row;
}

std::string write_comparison_tables(const std::filesystem::path& dir, const ComparisonContext& ctx,
                                    const std::vector<CaseResult>& results) {
  std::vector<nlohmann::json> rows, all;
  for (const auto& r : results) {
    all.push_back(case_row(r));
    if (r.finished()) rows.push_back(all.back());
  }
  // comparison.json: the list of summaries (docs/compare.md), each with the driver's status; cases stopped
  // by Ctrl-C appear with status "interrupted" so the file says what is missing.
  {
    std::ofstream out(dir / "comparison.json");
    out << nlohmann::json(all).dump(2) << "\n";
  }
  auto cols = comparison_columns(rows, ctx.symmetric);
  insert_after_boundary(cols, sweep_columns(results));
  write_csv(dir / "comparison.csv", cols, rows, {"exit_code", "elapsed_s", "note", "log"});

  std::ostringstream md;
  md << "# Wall-treatment comparison: " << ctx.scenario_name << "\n\n" << context_line(ctx) << "\n";
  md << markdown_table(cols, rows);
  bool notes = false;
  for (const auto& r : rows) {
    if (r.value("status", "") == "ok" || r.value("status", "") == "diverged") continue;
    if (!notes) md << "\nNotes:\n\n";
    notes = true;
    md << "- " << (r["driver"].contains("label") ? r["driver"].value("label", "") : r.value("boundary", "")) << ": "
       << r.value("status", "") << " — " << r["driver"].value("note", "") << " (log: " << r["driver"].value("log", "") << ")\n";
  }
  if (!ctx.interrupted.empty()) {
    md << "\nInterrupted before finishing (no row):";
    for (const auto& b : ctx.interrupted) md << " " << b;
    md << "\n";
  }
  md << legend(cols);
  std::ofstream(dir / "comparison.md") << md.str();
  return md.str();
}

// Observed order of convergence of the figure at `pointer` between a coarser and a finer run of the
// same plugin: p = ln(|e_coarse| / |e_fine|) / ln(dx_coarse / dx_fine), stored in the finer row under
// /driver/<key>. For quantities that should vanish as dx → 0 (the energy residual: time-integration
// error, ~dt² ∝ dx² at fixed CFL; the mechanical-energy loss: artificial viscosity, ∝ h). Not for the
// errors against experiment, which tend to a model bias rather than to zero.
void add_observed_order(const nlohmann::json& coarse, nlohmann::json& fine, const std::string& pointer, const std::string& key) {
  const auto* a = find_value(coarse, pointer);
  const auto* b = find_value(fine, pointer);
  const auto* da = find_value(coarse, "/driver/dx");
  const auto* db = find_value(fine, "/driver/dx");
  if (!a || !b || !da || !db || !a->is_number() || !b->is_number()) return;
  const double ea = std::abs(a->get<double>()), eb = std::abs(b->get<double>());
  const double ratio = da->get<double>() / db->get<double>();
  if (ea > 0.0 && eb > 0.0 && ratio > 1.0) fine["driver"][key] = std::log(ea / eb) / std::log(ratio);
}

std::string write_refinement_tables(const std::filesystem::path& dir, const ComparisonContext& ctx,
                                    const std::vector<CaseResult>& results) {
  std::vector<nlohmann::json> rows;
  // group by boundary, then by level (coarse to fine)
  std::vector<std::string> order;
  for (const auto& r : results)
    if (std::find(order.begin(), order.end(), r.spec.label()) == order.end()) order.push_back(r.spec.label());
  for (const auto& b : order) {
    std::vector<const CaseResult*> mine;
    for (const auto& r : results)
      if (r.spec.label() == b && r.finished()) mine.push_back(&r);
    std::sort(mine.begin(), mine.end(), [](auto* x, auto* y) { return x->spec.dx > y->spec.dx; });  // coarse first
    const std::size_t first = rows.size();
    for (const auto* r : mine) rows.push_back(case_row(*r));
    for (std::size_t k = first + 1; k < rows.size(); ++k) {
      add_observed_order(rows[k - 1], rows[k], "/drift/energy_residual_rel", "order_energy_residual");
      add_observed_order(rows[k - 1], rows[k], "/drift/energy_mech_rel", "order_energy_mech");
    }
  }
  std::vector<Column> cols = columns({"boundary", "dx", "fluid_particles", "status", "escaped_total"});
  insert_after_boundary(cols, sweep_columns(results));
  add_present(cols, rows, {"crossings", "crossed_particles", "max_depth_over_dx"});
  for (const auto& c : columns({"outside_max", "energy_residual_rel", "order_energy_residual"})) cols.push_back(c);
  add_present(cols, rows, {"energy_residual_max_rel", "wall_work_force_rel", "wall_work_constraint_rel"});
  for (const auto& c : columns({"energy_mech_rel", "order_energy_mech"})) cols.push_back(c);
  add_present(cols, rows,
              {"surge_front_rms_error_Z", "surge_front_time_shift_T", "surge_front_rms_error_Z_shifted", "residual_height_rms_error_H",
               "hydrostatic_intercept_rel_error", "hydrostatic_slope_rel_error", "hydrostatic_wall_load_rel_error",
               "hydrostatic_near_wall_row_anomaly", "standing_wave_period_rel_error", "standing_wave_decay_ratio"});
  for (const auto& name : probe_names(rows))
    for (const auto& c : probe_columns(name))
      if (c.key == "probe_" + name + "_rms_error_over_rhogH" && any_row_has(rows, c)) cols.push_back(c);
  add_present(cols, rows, {"n_used"});
  cols.push_back(columns({"wall_seconds"}).front());
  write_csv(dir / "refinement.csv", cols, rows, {"level", "exit_code", "log"});
  std::ofstream(dir / "refinement.json") << nlohmann::json(rows).dump(2) << "\n";
  std::ostringstream md;
  md << "# Resolution study: " << ctx.scenario_name << "\n\n"
     << context_line(ctx)
     << "\nEach plugin at every spacing (coarse to fine). Penetration counts are particles, so compare "
        "them with the particle count; a consistent treatment's energy residual and front error shrink "
        "as dx does.\n\n";
  md << markdown_table(cols, rows) << legend(cols);
  std::ofstream(dir / "refinement.md") << md.str();
  return md.str();
}

// ---- the combined table of a study -------------------------------------------------------------------
// Per scenario and metric every variant (plugin + sweep values) gets a rank, 1 = best (smallest),
// ties sharing the better rank; a variant without the figure (its run did not end ok, or it did
// not run) ranks last. A metric's rank is the mean of its ranks over the scenarios that measure
// it, the overall rank the mean of the metric ranks; rows are sorted by it.
namespace {

struct StudyMetric {
  std::string key, header, legend;
  // The figure of a row, or NaN when the row lacks it.
  double (*value)(const nlohmann::json& row);
};

double number_or_nan(const nlohmann::json& row, const std::string& pointer) {
  const auto* v = find_value(row, pointer);
  return v && v->is_number() ? v->get<double>() : std::nan("");
}

// The validation error a scenario defines, in this order of preference: the surge front's RMS
// against Martin & Moyce, the standing wave's |period error|, the hydrostatic field's interior
// intercept error, the mean probe RMS.
double validation_error(const nlohmann::json& row) {
  const double front = number_or_nan(row, "/validation/surge_front/rms_error_Z");
  if (std::isfinite(front)) return front;
  const double period = number_or_nan(row, "/validation/standing_wave/period_rel_error");
  if (std::isfinite(period)) return std::fabs(period);
  const double slope = number_or_nan(row, "/validation/accelerating_tank/slope_rel_error");
  if (std::isfinite(slope)) return std::fabs(slope);
  const double natural = number_or_nan(row, "/validation/forced_sloshing/natural_period_rel_error");
  if (std::isfinite(natural)) return std::fabs(natural);
  const double p = number_or_nan(row, "/validation/hydrostatic_field/intercept_rel_error");
  if (std::isfinite(p)) return std::fabs(p);
  const auto* probes = find_value(row, "/validation/probes");
  if (probes && probes->is_object()) {
    double sum = 0;
    int n = 0;
    for (auto it = probes->begin(); it != probes->end(); ++it)
      if (it->contains("rms_error_over_rhogH") && (*it)["rms_error_over_rhogH"].is_number()) {
        sum += (*it)["rms_error_over_rhogH"].get<double>();
        ++n;
      }
    if (n) return sum / n;
  }
  return std::nan("");
}

std::string validation_name(const nlohmann::json& row) {
  if (std::isfinite(number_or_nan(row, "/validation/surge_front/rms_error_Z"))) return "front rms";
  if (std::isfinite(number_or_nan(row, "/validation/standing_wave/period_rel_error"))) return "|T err|";
  if (std::isfinite(number_or_nan(row, "/validation/accelerating_tank/slope_rel_error"))) return "|slope err|";
  if (std::isfinite(number_or_nan(row, "/validation/forced_sloshing/natural_period_rel_error"))) return "|T1 err|";
  if (std::isfinite(number_or_nan(row, "/validation/hydrostatic_field/intercept_rel_error"))) return "|p err|";
  if (std::isfinite(validation_error(row))) return "probe rms";
  return "";
}

const std::vector<StudyMetric>& study_metrics() {
  static const std::vector<StudyMetric> m = {
      {"escaped_total", "escaped", "fluid particles that ever left the container (after the constraint stage)",
       [](const nlohmann::json& r) { return number_or_nan(r, "/penetration/escaped_total"); }},
      {"crossings", "crossings", "particle-steps outside the container before the constraint stage",
       [](const nlohmann::json& r) { return number_or_nan(r, "/penetration/crossings"); }},
      {"energy_residual_abs", "|E res|", "|energy_residual_rel|: energy created or destroyed without accounting, / E0",
       [](const nlohmann::json& r) { return std::fabs(number_or_nan(r, "/drift/energy_residual_rel")); }},
      {"validation_error", "val err",
       "the scenario's error against its reference: front rms (surge front vs Martin & Moyce, Z), else |T err| (standing wave), "
       "else |slope err| (accelerating tank), else |T1 err| (forced sloshing), else |p err| "
       "(hydrostatic interior intercept, relative), else probe rms (mean over the probes, p/ρgH)",
       validation_error},
  };
  return m;
}

std::string cell(double v) {
  if (!std::isfinite(v)) return "–";
  if (v == std::floor(v) && std::fabs(v) < 1e9) return fmt("%.0f", v);
  return format_number(v, 3);
}

}  // namespace

std::string write_study_tables(const std::filesystem::path& dir, const std::vector<StudyScenario>& scenarios) {
  const auto& metrics = study_metrics();
  // The variants, in order of first appearance.
  std::vector<std::string> labels;
  std::map<std::string, const CaseSpec*> spec_of;
  for (const auto& s : scenarios)
    for (const auto& r : s.results)
      if (!spec_of.count(r.spec.label())) {
        labels.push_back(r.spec.label());
        spec_of[r.spec.label()] = &r.spec;
      }
  const std::size_t n = labels.size(), ns = scenarios.size(), nm = metrics.size();
  // value[v][s][m], status[v][s]
  std::vector<std::vector<std::vector<double>>> value(n, std::vector<std::vector<double>>(ns, std::vector<double>(nm, std::nan(""))));
  std::vector<std::vector<std::string>> status(n, std::vector<std::string>(ns, "–"));
  std::vector<std::string> val_name(ns);
  for (std::size_t s = 0; s < ns; ++s)
    for (const auto& r : scenarios[s].results) {
      const std::size_t v = static_cast<std::size_t>(std::find(labels.begin(), labels.end(), r.spec.label()) - labels.begin());
      status[v][s] = r.status;
      if (r.status != "ok") continue;  // a diverged run's figures are not a result to rank
      const auto row = case_row(r);
      for (std::size_t m = 0; m < nm; ++m) value[v][s][m] = metrics[m].value(row);
      if (val_name[s].empty()) val_name[s] = validation_name(row);
    }
  // Ranks per scenario and metric, then per metric (mean over the scenarios that measure it).
  std::vector<std::vector<double>> metric_rank(n, std::vector<double>(nm, std::nan("")));
  std::vector<int> scenarios_with(nm, 0);
  for (std::size_t m = 0; m < nm; ++m) {
    std::vector<double> sum(n, 0.0);
    int used = 0;
    for (std::size_t s = 0; s < ns; ++s) {
      std::vector<double> have;
      for (std::size_t v = 0; v < n; ++v)
        if (std::isfinite(value[v][s][m])) have.push_back(value[v][s][m]);
      if (have.empty()) continue;  // this scenario does not measure the metric
      ++used;
      for (std::size_t v = 0; v < n; ++v) {
        const double x = value[v][s][m];
        double rank = static_cast<double>(have.size()) + 1;  // missing: last
        if (std::isfinite(x)) rank = 1.0 + static_cast<double>(std::count_if(have.begin(), have.end(), [&](double y) { return y < x; }));
        sum[v] += rank;
      }
    }
    scenarios_with[m] = used;
    if (used)
      for (std::size_t v = 0; v < n; ++v) metric_rank[v][m] = sum[v] / used;
  }
  std::vector<double> overall(n, 0.0);
  for (std::size_t v = 0; v < n; ++v) {
    int k = 0;
    for (std::size_t m = 0; m < nm; ++m)
      if (std::isfinite(metric_rank[v][m])) {
        overall[v] += metric_rank[v][m];
        ++k;
      }
    overall[v] = k ? overall[v] / k : std::nan("");
  }
  std::vector<std::size_t> order(n);
  for (std::size_t v = 0; v < n; ++v) order[v] = v;
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    const double x = std::isfinite(overall[a]) ? overall[a] : 1e300, y = std::isfinite(overall[b]) ? overall[b] : 1e300;
    return x < y;
  });
  // Sweep keys (in order of first appearance) for columns of their own.
  std::vector<std::pair<std::string, std::string>> sweep_keys;
  for (const auto& l : labels)
    for (const auto& sv : spec_of[l]->sweep)
      if (std::none_of(sweep_keys.begin(), sweep_keys.end(), [&](const auto& k) { return k.first == sv.key; }))
        sweep_keys.push_back({sv.key, sv.name});
  auto sweep_value = [&](std::size_t v, const std::string& key) -> std::string {
    for (const auto& sv : spec_of[labels[v]]->sweep)
      if (sv.key == key) return sv.value.is_string() ? sv.value.get<std::string>() : sv.value.dump();
    return "";
  };

  nlohmann::json rows = nlohmann::json::array();
  std::ostringstream md, csv;
  md << "# Study: " << ns << " scenarios\n\n"
     << "Scenarios: ";
  for (std::size_t s = 0; s < ns; ++s)
    md << (s ? ", " : "") << "`" << scenarios[s].name << "` (" << scenarios[s].dir.filename().string() << "/)";
  md << ". Each scenario's own table, legend and plots are in its folder; this table ranks the plugins across them.\n\n";
  md << "| place | boundary |";
  for (const auto& k : sweep_keys) md << " " << md_escape(k.second) << " |";
  for (std::size_t s = 0; s < ns; ++s) {
    md << " " << md_escape(scenarios[s].name) << " status |";
    for (std::size_t m = 0; m < nm; ++m)
      md << " " << md_escape(scenarios[s].name) << " " << md_escape(m == nm - 1 && !val_name[s].empty() ? val_name[s] : metrics[m].header)
         << " |";
  }
  for (std::size_t m = 0; m < nm; ++m)
    if (scenarios_with[m]) md << " rank " << md_escape(metrics[m].header) << " |";
  md << " mean rank |\n|---:|:---|";
  for (std::size_t k = 0; k < sweep_keys.size(); ++k) md << ":---|";
  for (std::size_t s = 0; s < ns; ++s) {
    md << ":---|";
    for (std::size_t m = 0; m < nm; ++m) md << "---:|";
  }
  for (std::size_t m = 0; m < nm; ++m)
    if (scenarios_with[m]) md << "---:|";
  md << "---:|\n";

  csv << "place,boundary,label";
  for (const auto& k : sweep_keys) csv << "," << csv_escape(k.first);
  for (std::size_t s = 0; s < ns; ++s) {
    csv << "," << csv_escape(scenarios[s].name + ".status");
    for (const auto& m : metrics) csv << "," << csv_escape(scenarios[s].name + "." + m.key);
  }
  for (const auto& m : metrics) csv << ",rank_" << m.key;
  csv << ",mean_rank\n";

  int place = 0;
  for (std::size_t v : order) {
    ++place;
    const CaseSpec& spec = *spec_of[labels[v]];
    md << "| " << place << " | " << md_escape(spec.boundary) << " |";
    csv << place << "," << csv_escape(spec.boundary) << "," << csv_escape(labels[v]);
    nlohmann::json row = {{"place", place}, {"boundary", spec.boundary}, {"label", labels[v]}};
    if (!spec.sweep.empty()) {
      row["sweep"] = nlohmann::json::object();
      for (const auto& sv : spec.sweep) row["sweep"][sv.key] = sv.value;
    }
    for (const auto& k : sweep_keys) {
      const std::string x = sweep_value(v, k.first);
      md << " " << (x.empty() ? "–" : md_escape(x)) << " |";
      csv << "," << csv_escape(x);
    }
    row["scenarios"] = nlohmann::json::object();
    for (std::size_t s = 0; s < ns; ++s) {
      md << " " << md_escape(status[v][s]) << " |";
      csv << "," << csv_escape(status[v][s] == "–" ? "" : status[v][s]);
      nlohmann::json& js = row["scenarios"][scenarios[s].name];
      js["status"] = status[v][s] == "–" ? nlohmann::json(nullptr) : nlohmann::json(status[v][s]);
      for (std::size_t m = 0; m < nm; ++m) {
        const double x = value[v][s][m];
        md << " " << cell(x) << " |";
        csv << "," << (std::isfinite(x) ? fmt("%.9g", x) : "");
        js[metrics[m].key] = std::isfinite(x) ? nlohmann::json(x) : nlohmann::json(nullptr);
      }
    }
    row["ranks"] = nlohmann::json::object();
    for (std::size_t m = 0; m < nm; ++m) {
      const double x = metric_rank[v][m];
      if (scenarios_with[m]) md << " " << format_number(x, 3) << " |";
      csv << "," << (std::isfinite(x) ? fmt("%.9g", x) : "");
      row["ranks"][metrics[m].key] = std::isfinite(x) ? nlohmann::json(x) : nlohmann::json(nullptr);
    }
    md << " " << (std::isfinite(overall[v]) ? format_number(overall[v], 3) : "–") << " |\n";
    csv << "," << (std::isfinite(overall[v]) ? fmt("%.9g", overall[v]) : "") << "\n";
    row["mean_rank"] = std::isfinite(overall[v]) ? nlohmann::json(overall[v]) : nlohmann::json(nullptr);
    rows.push_back(row);
  }
  md << "\nLegend (definitions: docs/metrics.md; ranking: docs/compare.md \"Several scenarios\"):\n\n";
  for (const auto& m : metrics) md << "- **" << m.header << "**: " << m.legend << "\n";
  md << "- **rank X**: per scenario the plugins are ranked by X (1 = smallest; equal values share a rank; a run "
        "that did not end ok, or has no figure, ranks last); the column is the mean of those ranks over the "
        "scenarios that measure X\n"
     << "- **mean rank**: the mean of the rank columns; rows are sorted by it (place 1 = best overall)\n"
     << "- **–**: not measured (the run did not end ok) or not applicable\n";
  std::ofstream(dir / "ranking.md") << md.str();
  std::ofstream(dir / "ranking.csv") << csv.str();
  std::ofstream(dir / "ranking.json") << rows.dump(2) << "\n";
  return md.str();
}

}  // namespace wallbench::driver
