#include "moving_wall_figures.hpp"

#include <algorithm>
#include <cmath>

#include "wallbench/forced_response.hpp"
#include "wallbench/surface_probe.hpp"
#include "wallbench/wave_record.hpp"
#include "wallbench/wave_theory.hpp"

namespace wallbench {
using nlohmann::json;

namespace {
json finite_or_null(double v) { return std::isfinite(v) ? json(v) : json(nullptr); }

// The surface elevations of every probe, in the container's frame (surface_probe.hpp).
std::vector<double> surface_elevations(const Simulation& sim, const FluidParticles& f) {
  const auto& ph = sim.physics();
  std::vector<double> volume(f.size());
  for (std::size_t i = 0; i < f.size(); ++i) volume[i] = f.mass[i] / f.rho[i];
  const auto w = [&](double r) { return ph.kernel.w(r); };
  std::vector<double> out;
  for (const auto& p : sim.scenario().surface_probes)
    out.push_back(surface_probe::surface_elevation(f.x.data(), f.y.data(), volume.data(), f.size(), p.x, w, ph.kernel.support(), ph.dx));
  return out;
}

// The accelerating tank's row: the surface slope through the probes and the interior pressure
// plane, over particles a support from the wall and below the fitted surface by a support.
void accelerating_tank_row(const Simulation& sim, const FluidParticles& f, const std::vector<double>& elevations, double* out) {
  const auto& s = sim.scenario();
  std::vector<double> xs;
  for (const auto& p : s.surface_probes) xs.push_back(p.x);
  const auto line = surface_probe::fit_line(xs, elevations);
  out[0] = line.slope;
  out[1] = out[2] = NAN;
  if (!line.ok) return;
  const double margin = s.physics.kernel.support();
  std::vector<double> mask(f.size(), 0.0);
  for (std::size_t i = 0; i < f.size(); ++i) {
    const bool below = f.y[i] < line.intercept + line.slope * f.x[i] - margin;
    mask[i] = below && s.container->signed_distance({f.x[i], f.y[i]}) > margin ? 1.0 : 0.0;
  }
  const auto plane = surface_probe::fit_pressure_plane(f.x.data(), f.y.data(), f.p.data(), mask.data(), f.size());
  if (!plane.ok) return;
  out[1] = plane.gx;
  out[2] = plane.gy;
}

double mean_over(const std::vector<SeriesRow>& rows, std::size_t column, double from, double to) {
  double sum = 0.0;
  int count = 0;
  for (const auto& r : rows)
    if (r.t >= from && r.t <= to && column < r.extra.size() && std::isfinite(r.extra[column])) {
      sum += r.extra[column];
      ++count;
    }
  return count ? sum / count : NAN;
}

json accelerating_tank_figures(const Scenario& s, const ExtraColumns& layout, const std::vector<SeriesRow>& rows) {
  const auto& a = s.accelerating_tank;
  const double g = s.physics.gravity_magnitude();
  const double slope = mean_over(rows, layout.accelerating, a.from, a.to);
  const double gx = mean_over(rows, layout.accelerating + 1, a.from, a.to), gy = mean_over(rows, layout.accelerating + 2, a.from, a.to);
  const double expected = wave_theory::accelerating_tank_slope(a.acceleration.x, a.acceleration.y, g);
  const auto [ex, ey] = wave_theory::accelerating_tank_pressure_gradient(s.physics.eos.rho0, a.acceleration.x, a.acceleration.y, g);
  return {{"surface_slope", finite_or_null(slope)},
          {"expected_slope", expected},
          {"slope_rel_error", finite_or_null(expected != 0.0 ? (slope - expected) / std::abs(expected) : NAN)},
          {"pressure_gradient", {finite_or_null(gx), finite_or_null(gy)}},
          {"expected_pressure_gradient", {ex, ey}},
          {"pressure_gradient_rel_error", finite_or_null(std::hypot(gx - ex, gy - ey) / std::hypot(ex, ey))},
          {"window", {a.from, a.to}}};
}

json forced_sloshing_figures(const Scenario& s, const ExtraColumns& layout, const std::vector<SeriesRow>& rows, std::size_t particles) {
  const auto& fs = s.forced_sloshing;
  const auto& ph = s.physics;
  const double g = ph.gravity_magnitude();
  std::size_t k = 0;
  while (k < s.surface_probes.size() && s.surface_probes[k].name != fs.probe) ++k;
  const double x = s.surface_probes[k].x - s.container->lower_left().x;
  const double depth = fs.depth > 0 ? fs.depth : static_cast<double>(particles) * ph.dx * ph.dx / fs.length;
  const double Omega = 2.0 * M_PI / fs.period;
  // The still level: the probe's elevation at release (the fluid at rest in the tank at t = 0).
  const double still = !rows.empty() && layout.surface + k < rows.front().extra.size() ? rows.front().extra[layout.surface + k] : NAN;
  std::vector<double> t, eta, theory;
  for (const auto& r : rows)
    if (r.t >= fs.from && layout.surface + k < r.extra.size() && std::isfinite(r.extra[layout.surface + k])) {
      t.push_back(r.t);
      eta.push_back(r.extra[layout.surface + k]);
      theory.push_back(wave_theory::forced_sloshing_elevation(x, r.t, fs.amplitude, Omega, fs.length, depth, g));
    }
  const double mean = still;
  double peak_sim = 0.0, peak_theory = 0.0, err2 = 0.0;
  for (std::size_t j = 0; j < eta.size(); ++j) {
    peak_sim = std::max(peak_sim, std::abs(eta[j] - mean));
    peak_theory = std::max(peak_theory, std::abs(theory[j]));
    err2 += (eta[j] - mean - theory[j]) * (eta[j] - mean - theory[j]);
  }
  const double omega1 = wave_theory::natural_frequency(1, fs.length, depth, g);
  // The free mode is sought within ±30 % of theory, on the side of the band away from Ω.
  const double lo = Omega < omega1 ? std::max(0.7 * omega1, 1.05 * Omega) : 0.7 * omega1;
  const double hi = Omega < omega1 ? 1.3 * omega1 : std::min(1.3 * omega1, 0.95 * Omega);
  const auto fit = forced_response::fit_free_mode(t, eta, Omega, lo, hi);
  const double natural = 2.0 * M_PI / omega1;
  return {{"probe", fs.probe},
          {"depth", depth},
          {"forcing_period", fs.period},
          {"peak_elevation", finite_or_null(peak_sim)},
          {"peak_elevation_theory", peak_theory},
          {"peak_ratio", finite_or_null(peak_theory > 0 ? peak_sim / peak_theory : NAN)},
          {"rms_error_rel", finite_or_null(peak_theory > 0 && !eta.empty() ? std::sqrt(err2 / eta.size()) / peak_theory : NAN)},
          {"natural_period_theory", natural},
          {"natural_period", finite_or_null(fit.ok ? fit.period : NAN)},
          {"natural_period_rel_error", finite_or_null(fit.ok ? (fit.period - natural) / natural : NAN)},
          {"fit_rms_rel", finite_or_null(fit.rms_rel)}};
}
// The paddle's waves at the probes against linear wavemaker theory (docs/metrics.md "Wavemaker").
json wavemaker_figures(const Scenario& s, const ExtraColumns& layout, const std::vector<SeriesRow>& rows) {
  const auto& w = s.wavemaker;
  const double g = s.physics.gravity_magnitude();
  const double omega = 2.0 * M_PI / w.period;
  const double k_theory = wave_theory::wavenumber(omega, w.depth, g);
  const double kh = k_theory * w.depth;
  const double ratio = w.type == "flap" ? wave_theory::flap_height_to_stroke(kh) : wave_theory::piston_height_to_stroke(kh);
  const double H_theory = ratio * w.stroke;
  json probes = json::array();
  std::vector<double> xs, phases;
  for (const auto& name : w.probes) {
    std::size_t k = 0;
    while (k < s.surface_probes.size() && s.surface_probes[k].name != name) ++k;
    std::vector<double> t, eta;
    for (const auto& r : rows)
      if (layout.surface + k < r.extra.size()) {
        t.push_back(r.t);
        eta.push_back(r.extra[layout.surface + k]);
      }
    const auto fit = wave_record::fit_wave(t, eta, omega, w.from, w.to);
    json p = {{"probe", name},
              {"x", s.surface_probes[k].x},
              {"H", finite_or_null(fit.ok ? fit.height : NAN)},
              {"H_rel_error", finite_or_null(fit.ok ? (fit.height - H_theory) / H_theory : NAN)},
              {"H_crest_trough", finite_or_null(fit.ok ? fit.crest_to_trough_height : NAN)},
              {"fit_rms_rel", finite_or_null(fit.ok ? fit.rms_rel : NAN)}};
    if (!fit.ok) p["refused"] = fit.reason;
    if (fit.ok) {
      xs.push_back(s.surface_probes[k].x);
      phases.push_back(fit.phase);
    }
    probes.push_back(p);
  }
  json out = {{"type", w.type},
              {"kh", kh},
              {"H_over_S_theory", ratio},
              {"H_theory", H_theory},
              {"wavelength_theory", 2.0 * M_PI / k_theory},
              {"window", {w.from, w.to}},
              {"probes", probes}};
  // The table's figure is the first probe's (nearest the paddle beyond its evanescent modes); a
  // second one gives the height kept over the distance between them (the scheme's damping of a
  // progressive wave) and the wavenumber from their phase lag.
  out["H_rel_error"] = probes.front().at("H_rel_error");
  if (probes.size() == 2 && probes[0].at("H").is_number() && probes[1].at("H").is_number())
    out["H_second_over_first"] = probes[1].at("H").get<double>() / probes[0].at("H").get<double>();
  if (xs.size() == 2) {
    const auto kw = wave_record::wavenumber_from_phases(xs[0], phases[0], xs[1], phases[1], k_theory);
    out["k"] = finite_or_null(kw.ok ? kw.k : NAN);
    out["wavelength"] = finite_or_null(kw.ok ? kw.wavelength : NAN);
    out["wavelength_rel_error"] = finite_or_null(kw.ok ? (kw.wavelength * k_theory / (2.0 * M_PI) - 1.0) : NAN);
  }
  return out;
}
}  // namespace

ExtraColumns::ExtraColumns(const Scenario& s) {
  if (s.container_motion.moves()) {
    container = names.size();
    for (const char* n : {"drive_work", "container_fx", "container_fy", "container_moment", "container_dx", "container_dy",
                          "container_angle", "relative_speed_max"})
      names.push_back(n);
  }
  if (!s.container_motion.moves() && s.walls_move()) {
    drive = names.size();
    names.push_back("drive_work");
  }
  if (!s.bodies.empty()) {
    bodies = names.size();
    for (const auto& b : s.bodies)
      for (const char* n : {"_fx", "_fy", "_moment", "_dx", "_dy", "_angle"}) names.push_back(b.name + n);
  }
  if (!s.surface_probes.empty()) {
    surface = names.size();
    for (const auto& p : s.surface_probes) names.push_back("surface_" + p.name);
  }
  if (s.accelerating_tank.enabled) {
    accelerating = names.size();
    for (const char* n : {"accel_surface_slope", "accel_pressure_gx", "accel_pressure_gy"}) names.push_back(n);
  }
}

void sample_extra_columns(const Simulation& sim, const FluidParticles& tank, const ExtraColumns& layout, SeriesRow& r) {
  r.extra.assign(layout.names.size(), NAN);
  if (layout.container != ExtraColumns::npos) {
    double fx = 0.0, fy = 0.0, moment = 0.0;
    sim.container_load(fx, fy, moment);
    const BodyKinematics& k = sim.container_kinematics();
    double speed2 = 0.0;  // the fluid's largest speed relative to the wall's rigid motion (tank frame)
    for (std::size_t i = 0; i < tank.size(); ++i) speed2 = std::max(speed2, tank.vx[i] * tank.vx[i] + tank.vy[i] * tank.vy[i]);
    const std::vector<double> v = {sim.ledger().drive_work, fx, fy, moment, k.displacement.x, k.displacement.y, k.angle, std::sqrt(speed2)};
    std::copy(v.begin(), v.end(), r.extra.begin() + static_cast<std::ptrdiff_t>(layout.container));
  }
  if (layout.drive != ExtraColumns::npos) r.extra[layout.drive] = sim.ledger().drive_work;
  if (layout.bodies != ExtraColumns::npos) {
    const auto& bodies = sim.wall_motion().bodies;
    for (std::size_t b = 1; b < bodies.size(); ++b) {
      double fx = 0.0, fy = 0.0, moment = 0.0;
      sim.body_load(b, fx, fy, moment);
      const BodyKinematics& k = bodies[b].kinematics;
      const std::vector<double> v = {fx, fy, moment, k.displacement.x, k.displacement.y, k.angle};
      std::copy(v.begin(), v.end(), r.extra.begin() + static_cast<std::ptrdiff_t>(layout.bodies + 6 * (b - 1)));
    }
  }
  if (layout.surface == ExtraColumns::npos) return;
  const auto elevations = surface_elevations(sim, tank);
  std::copy(elevations.begin(), elevations.end(), r.extra.begin() + static_cast<std::ptrdiff_t>(layout.surface));
  if (layout.accelerating != ExtraColumns::npos) accelerating_tank_row(sim, tank, elevations, &r.extra[layout.accelerating]);
}

json moving_wall_summary(const Scenario& s, const ExtraColumns& layout, const std::vector<SeriesRow>& rows, const EnergyLedger& L,
                         double e0) {
  json bodies = json::object();
  for (std::size_t b = 0; layout.bodies != ExtraColumns::npos && b < s.bodies.size(); ++b) {
    double loads[3] = {0.0, 0.0, 0.0};
    for (const auto& r : rows)
      for (std::size_t k = 0; k < 3 && layout.bodies + 6 * b + k < r.extra.size(); ++k)
        loads[k] = std::max(loads[k], std::abs(r.extra[layout.bodies + 6 * b + k]));
    // The load at release (the first row): after the fair start, the water at rest against the body.
    const auto at_release = [&](std::size_t k) {
      return !rows.empty() && layout.bodies + 6 * b + k < rows.front().extra.size()
                 ? finite_or_null(rows.front().extra[layout.bodies + 6 * b + k])
                 : json(nullptr);
    };
    bodies[s.bodies[b].name] = {{"fx_abs_max", loads[0]},
                                {"fy_abs_max", loads[1]},
                                {"moment_abs_max", loads[2]},
                                {"fx_at_release", at_release(0)},
                                {"fy_at_release", at_release(1)}};
  }
  double fx = 0.0, fy = 0.0, moment = 0.0, speed = 0.0, speed_final = NAN;
  for (const auto& r : rows) {
    if (layout.container == ExtraColumns::npos || layout.container + 7 >= r.extra.size()) continue;
    fx = std::max(fx, std::abs(r.extra[layout.container + 1]));
    fy = std::max(fy, std::abs(r.extra[layout.container + 2]));
    moment = std::max(moment, std::abs(r.extra[layout.container + 3]));
    speed = std::max(speed, r.extra[layout.container + 7]);
    speed_final = r.extra[layout.container + 7];
  }
  json out = {{"drive_work", L.drive_work},
              {"drive_work_rel", finite_or_null(L.drive_work / e0)},
              {"wall_work_own_frame_rel", finite_or_null((L.wall_work_force - L.drive_work) / e0)}};
  if (layout.container != ExtraColumns::npos) {  // the container's group: only a moving container has it
    out["container_fx_abs_max"] = fx;
    out["container_fy_abs_max"] = fy;
    out["container_moment_abs_max"] = moment;
    out["relative_speed_max"] = speed;
    out["relative_speed_final"] = finite_or_null(speed_final);
  }
  if (!bodies.empty()) out["bodies"] = bodies;
  return out;
}

void moving_wall_validation(const Scenario& s, const ExtraColumns& layout, const std::vector<SeriesRow>& rows, std::size_t particles,
                            json& v) {
  if (s.accelerating_tank.enabled) v["accelerating_tank"] = accelerating_tank_figures(s, layout, rows);
  if (s.forced_sloshing.enabled) v["forced_sloshing"] = forced_sloshing_figures(s, layout, rows, particles);
  if (s.wavemaker.enabled) v["wavemaker"] = wavemaker_figures(s, layout, rows);
}

}  // namespace wallbench
