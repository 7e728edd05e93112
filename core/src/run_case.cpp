// `wallbench run`: load → validate → simulate → series, frames, summary, manifest.
#include "wallbench/run_case.hpp"

#include <omp.h>
#include <sys/resource.h>
#include <unistd.h>

#include <Eigen/Core>
#include <boost/version.hpp>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <sstream>

#include "wallbench/diagnostics.hpp"
#include "wallbench/field_validation.hpp"
#include "wallbench/standing_wave.hpp"
#include "wallbench/pressure_sensor.hpp"
#include "wallbench/geometry/version.hpp"
#include "wallbench/host/container_support.hpp"
#include "wallbench/host/plugin_host.hpp"
#include "wallbench/output.hpp"
#include "wallbench/run_estimate.hpp"
#include "wallbench/simulation.hpp"
#include "run_checkpoint.hpp"
#include "moving_wall_figures.hpp"
#include "run_series.hpp"

#ifndef WALLBENCH_GIT_SHA
#define WALLBENCH_GIT_SHA "unknown"
#endif
#ifndef WALLBENCH_VERSION
#define WALLBENCH_VERSION "0"
#endif
#ifndef WALLBENCH_CXX_FLAGS
#define WALLBENCH_CXX_FLAGS ""
#endif

namespace wallbench {
namespace fs = std::filesystem;
using nlohmann::json;

namespace {

std::string now_iso() {
  const std::time_t t = std::time(nullptr);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&t));
  return buf;
}

std::string file_hash(const fs::path& p) {  // FNV-1a 64: identifies the exact plugin binary
  std::ifstream in(p, std::ios::binary);
  std::uint64_t h = 1469598103934665603ull;
  char buf[65536];
  while (in.read(buf, sizeof buf) || in.gcount() > 0) {
    for (std::streamsize i = 0; i < in.gcount(); ++i) {
      h ^= static_cast<unsigned char>(buf[i]);
      h *= 1099511628211ull;
    }
    if (!in) break;
  }
  std::ostringstream s;
  s << "fnv1a64:" << std::hex << std::setw(16) << std::setfill('0') << h;
  return s.str();
}

// This process's own peak resident set (VmHWM). getrusage's ru_maxrss is not it on Linux: the
// value survives execve, so a run started by a large parent (a Python driver, a 200 MB `compare`)
// reported the parent's peak. ru_maxrss is the fallback where /proc is absent.
double peak_memory_mb() {
  std::ifstream status("/proc/self/status");
  std::string line;
  while (std::getline(status, line))
    if (line.rfind("VmHWM:", 0) == 0) return std::stod(line.substr(6)) / 1024.0;  // "VmHWM:   1234 kB"
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return u.ru_maxrss / 1024.0;
}

std::string hostname() {
  char buf[256] = {0};
  gethostname(buf, sizeof buf - 1);
  return buf;
}

// The fluid as the container sees it: a moving tank's own frame, with a grid on those positions
// for the sensors; for a fixed tank, the simulation's own arrays (nothing copied).
struct TankFrame {
  explicit TankFrame(const Simulation& sim) : moving(sim.walls_move()) {
    if (!moving) return;
    sim.fluid_in_container_frame(own);
    grid.build(own.x.data(), own.y.data(), own.size(), 0.5 * sim.physics().kernel.support());
  }
  const FluidParticles& fluid(const Simulation& sim) const { return moving ? own : sim.fluid(); }
  const NeighbourGrid& fluid_grid(const Simulation& sim) const { return moving ? grid : sim.fluid_grid(); }
  // A world vector in the container's axes.
  geometry::Point2 axes(const Simulation& sim, geometry::Point2 v) const { return moving ? sim.container_kinematics().unrotate(v) : v; }
  bool moving;
  FluidParticles own;
  NeighbourGrid grid;
};

// The probe's face average now (wallbench/pressure_sensor.hpp), on the wall where the scenario put
// it: a probe on a moving tank moves with it.
double sensor_reading(const Simulation& sim, const TankFrame& tank, const ProbeSpec& p) {
  const auto& f = tank.fluid(sim);
  const FluidArraysView view{f.x.data(), f.y.data(), f.mass.data(), f.rho.data(), f.p.data(), &tank.fluid_grid(sim)};
  return face_average(p, p.tangent, view, sim.physics().kernel.type).value;
}

// The pressure field at rest (docs/metrics.md "Hydrostatic field"): interior profile, wall load,
// near-wall row, from exact wall distances, in the container's frame.
field_validation::HydrostaticFieldSample hydrostatic_sample(const Simulation& sim, const TankFrame& tank) {
  const auto& f = tank.fluid(sim);
  const auto& s = sim.scenario();
  const auto& ph = sim.physics();
  std::vector<double> clearance(f.size());
  for (std::size_t i = 0; i < f.size(); ++i) clearance[i] = s.container->signed_distance({f.x[i], f.y[i]});
  field_validation::HydrostaticInput in;
  const geometry::Point2 g = tank.axes(sim, {ph.gx, ph.gy});
  in.bottom = s.container->lowest_height(g);
  in.gx = g.x;
  in.gy = g.y;
  in.rho0 = ph.eos.rho0;
  in.dx = ph.dx;
  in.support = ph.kernel.support();
  in.x_min = s.hydrostatic.x_min;
  in.x_max = s.hydrostatic.x_max;
  double fx = 0.0, fy = 0.0;
  sim.wall_force(fx, fy);
  const geometry::Point2 force = tank.axes(sim, {fx, fy});
  in.wall_fx = force.x;
  in.wall_fy = force.y;
  in.fluid_mass = sim.total_mass();
  return field_validation::hydrostatic_field(field_validation::FluidFieldView(f.x, f.y, f.p, clearance), in);
}

