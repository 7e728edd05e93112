// Tables of `wallbench compare`. The metric definitions are the contract in DESIGN.md "Metrics";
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
  std::string legend;   // definition and unit, for the markdown legend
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
    case Kind::Int: return v->is_number_integer() ? std::to_string(v->get<long long>()) : fmt("%.0f", x);
    case Kind::Rel: return x == 0.0 ? "0" : fmt("%+.2e", x);
    case Kind::Err: return fmt("%.3f", x);
    case Kind::Seconds: return x < 10 ? fmt("%.2f", x) : fmt("%.1f", x);
    case Kind::Rate: return format_number(x, 3);
    case Kind::MB: return fmt("%.0f", x);
    case Kind::Text: break;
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

bool any_row_has(const std::vector<nlohmann::json>& rows, const std::string& pointer) {
  for (const auto& r : rows) {
    const auto* v = find_value(r, pointer);
    if (v && !v->is_null()) return true;
  }
  return false;
}

// Every column a table can show, defined once (key, header, JSON pointer, format, legend).
const std::vector<Column>& column_catalogue() {
  static const std::vector<Column> all = {
      {"boundary", "boundary", "/boundary", Kind::Text, "the wall treatment (plugin name)"},
      {"status", "status", "/status", Kind::Text,
       "ok | diverged (the run stopped on a blown-up state) | timeout (killed after --case-timeout) | "
       "crashed (signal) | failed (error exit, see log.txt)"},
      {"fluid_particles", "fluid", "/fluid_particles", Kind::Int, "number of fluid particles"},
      {"wall_particles", "wall", "/wall_particles", Kind::Int, "number of wall particles (0 for force-only walls)"},
      {"steps", "steps", "/steps", Kind::Int, "time steps taken"},
      {"wall_seconds", "wall s", "/wall_seconds", Kind::Seconds, "wall-clock time of the run (s)"},
      {"particle_steps_per_second", "p-steps/s", "/particle_steps_per_second", Kind::Rate,
       "fluid particles x steps / wall seconds (1/s), higher is cheaper"},
      {"peak_memory_mb", "mem MB", "/peak_memory_mb", Kind::MB, "peak resident memory of the run (MB)"},
      {"escaped_total", "escaped", "/penetration/escaped_total", Kind::Int,
       "distinct fluid particles that were ever outside the container (checked every step)"},
      {"outside_max", "out max", "/penetration/outside_max", Kind::Int,
       "largest number of fluid particles outside at one time"},
      {"outside_final", "out end", "/penetration/outside_final", Kind::Int, "fluid particles outside at the end"},
      {"mass_rel", "mass drift", "/drift/mass_rel", Kind::Rel, "(M_end - M_0)/M_0, total fluid mass (1)"},
      {"energy_mech_rel", "E drift", "/drift/energy_mech_rel", Kind::Rel,
       "(K + Φ + U - E0)/E0 at the end: kinetic + potential + internal energy change (1)"},
      {"energy_residual_rel", "E residual", "/drift/energy_residual_rel", Kind::Rel,
       "(K + Φ + U + D - W - E0)/E0: energy created (+) or destroyed (-) without accounting, D = viscous "
       "dissipation, W = wall work (1)"},
      {"momentum_x_rel", "Px drift", "/drift/momentum_x_rel", Kind::Rel,
       "horizontal momentum at the end, P_x / (M √(g H)), M fluid mass, H fall height (1); the "
       "scenario is symmetric, so P_x should stay 0"},
      {"dx", "dx (m)", "/driver/dx", Kind::Rate, "initial fluid particle spacing (m)"},
      {"order_energy_residual", "E res order", "/driver/order_energy_residual", Kind::Err,
       "observed order of the energy residual against the next coarser spacing, ln(|e_coarse|/|e|)/ln(dx_coarse/dx); "
       "the time integration alone would give ~2 at fixed CFL (1)"},
      {"order_energy_mech", "E drift order", "/driver/order_energy_mech", Kind::Err,
       "observed order of the mechanical-energy loss against the next coarser spacing (the artificial viscosity's "
       "dissipation, which shrinks with h at a rate set by the flow) (1)"},
      {"surge_front_rms_error_Z", "front rms", "/validation/surge_front/rms_error_Z", Kind::Err,
       "RMS of Z_sim - Z_M&M, Z = x_front/a, over the Martin & Moyce points with T = t√(2g/a) ≤ T_max (1)"},
      {"surge_front_max_error_Z", "front max", "/validation/surge_front/max_error_Z", Kind::Err,
       "largest |Z_sim - Z_M&M| over the same points (1)"},
      {"residual_height_rms_error_H", "height rms", "/validation/residual_height/rms_error_H", Kind::Err,
       "RMS of H_sim - H_M&M, H = η/(n²a) residual column height, vs τ = t√(g/a), M&M table 6 (1)"},
      {"bottom_pressure_rel_error", "p_bottom err", "/validation/bottom_pressure/rel_error", Kind::Rel,
       "(p_measured - ρgH)/(ρgH) at the bottom (1)"},
      {"spurious_velocity", "v_spurious", "/validation/spurious_velocity/max_over_sqrt_gH", Kind::Rel,
       "largest fluid speed / √(gH) in a tank that should stay at rest (1)"},
  };
  return all;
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

// The columns of the comparison table, in order. Validation and momentum columns appear only when
// the scenario provides them.
std::vector<Column> comparison_columns(const std::vector<nlohmann::json>& rows, bool symmetric) {
  std::vector<Column> cols = columns({"boundary", "status", "fluid_particles", "wall_particles", "steps", "wall_seconds",
                                      "particle_steps_per_second", "peak_memory_mb", "escaped_total", "outside_max",
                                      "outside_final", "mass_rel", "energy_mech_rel", "energy_residual_rel"});
  if (symmetric || any_row_has(rows, "/symmetric")) {
    bool sym = symmetric;
    for (const auto& r : rows) sym = sym || r.value("symmetric", false);
    if (sym)
      cols.push_back(columns({"momentum_x_rel"}).front());
  }
  for (const auto& c : columns({"surge_front_rms_error_Z", "surge_front_max_error_Z", "residual_height_rms_error_H",
                                 "bottom_pressure_rel_error", "spurious_velocity"}))
    if (any_row_has(rows, c.pointer)) cols.push_back(c);
  std::set<std::string> probes;
  for (const auto& r : rows) {
    const auto* p = find_value(r, "/validation/probes");
    if (p && p->is_object())
      for (auto it = p->begin(); it != p->end(); ++it) probes.insert(it.key());
  }
  for (const auto& name : probes)
    cols.push_back({"probe_" + name + "_max_p_over_rhogH", "p_max " + name + "/ρgH",
                    "/validation/probes/" + name + "/max_p_over_rhogH", Kind::Err,
                    "largest pressure at probe " + name + " divided by ρgH (1)"});
  return cols;
}

void write_csv(const std::filesystem::path& file, const std::vector<Column>& cols,
               const std::vector<nlohmann::json>& rows, const std::vector<std::string>& extra_keys) {
  std::ofstream out(file);
  bool first = true;
  for (const auto& c : cols) { out << (first ? "" : ",") << c.key; first = false; }
  for (const auto& k : extra_keys) out << "," << k;
  out << "\n";
  for (const auto& r : rows) {
    first = true;
    for (const auto& c : cols) {
      out << (first ? "" : ",") << csv_escape(format_cell(find_value(r, c.pointer), c.kind, true));
      first = false;
    }
    for (const auto& k : extra_keys) out << "," << csv_escape(format_cell(find_value(r, "/driver/" + k), Kind::Text, true));
    out << "\n";
  }
}

std::string markdown_table(const std::vector<Column>& cols, const std::vector<nlohmann::json>& rows) {
  std::ostringstream md;
  md << "|";
  for (const auto& c : cols) md << " " << c.header << " |";
  md << "\n|";
  for (const auto& c : cols) md << (c.kind == Kind::Text ? ":---|" : "---:|");
  md << "\n";
  for (const auto& r : rows) {
    md << "|";
    for (const auto& c : cols) md << " " << md_escape(format_cell(find_value(r, c.pointer), c.kind, false)) << " |";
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
  s << "; " << ctx.jobs << " case(s) at a time, " << ctx.threads_per_case << " thread(s) each.\n";
  return s.str();
}

}  // namespace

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
  row["driver"] = {
      {"exit_code", r.exit_code}, {"signal", r.signal}, {"note", r.note},
      {"log", (r.spec.out_dir / "log.txt").string()}, {"run_dir", r.spec.out_dir.string()},
      {"elapsed_s", r.elapsed_s}, {"timeout_s", r.spec.timeout_s}, {"threads", r.spec.threads},
      {"level", r.spec.level}, {"dx", r.spec.dx}};
  return row;
}