SeriesRow sample(Simulation& sim, const ExtraColumns& layout) {
  sim.measure_energy();
  const auto& s = sim.scenario();
  const auto& L = sim.ledger();
  const TankFrame tank(sim);
  const FluidParticles& f = tank.fluid(sim);
  SeriesRow r{};
  r.t = sim.time();
  r.step = sim.steps();
  r.dt = sim.dt();
  r.kinetic = L.kinetic;
  r.potential = L.potential;
  r.internal = L.internal;
  r.dissipated = L.dissipated;
  r.wall_work = L.wall_work();
  r.residual = L.residual();
  r.wall_work_force = L.wall_work_force;
  r.wall_work_constraint = L.wall_work_constraint;
  r.mass = sim.total_mass();
  sim.momentum(r.px, r.py, r.angular);
  r.outside_now = sim.penetration().outside_now;
  r.escaped_total = sim.penetration().escaped_total;
  r.crossings = sim.penetration().crossings;
  r.crossed_particles = sim.penetration().crossed_particles;
  r.max_depth_over_dx = sim.penetration().max_depth / s.physics.dx;
  r.fluid_top = diagnostics::fluid_top(sim, f);
  r.front_x = diagnostics::front_x(sim, f);
  r.residual_height =
      diagnostics::residual_height(sim, f, s.residual_height.enabled ? s.residual_height.origin_x : s.container->lower_left().x);
  for (const auto& p : s.probes) r.probes.push_back(sensor_reading(sim, tank, p));
  if (s.hydrostatic.enabled) {
    r.max_speed = diagnostics::max_speed(f);
    r.hydrostatic = hydrostatic_sample(sim, tank);             // every row, for series.csv
    r.hydrostatic_sampled = r.t >= s.hydrostatic.settle_time;  // averaged into the summary
  }
  sample_extra_columns(sim, f, layout, r);
  return r;
}

json finite_or_null(double v) { return std::isfinite(v) ? json(v) : json(nullptr); }

// A fraction in three significant digits, for messages ("0.0238").
std::string format_relative(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%.3g", v);
  return text;
}

// The first sloshing mode's period and decay (docs/metrics.md "Standing wave"), fitted to the fluid's
// horizontal momentum: in a closed tank it is the wall's horizontal push, and of the odd modes a tilted
// surface excites it carries mode n with the weight ω_n/n⁴ relative to mode 1, so it is the first
// mode's clean signal (the surface height at a wall carries mode 3 with 1/9).
json standing_wave_figures(const Scenario& s, const std::vector<SeriesRow>& rows, std::size_t fluid_particles) {
  const auto& sw = s.standing_wave;
  std::vector<double> t, px;
  for (const auto& r : rows)
    if (r.t >= sw.fit_from && std::isfinite(r.px)) {
      t.push_back(r.t);
      px.push_back(r.px);
    }
  const double g = s.physics.gravity_magnitude();
  const double depth = sw.depth > 0 ? sw.depth : static_cast<double>(fluid_particles) * s.physics.dx * s.physics.dx / sw.length;
  const double period = standing_wave::linear_period(sw.length, depth, g);
  // The first mode is sought within a factor 2 of linear theory: a result outside is no first mode.
  const auto fit = standing_wave::fit_damped_sinusoid(t, px, M_PI / period, 4.0 * M_PI / period);
  const double nu = standing_wave::artificial_viscosity_nu(s.physics.alpha, s.physics.h, s.physics.eos.c0);
  const double decay = standing_wave::viscous_decay_rate(nu, sw.length);
  return {{"period_s", finite_or_null(fit.period)},
          {"theory_period_s", period},
          {"period_rel_error", finite_or_null(fit.period / period - 1.0)},
          {"decay_rate_per_s", finite_or_null(fit.decay_rate)},
          {"viscous_decay_rate_per_s", decay},
          {"decay_ratio", finite_or_null(decay > 0 ? fit.decay_rate / decay : NAN)},
          {"nu_artificial_m2_per_s", nu},
          {"fit_rms_rel", finite_or_null(fit.rms_rel)},
          {"periods_fitted", finite_or_null(fit.periods)},
          {"start_period_s", finite_or_null(fit.start_period)},
          {"samples", fit.samples},
          {"length", sw.length},
          {"depth", depth},
          {"fit_from", sw.fit_from}};
}

json validation(const Scenario& s, const ExtraColumns& layout, const std::vector<SeriesRow>& rows,
                const std::vector<SensorSampler>& sensors, std::size_t fluid_particles) {
  json v = json::object();
  moving_wall_validation(s, layout, rows, fluid_particles, v);
  const double g = s.physics.gravity_magnitude();
  if (s.surge_front.enabled) {
    const auto& sf = s.surge_front;
    const double n2 = sf.column_height / sf.column_width;  // Martin & Moyce: column n²a high, a wide; T = t·√(n² g / a)
    std::vector<std::pair<double, double>> curve;
    for (const auto& r : rows)
      if (std::isfinite(r.front_x))
        curve.emplace_back(r.t * std::sqrt(n2 * g / sf.column_width), (r.front_x - sf.origin_x) / sf.column_width);
    const auto e = field_validation::fit_front(curve, sf.reference.points, sf.t_max_nondim);
    v["surge_front"] = {{"rms_error_Z", finite_or_null(e.rms)},
                        {"max_error_Z", finite_or_null(e.max)},
                        {"points", e.points},
                        {"time_shift_T", finite_or_null(e.time_shift)},
                        {"rms_error_Z_shifted", finite_or_null(e.rms_shifted)},
                        {"points_shifted", e.points_shifted},
                        {"slope_dZdT", finite_or_null(e.slope_sim_at_ref)},
                        {"slope_dZdT_reference", finite_or_null(e.slope_ref)},
                        {"window_T", {finite_or_null(e.window_T_lo), finite_or_null(e.window_T_hi)}},
                        {"n2", n2},
                        {"T_max", sf.t_max_nondim},
                        {"column_width", sf.column_width},
                        {"column_height", sf.column_height},
                        {"origin_x", sf.origin_x},
                        {"reference", sf.reference.source},
                        {"reference_file", sf.reference.file}};
  }
  if (s.residual_height.enabled) {
    const auto& rh = s.residual_height;
    std::vector<std::pair<double, double>> curve;
    for (const auto& r : rows) curve.emplace_back(r.t * std::sqrt(g / rh.column_width), r.residual_height / rh.column_height);
    const auto e = field_validation::compare_curve(curve, rh.reference.points, rh.tau_max);
    v["residual_height"] = {{"rms_error_H", finite_or_null(e.rms)},
                            {"max_error_H", finite_or_null(e.max)},
                            {"points", e.points},
                            {"tau_max", rh.tau_max},
                            {"reference", rh.reference.source}};
  }
  if (s.standing_wave.enabled) v["standing_wave"] = standing_wave_figures(s, rows, fluid_particles);
  if (s.hydrostatic.enabled) {
    const auto& hs = s.hydrostatic;
    double vmax = 0;
    std::vector<field_validation::HydrostaticFieldSample> samples;
    for (const auto& r : rows)
      if (r.hydrostatic_sampled) {
        samples.push_back(r.hydrostatic);
        vmax = std::max(vmax, r.max_speed);
      }
    const std::size_t count = samples.size();
    json field = field_validation::summarise_hydrostatic(samples);
    field["settle_time"] = hs.settle_time;
    v["hydrostatic_field"] = field;
    v["spurious_velocity"] = {{"max_over_sqrt_gH", finite_or_null(count ? vmax / std::sqrt(g * hs.depth) : NAN)},
                              {"max_speed", finite_or_null(count ? vmax : NAN)}};
  }
  if (!s.probes.empty()) {
    json probes = json::object();
    for (std::size_t k = 0; k < s.probes.size(); ++k) {
      const auto& spec = s.probes[k];
      const double H = spec.reference.H > 0 ? spec.reference.H : s.physics.max_fall_height;
      const double rho_g_H = s.physics.eos.rho0 * g * H;
      json p = to_json(score_sensor(sensors[k].samples(), spec.reference.points, rho_g_H, std::sqrt(g / H), spec.reference.window_T));
      p["rhogH_pa"] = rho_g_H;
      p["sample_rate_hz"] = spec.sample_rate_hz;
      p["face_length"] = spec.face_length;
      if (spec.reference.enabled) p["reference"] = spec.reference.source;
      probes[spec.name] = p;
    }
    v["probes"] = probes;
  }
  return v;
}