std::string write_comparison_tables(const std::filesystem::path& dir, const ComparisonContext& ctx,
                                    const std::vector<CaseResult>& results) {
  std::vector<nlohmann::json> rows, all;
  for (const auto& r : results) {
    all.push_back(case_row(r));
    if (r.finished()) rows.push_back(all.back());
  }
  // comparison.json: the list of summaries (DESIGN.md), each with the driver's status; cases stopped
  // by Ctrl-C appear with status "interrupted" so the file says what is missing.
  {
    std::ofstream out(dir / "comparison.json");
    out << nlohmann::json(all).dump(2) << "\n";
  }
  const auto cols = comparison_columns(rows, ctx.symmetric);
  write_csv(dir / "comparison.csv", cols, rows, {"exit_code", "elapsed_s", "note", "log"});

  std::ostringstream md;
  md << "# Wall-treatment comparison: " << ctx.scenario_name << "\n\n" << context_line(ctx) << "\n";
  md << markdown_table(cols, rows);
  bool notes = false;
  for (const auto& r : rows) {
    if (r.value("status", "") == "ok" || r.value("status", "") == "diverged") continue;
    if (!notes) md << "\nNotes:\n\n";
    notes = true;
    md << "- " << r.value("boundary", "") << ": " << r.value("status", "") << " — "
       << r["driver"].value("note", "") << " (log: " << r["driver"].value("log", "") << ")\n";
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
void add_observed_order(const nlohmann::json& coarse, nlohmann::json& fine, const std::string& pointer,
                        const std::string& key) {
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
    if (std::find(order.begin(), order.end(), r.spec.boundary) == order.end()) order.push_back(r.spec.boundary);
  for (const auto& b : order) {
    std::vector<const CaseResult*> mine;
    for (const auto& r : results)
      if (r.spec.boundary == b && r.finished()) mine.push_back(&r);
    std::sort(mine.begin(), mine.end(), [](auto* x, auto* y) { return x->spec.dx > y->spec.dx; });  // coarse first
    const std::size_t first = rows.size();
    for (const auto* r : mine) rows.push_back(case_row(*r));
    for (std::size_t k = first + 1; k < rows.size(); ++k) {
      add_observed_order(rows[k - 1], rows[k], "/drift/energy_residual_rel", "order_energy_residual");
      add_observed_order(rows[k - 1], rows[k], "/drift/energy_mech_rel", "order_energy_mech");
    }
  }
  std::vector<Column> cols = columns({"boundary", "dx", "fluid_particles", "status", "escaped_total", "outside_max",
                                      "energy_residual_rel", "order_energy_residual", "energy_mech_rel",
                                      "order_energy_mech"});
  for (const auto& c : columns({"surge_front_rms_error_Z", "residual_height_rms_error_H", "bottom_pressure_rel_error"}))
    if (any_row_has(rows, c.pointer)) cols.push_back(c);
  cols.push_back(columns({"wall_seconds"}).front());
  write_csv(dir / "refinement.csv", cols, rows, {"level", "exit_code", "log"});
  std::ofstream(dir / "refinement.json") << nlohmann::json(rows).dump(2) << "\n";
  std::ostringstream md;
  md << "# Resolution study: " << ctx.scenario_name << "\n\n" << context_line(ctx)
     << "\nEach plugin at every spacing (coarse to fine). Penetration counts are particles, so compare "
        "them with the particle count; a consistent treatment's energy residual and front error shrink "
        "as dx does.\n\n";
  md << markdown_table(cols, rows) << legend(cols);
  std::ofstream(dir / "refinement.md") << md.str();
  return md.str();
}

}  // namespace wallbench::driver