// The fair start's report and the early-time figures it is judged by (docs/metrics.md "Fair start"):
// wall work from release to t = 0.1 s relative to E0, and how far the fluid's top rose above its
// height at release in the first 0.3 s (a jet thrown up a wall by a start-up kick).
json fair_start(const Simulation& sim, const std::vector<SeriesRow>& rows, double e0, double settle_seconds) {
  const auto& st = sim.settle_report();
  const double dx = sim.physics().dx;
  json settle = {{"enabled", st.enabled}};
  if (st.enabled) {
    json gates = json::array();
    for (const auto& g : sim.scenario().settle.gates)
      gates.push_back(std::string(g.axis == 0 ? "x_" : "y_") + (g.side > 0 ? "max" : "min") + " of block " + std::to_string(g.block));
    settle.update({{"duration_s", st.duration},
                   {"steps", st.steps},
                   {"ended_by", st.ended_by},
                   {"wall_seconds", settle_seconds},
                   {"damping_time_s", sim.scenario().settle.damping_time},
                   {"gates", gates},
                   {"kinetic_at_release_rel", finite_or_null(st.kinetic_at_release / e0)},
                   {"kinetic_threshold_rel", finite_or_null(st.kinetic_threshold / e0)},
                   {"wall_work_force_rel", finite_or_null(st.wall_work_force / e0)},
                   {"wall_work_constraint_rel", finite_or_null(st.wall_work_constraint / e0)},
                   {"crossings", st.crossings},
                   {"gate_corrections", st.gate_corrections},
                   {"outside_at_release", st.outside_at_release},
                   {"standoff_min_over_dx", finite_or_null(st.standoff_min / dx)},
                   {"standoff_first_row_over_dx", finite_or_null(st.standoff_first_row / dx)}});
  }
  constexpr double kWorkWindow = 0.1, kRiseWindow = 0.3;
  json early = {{"window_s", kWorkWindow}, {"rise_window_s", kRiseWindow}};
  const SeriesRow* at = nullptr;
  for (const auto& r : rows)
    if (r.t >= kWorkWindow - 1e-12) {
      at = &r;
      break;
    }
  if (at) {
    early["wall_work_rel"] = finite_or_null(at->wall_work / e0);
    early["wall_work_force_rel"] = finite_or_null(at->wall_work_force / e0);
    early["wall_work_constraint_rel"] = finite_or_null(at->wall_work_constraint / e0);
    early["at_s"] = at->t;
  }
  if (!rows.empty() && std::isfinite(rows.front().fluid_top)) {
    double rise = -INFINITY;
    for (const auto& r : rows)
      if (r.t <= kRiseWindow + 1e-12 && std::isfinite(r.fluid_top)) rise = std::max(rise, r.fluid_top - rows.front().fluid_top);
    early["top_rise_over_dx"] = finite_or_null(rise / dx);
  }
  return {{"settle", settle}, {"early", early}};
}

void progress(const Simulation& sim, double wall_seconds, double end) {
  const double frac = sim.time() / end;
  const double eta = frac > 0 ? wall_seconds * (1.0 - frac) / frac : 0.0;
  std::fprintf(stderr, "\r  t = %.4f / %.4f s  step %lld  dt = %.2e s  outside %lld  escaped %lld  elapsed %.0f s  ETA %.0f s   ",
               sim.time(), end, static_cast<long long>(sim.steps()), sim.dt(), static_cast<long long>(sim.penetration().outside_now),
               static_cast<long long>(sim.penetration().escaped_total), wall_seconds, eta);
  std::fflush(stderr);
}

// The run's resumable state besides the Simulation's: the series so far, the sensors' windows,
// what the output files hold, and when the next output is due (docs/core.md "Checkpoints and resume").
struct RunProgress {
  std::vector<SeriesRow> rows;
  std::vector<SensorSampler> sensors;
  double mass0 = 0, next_series = 0, next_frame = 0, next_checkpoint = 0;
  bool checkpoint_at_written = false;
};

json checkpoint_of(const Simulation& sim, const Scenario& scenario, const ParameterSet& params, const std::string& plugin, int threads,
                   const RunProgress& run, const SeriesWriter& series, const VtkSeries* vtk) {
  json rows = json::array(), sensors = json::array();
  for (const auto& r : run.rows) rows.push_back(to_checkpoint(r));
  for (const auto& s : run.sensors) sensors.push_back(s.state());
  return {{"format", kRunCheckpointFormat},
          {"scenario", scenario.resolved},
          {"plugin", {{"name", plugin}, {"parameters", params.values()}}},
          {"threads", threads},
          {"simulation", sim.checkpoint()},
          {"run",
           {{"rows", rows},
            {"sensors", sensors},
            {"mass0", run.mass0},
            {"next_series", run.next_series},
            {"next_frame", run.next_frame},
            {"next_checkpoint", run.next_checkpoint},
            {"checkpoint_at_written", run.checkpoint_at_written},
            {"series_bytes", series.bytes()},
            {"vtk", vtk ? vtk->state() : json(nullptr)}}}};
}

// A checkpoint resumes only the run that wrote it: same scenario (every resolved key), plugin and
// parameters. The first difference is named.
void check_checkpoint_matches(const json& cp, const Scenario& scenario, const ParameterSet& params, const std::string& plugin,
                              const fs::path& file) {
  const auto differ = [&](const json& was, const json& now, const std::string& what) {
    if (was == now) return;
    const json patch = json::diff(was, now);
    const std::string path = patch.empty() ? "" : patch[0].value("path", "");
    throw InputError(file.string(),
                     "was written by a run with another " + what + " (first difference at " + (path.empty() ? "/" : path) + ")",
                     "resume with the scenario, --set overrides and --boundary the run was started with (its run.json lists them)");
  };
  differ(cp.at("scenario"), scenario.resolved, "scenario");
  differ(cp.at("plugin").at("name"), json(plugin), "boundary plugin");
  differ(cp.at("plugin").at("parameters"), params.values(), "set of plugin parameters");
}

}  // namespace

int run_case(const RunOptions& opt) {
  // ---- everything that can be bad input is checked before any output exists ----
  const Scenario scenario = load_scenario(opt.scenario, opt.overrides, opt.boundary);
  if (scenario.boundary_name.empty())
    throw InputError(opt.scenario.string() + ": /boundary/name", "no wall treatment chosen",
                     "set boundary.name in the scenario or pass --boundary NAME (`wallbench plugins` lists them)");
  // Before any particle is allocated: would it fit, and within the budget?
  const RunEstimate estimate = estimate_run(scenario);
  check_run_budget(estimate, opt.max_particle_steps, opt.scenario.string());
  PluginHost host;
  host.discover(opt.plugin_paths, scenario.plugin_files);
  const auto plugin = host.find(scenario.boundary_name, opt.boundary.empty() ? opt.scenario.string() + ": /boundary/name" : "--boundary");
  const ParameterSet params =
      ParameterSet::resolve(plugin->info().parameters, scenario.boundary_params, opt.scenario.string() + ": /boundary/params");
  if (opt.threads > 0) omp_set_num_threads(opt.threads);
  const int threads = omp_get_max_threads();
  json resumed;
  fs::path resumed_file;
  if (!opt.resume.empty()) {
    resumed = read_run_checkpoint(opt.resume, resumed_file);
    check_checkpoint_matches(resumed, scenario, params, plugin->info().name, resumed_file);
    if (resumed.at("threads").get<int>() != threads)
      std::fprintf(stderr,
                   "wallbench: warning: the checkpoint was written with %d thread(s), this run has %d: the particle "
                   "state continues exactly, sums over particles may differ in their last bits (docs/core.md)\n",
                   resumed.at("threads").get<int>(), threads);
  }
  // A resumed run continues in the folder of its checkpoint unless told otherwise.
  const fs::path out = !opt.out.empty()        ? opt.out
                       : !resumed_file.empty() ? run_folder_of(resumed_file)
                                               : fs::path("results") / scenario.name / scenario.boundary_name;
  if (!resumed.is_null() && opt.write_vtk != !resumed.at("run").at("vtk").is_null())
    throw InputError(resumed_file.string(), std::string("was written by a run ") + (opt.write_vtk ? "without" : "with") + " particle files",
                     opt.write_vtk ? "add --no-vtk, as the run was started" : "drop --no-vtk, as the run was started");

  auto treatment = plugin->create(params);
  Simulation sim(scenario, treatment);
  const auto settle_start = std::chrono::steady_clock::now();
  try {
    // The container the plugin declares it cannot hold, then any limit its setup finds (a fitted
    // shape that does not hold the fluid), refuse the pair before it runs.
    check_container_support(*plugin, *scenario.container, opt.scenario.string() + ": /container", host.plugins());
    if (scenario.container_motion.moves())
      check_moving_wall_support(*plugin, opt.scenario.string() + ": /container/motion", host.plugins());
    if (!scenario.bodies.empty()) {
      bool moving = false;
      for (const auto& b : scenario.bodies) moving = moving || b.motion.moves();
      if (moving) check_moving_wall_support(*plugin, opt.scenario.string() + ": /bodies", host.plugins());
      check_wall_body_support(*plugin, opt.scenario.string() + ": /bodies", host.plugins());
      for (std::size_t b = 0; b < scenario.bodies.size(); ++b)
        check_container_support(*plugin, *scenario.bodies[b].shape, opt.scenario.string() + ": /bodies/" + std::to_string(b) + "/shape",
                                host.plugins());
    }
    if (resumed.is_null())
      sim.initialise();  // includes the fair start (docs/core.md)
    else
      sim.initialise_for_restore();
  } catch (const UnsupportedContainer& e) {
    // The refusal is this pair's result: summary.json says so (and nothing else), so that
    // `compare` shows the row as "unsupported"; the CLI prints the message and exits 2.
    const UnsupportedContainer copy(e.where(), e.problem(), e.fix());  // host-owned: the plugin may unload
    fs::create_directories(out);
    write_file_atomically(out / "summary.json",
                          json{{"boundary", plugin->info().name},
                               {"scenario", scenario.name},
                               {"status", "unsupported"},
                               {"message", copy.what()},
                               {"unsupported", {{"where", copy.where()}, {"what", copy.problem()}, {"fix", copy.fix()}}}}
                              .dump(2));
    throw copy;
  } catch (const InputError&) {
    throw;
  } catch (const std::exception& e) {
    // A plugin that throws in its setup or during the fair start: the run failed, and says so.
    const std::string message = std::string("error before release (plugin setup or fair start): ") + e.what();
    fs::create_directories(out);
    write_file_atomically(
        out / "summary.json",
        json{{"boundary", plugin->info().name}, {"scenario", scenario.name}, {"status", "failed"}, {"message", message}}.dump(2));
    std::fprintf(stderr, "wallbench: run failed: %s\n", message.c_str());
    return kExitFailed;
  }
  const double settle_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - settle_start).count();
  if (!resumed.is_null()) sim.restore(resumed.at("simulation"));

  // Only now, with every input accepted: the paper behind the method (as DualSPHysics logs it).
  std::fprintf(stderr, "wallbench %s: scenario '%s', boundary '%s' %s (%s)\n  method: %s\n  reference: %s\n", WALLBENCH_VERSION,
               scenario.name.c_str(), plugin->info().name.c_str(), plugin->info().version.c_str(), plugin->path().c_str(),
               plugin->info().summary.c_str(), plugin->info().reference.c_str());

  fs::create_directories(out);
  fs::remove(out / "summary.json");  // a stale summary must never pass for this run's result
  std::fprintf(stderr, "  %zu fluid particles, %zu wall particles, dx = %g m, h = %g m, c0 = %.3g m/s, kernel %s, %d thread(s) -> %s%s\n",
               sim.fluid().size(), sim.wall().size(), scenario.physics.dx, scenario.physics.h, scenario.physics.eos.c0,
               scenario.physics.kernel.name().c_str(), threads, out.c_str(),
               resumed.is_null() ? "" : (", resumed at t = " + std::to_string(sim.time()) + " s from " + resumed_file.string()).c_str());

  json manifest = {{"scenario_file", fs::absolute(opt.scenario).string()},
                   {"scenario", scenario.resolved},
                   {"overrides", opt.overrides},
                   {"plugin",
                    {{"name", plugin->info().name},
                     {"version", plugin->info().version},
                     {"path", plugin->path().string()},
                     {"hash", file_hash(plugin->path())},
                     {"api_version", plugin->api_version()},
                     {"parameters", params.values()},
                     {"reference", plugin->info().reference}}},
                   {"core", {{"version", WALLBENCH_VERSION}, {"git_sha", WALLBENCH_GIT_SHA}}},
                   {"compiler", {{"id", "g++ " __VERSION__}, {"flags", WALLBENCH_CXX_FLAGS}}},
                   {"libraries",
                    {{"boost", BOOST_LIB_VERSION},
                     {"eigen", std::to_string(EIGEN_WORLD_VERSION) + "." + std::to_string(EIGEN_MAJOR_VERSION) + "." +
                                   std::to_string(EIGEN_MINOR_VERSION)},
                     {"nlohmann_json", std::to_string(NLOHMANN_JSON_VERSION_MAJOR) + "." + std::to_string(NLOHMANN_JSON_VERSION_MINOR) +
                                           "." + std::to_string(NLOHMANN_JSON_VERSION_PATCH)},
                     {"geometry", geometry::backend_version()},
                     {"openmp", _OPENMP}}},
                   {"threads", threads},
                   {"host", hostname()},
                   {"start_time", now_iso()},
                   {"estimate",
                    {{"fluid_particles", estimate.fluid_particles},
                     {"wall_particles", estimate.wall_particles},
                     {"time_step", estimate.time_step},
                     {"steps", estimate.steps},
                     {"particle_steps", estimate.particle_steps},
                     {"memory_mb", estimate.memory_mb}}},
                   {"status", "running"}};
  if (!resumed.is_null())
    manifest["resumed_from"] = {{"checkpoint", fs::absolute(resumed_file).string()}, {"step", sim.steps()}, {"time", sim.time()}};
  write_file_atomically(out / "run.json", manifest.dump(2));

  const auto& T = scenario.time;
  RunProgress run;
  const ExtraColumns layout(scenario);
  std::unique_ptr<SeriesWriter> series;
  std::unique_ptr<VtkSeries> vtk = opt.write_vtk ? std::make_unique<VtkSeries>(out) : nullptr;
  CheckpointFolder checkpoints(out);
  // Probes are sensors: read every step and averaged over their sampling window.
  auto read_sensors = [&]() {
    if (scenario.probes.empty()) return;
    const TankFrame tank(sim);
    for (std::size_t k = 0; k < scenario.probes.size(); ++k) run.sensors[k].add(sim.time(), sensor_reading(sim, tank, scenario.probes[k]));
  };
  auto record = [&]() {
    run.rows.push_back(sample(sim, layout));
    series->write(run.rows.back());
  };
  for (const auto& p : scenario.probes) run.sensors.emplace_back(p.sample_rate_hz);
  if (resumed.is_null()) {
    series = std::make_unique<SeriesWriter>(out / "series.csv", scenario.probes, scenario.hydrostatic.enabled, layout.names);
    run.mass0 = sim.total_mass();
    run.next_series = run.next_frame = sim.time();
    run.next_checkpoint = T.checkpoint_every;
    read_sensors();
    record();
    run.next_series += T.series_interval;
    if (vtk) {
      vtk->write_frame(sim.time(), sim.fluid(), sim.wall());
      run.next_frame += T.output_interval;
    }
  } else {
    const json& r = resumed.at("run");
    for (const auto& row : r.at("rows")) run.rows.push_back(series_row_from_checkpoint(row));
    for (std::size_t k = 0; k < run.sensors.size(); ++k) run.sensors[k].restore(r.at("sensors").at(k));
    run.mass0 = r.at("mass0");
    run.next_series = r.at("next_series");
    run.next_frame = r.at("next_frame");
    run.next_checkpoint = r.at("next_checkpoint");
    run.checkpoint_at_written = r.at("checkpoint_at_written");
    series = std::make_unique<SeriesWriter>(out / "series.csv", scenario.probes, scenario.hydrostatic.enabled, layout.names,
                                            r.at("series_bytes").get<std::uint64_t>());
    if (vtk) vtk->restore(r.at("vtk"));
  }
  auto write_checkpoint = [&](bool keep) {
    checkpoints.write(sim.steps(), checkpoint_of(sim, scenario, params, plugin->info().name, threads, run, *series, vtk.get()), keep);
  };
  const auto& rows = run.rows;
  const double mass0 = run.mass0;

  std::string status = "ok", message;
  if (sim.settle_report().diverged) {
    status = "diverged";
    message = (sim.divergence().reason.empty() ? std::string("the state became non-finite") : sim.divergence().reason) +
              " in the settle phase before release, at settle step " + std::to_string(sim.settle_report().steps) +
              ", t = " + std::to_string(sim.settle_report().duration) +
              " s (the wall treatment cannot hold this fluid at rest; docs/core.md \"Fair start\")";
  }
  const auto start = std::chrono::steady_clock::now();
  auto elapsed = [&] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(); };
  double last_progress = 0.0;
  const std::int64_t steps0 = sim.steps();
  // Each output is due at a multiple of its interval; a step that jumps past several schedules the next one after it.
  auto next_due = [&](double due, double interval) {
    return due + interval * std::max(1.0, std::floor((sim.time() - due) / interval) + 1.0);
  };
  try {
    while (status == "ok" && sim.time() < T.end * (1.0 - 1e-12) && sim.steps() < T.max_steps) {
      if (!sim.advance()) {
        status = "diverged";
        std::string ids;
        for (auto id : sim.divergence().particle_ids) ids += (ids.empty() ? "" : ", ") + std::to_string(id);
        message = sim.divergence().reason + " at step " + std::to_string(sim.steps()) + ", t = " + std::to_string(sim.time()) +
                  " s; particle ids: " + (ids.empty() ? "none" : ids);
        break;
      }
      read_sensors();
      if (sim.time() >= run.next_series - 1e-12 || sim.time() >= T.end * (1.0 - 1e-12)) {
        record();
        run.next_series = next_due(run.next_series, T.series_interval);
      }
      if (vtk && sim.time() >= run.next_frame - 1e-12) {
        vtk->write_frame(sim.time(), sim.fluid(), sim.wall());
        run.next_frame = next_due(run.next_frame, T.output_interval);
      }
      // After this step's row and frame, so that a resumed run starts with exactly the files the
      // checkpoint describes. None at the end: the run is complete.
      if (sim.time() < T.end * (1.0 - 1e-12)) {
        if (!run.checkpoint_at_written && T.checkpoint_at > 0 && sim.time() >= T.checkpoint_at) {
          run.checkpoint_at_written = true;
          write_checkpoint(true);
        }
        if (T.checkpoint_every > 0 && sim.time() >= run.next_checkpoint - 1e-12) {
          run.next_checkpoint = next_due(run.next_checkpoint, T.checkpoint_every);
          write_checkpoint(false);
        }
      }
      if (!opt.quiet && elapsed() - last_progress > 1.0) {
        last_progress = elapsed();
        progress(sim, last_progress, T.end);
      }
    }
    if (status == "ok" && sim.time() < T.end * (1.0 - 1e-12)) {
      status = "failed";
      message = "stopped at time.max_steps = " + std::to_string(T.max_steps) + " before time.end";
    }
  } catch (const std::exception& e) {
    status = "failed";
    message = std::string("error during the run: ") + e.what();
  }
  const double wall_seconds = elapsed();
  if (!opt.quiet) {
    progress(sim, wall_seconds, T.end);
    std::fprintf(stderr, "\n");
  }
  if (status != "ok") {
    record();  // the state at the stop, for the post-mortem
    if (vtk && std::isfinite(sim.ledger().kinetic)) vtk->write_frame(sim.time(), sim.fluid(), sim.wall());
    std::fprintf(stderr, "wallbench: run %s: %s\n", status.c_str(), message.c_str());
  }

  // Each probe's sensor signal at its own rate (series.csv holds the instantaneous face average).
  for (std::size_t k = 0; k < scenario.probes.size(); ++k) {
    std::ostringstream csv;
    csv << "# probe " << scenario.probes[k].name << ": face average sampled at "
        << (scenario.probes[k].sample_rate_hz > 0
                ? std::to_string(scenario.probes[k].sample_rate_hz) + " Hz (box-car mean over each window)"
                : std::string("every time step"))
        << "\nt,p\n"
        << std::setprecision(12);
    for (const auto& smp : run.sensors[k].samples()) csv << smp.t << ',' << smp.value << '\n';
    write_file_atomically(out / ("probe_" + scenario.probes[k].name + ".csv"), csv.str());
  }

  // ---- summary ----
  sim.measure_energy();
  const auto& L = sim.ledger();
  const double e0 = std::abs(L.e0) > 0 ? std::abs(L.e0) : 1.0;
  double px, py, ang;
  sim.momentum(px, py, ang);
  const double g = scenario.physics.gravity_magnitude();
  const double p_scale = mass0 * std::sqrt(std::max(g, 1e-300) * scenario.physics.max_fall_height);
  double px_max = 0, res_max = 0;
  for (const auto& r : rows) {
    px_max = std::max(px_max, std::abs(r.px));
    if (std::isfinite(r.residual)) res_max = std::max(res_max, std::abs(r.residual));
  }
  // A run that reached its end time with a broken ledger is not a result (docs/metrics.md "Status").
  const double residual_bound = T.energy_residual_bound;
  if (status == "ok" && !(res_max / e0 <= residual_bound)) {
    status = "unbalanced";
    message = "the energy residual reached " + format_relative(res_max / e0) +
              " of E0, above time.energy_residual_bound = " + format_relative(residual_bound) +
              ": the scheme created or destroyed energy it did not book (work of the wall that its stages do not report, "
              "or a time step too long for this damping: docs/metrics.md \"Status\")";
    std::fprintf(stderr, "wallbench: run %s: %s\n", status.c_str(), message.c_str());
  }
  const std::int64_t steps = sim.steps() - steps0;
  const auto& prof = sim.profile();
  json summary = {{"boundary", plugin->info().name},
                  {"boundary_version", plugin->info().version},
                  {"scenario", scenario.name},
                  {"status", status},
                  {"message", message},
                  {"fluid_particles", sim.fluid().size()},
                  {"wall_particles", sim.wall().size()},
                  {"steps", sim.steps()},
                  {"sim_time", sim.time()},
                  {"end_time", T.end},
                  {"wall_seconds", wall_seconds},
                  {"particle_steps_per_second", wall_seconds > 0 ? static_cast<double>(sim.fluid().size()) * steps / wall_seconds : 0.0},
                  {"threads", threads},
                  {"peak_memory_mb", peak_memory_mb()},
                  {"dx", scenario.physics.dx},
                  {"penetration",
                   {{"escaped_total", sim.penetration().escaped_total},
                    {"outside_max", sim.penetration().outside_max},
                    {"outside_final", sim.penetration().outside_now},
                    {"crossings", sim.penetration().crossings},
                    {"crossed_particles", sim.penetration().crossed_particles},
                    {"max_depth_over_dx", sim.penetration().max_depth / scenario.physics.dx}}},
                  {"mass", {{"initial", mass0}, {"final", sim.total_mass()}, {"removed_particles", 0}}},
                  {"energy",
                   {{"E0", L.e0},
                    {"kinetic", L.kinetic},
                    {"potential", L.potential},
                    {"internal", L.internal},
                    {"dissipated", L.dissipated},
                    {"wall_work", L.wall_work()},
                    {"wall_work_force", L.wall_work_force},
                    {"wall_work_constraint", L.wall_work_constraint},
                    {"residual", L.residual()}}},
                  {"drift",
                   {{"mass_rel", finite_or_null((sim.total_mass() - mass0) / mass0)},
                    {"energy_mech_rel", finite_or_null((L.mechanical() - L.e0) / e0)},
                    {"energy_residual_rel", finite_or_null(L.residual() / e0)},
                    {"energy_residual_max_rel", finite_or_null(res_max / e0)},
                    {"wall_work_force_rel", finite_or_null(L.wall_work_force / e0)},
                    {"wall_work_constraint_rel", finite_or_null(L.wall_work_constraint / e0)},
                    {"momentum_x_rel", finite_or_null(px / p_scale)},
                    {"momentum_y_rel", finite_or_null(py / p_scale)},
                    {"momentum_x_abs_max_rel", finite_or_null(px_max / p_scale)},
                    {"momentum_scale", p_scale},
                    {"energy_residual_bound", residual_bound}}},
                  {"symmetric", scenario.symmetric},
                  {"fair_start", fair_start(sim, rows, e0, settle_seconds)},
                  {"validation", validation(scenario, layout, rows, run.sensors, sim.fluid().size())},
                  {"boundary_summary", treatment->run_summary()},
                  {"profile_seconds",
                   {{"neighbours", prof.neighbours},
                    {"rates", prof.rates},
                    {"boundary", prof.boundary},
                    {"integrate", prof.integrate},
                    {"diagnostics", prof.diagnostics}}},
                  {"frames", vtk ? vtk->frames() : 0}};
  if (sim.walls_move() || !scenario.bodies.empty()) summary["moving_walls"] = moving_wall_summary(scenario, layout, rows, L, e0);
  if (status == "diverged" && !sim.divergence().reason.empty())
    summary["divergence"] = {
        {"reason", sim.divergence().reason}, {"step", sim.steps()}, {"time", sim.time()}, {"particle_ids", sim.divergence().particle_ids}};
  write_file_atomically(out / "summary.json", summary.dump(2));
  manifest["status"] = status;
  manifest["message"] = message;
  manifest["end_time"] = now_iso();
  manifest["exit_code"] = status == "ok"           ? kExitOk
                          : status == "diverged"   ? kExitDiverged
                          : status == "unbalanced" ? kExitUnbalanced
                                                   : kExitFailed;
  write_file_atomically(out / "run.json", manifest.dump(2));
  if (!opt.quiet)
    std::fprintf(stderr, "  %s: %lld steps, %.1f s wall, %.3g particle-steps/s, escaped %lld, energy residual %.3g %% of E0\n",
                 status.c_str(), static_cast<long long>(sim.steps()), wall_seconds, summary["particle_steps_per_second"].get<double>(),
                 static_cast<long long>(sim.penetration().escaped_total), 100.0 * L.residual() / e0);
  return manifest["exit_code"].get<int>();
}

}  // namespace wallbench
