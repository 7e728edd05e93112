// The figure catalogue's rows (figure_catalogue.hpp). Definitions at length: docs/metrics.md; each
// legend here is the one line a table prints under it.
#include "wallbench/driver/figure_catalogue.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace wallbench::driver {

namespace {

using CF = CellFormat;

const std::vector<std::string> kSettledTanks = {"hydrostatic", "sharp_wedge", "tilted_tank", "translating_tank"};
const std::vector<std::string> kContainerMoves = {"accelerating_tank", "forced_sloshing", "rotating_tank", "spheric10_sloshing",
                                                  "translating_tank"};
const std::vector<std::string> kWallsMove = {"accelerating_tank", "flap_wavemaker",     "forced_sloshing",
                                             "lobovsky_gate",     "piston_stroke",      "piston_wavemaker",
                                             "rotating_tank",     "spheric10_sloshing", "translating_tank"};
const std::vector<std::string> kBodies = {"flap_wavemaker", "lobovsky_gate", "piston_stroke", "piston_wavemaker"};
const std::vector<std::string> kWavemakers = {"flap_wavemaker", "piston_wavemaker"};
const std::vector<std::string> kProbes = {"colagrossi_dam_break", "lobovsky_dam_break", "lobovsky_gate", "spheric10_sloshing"};

std::vector<Figure> rows() {
  // clang-format off: one row a figure, read across
  return {
      // ---- the run
      {.name = "boundary",
       .pointer = "/boundary",
       .unit = "",
       .header = "boundary",
       .legend = "the wall treatment (plugin name)",
       .section = "The run",
       .format = CF::Text,
       .comparison = Shown::Always,
       .refinement = Shown::Always},
      {.name = "dx",
       .pointer = "/driver/dx",
       .unit = "m",
       .header = "dx (m)",
       .legend = "initial fluid particle spacing (m)",
       .section = "The run",
       .format = CF::Rate,
       .comparison = Shown::Never,
       .refinement = Shown::Always,
       .producer = Producer::Driver},
      {.name = "status",
       .pointer = "/status",
       .unit = "",
       .header = "status",
       .legend = "ok | unbalanced (reached its end time, but |energy residual| exceeded time.energy_residual_bound: not a result) | "
                 "diverged (the run stopped on a blown-up state) | timeout (killed after --case-timeout) | "
                 "crashed (signal) | failed (error exit, see log.txt)",
       .section = "The run",
       .format = CF::Text,
       .comparison = Shown::Always,
       .refinement = Shown::Always},
      {.name = "fluid_particles",
       .pointer = "/fluid_particles",
       .unit = "particles",
       .header = "fluid",
       .legend = "number of fluid particles",
       .section = "The run",
       .format = CF::Count,
       .comparison = Shown::Always,
       .refinement = Shown::Always},
      {.name = "wall_particles",
       .pointer = "/wall_particles",
       .unit = "particles",
       .header = "wall",
       .legend = "number of wall particles (0 for force-only walls)",
       .section = "The run",
       .format = CF::Count,
       .comparison = Shown::Always},
      {.name = "steps",
       .pointer = "/steps",
       .unit = "steps",
       .header = "steps",
       .legend = "time steps taken",
       .section = "The run",
       .format = CF::Count,
       .comparison = Shown::Always},
      {.name = "wall_seconds",
       .pointer = "/wall_seconds",
       .unit = "s",
       .header = "wall s",
       .legend = "wall-clock time of the run (s)",
       .section = "Cost",
       .format = CF::Seconds,
       .comparison = Shown::Always,
       .refinement = Shown::Always,
       .plots = {"cost"}},
      {.name = "particle_steps_per_second",
       .pointer = "/particle_steps_per_second",
       .unit = "1/s",
       .header = "p-steps/s",
       .legend = "fluid particles x steps / wall seconds (1/s), higher is cheaper",
       .section = "Cost",
       .format = CF::Rate,
       .comparison = Shown::Always,
       .plots = {"cost"}},
      {.name = "peak_memory_mb",
       .pointer = "/peak_memory_mb",
       .unit = "MB",
       .header = "mem MB",
       .legend = "peak resident memory of the run (MB)",
       .section = "Cost",
       .format = CF::Megabytes,
       .comparison = Shown::Always},

      // ---- penetration: after the constraint stage (escaped, out max, out end) and before it
      {.name = "escaped_total",
       .pointer = "/penetration/escaped_total",
       .unit = "particles",
       .header = "escaped",
       .legend = "distinct fluid particles that were ever outside the container, checked every step AFTER the plugin's "
                 "constraint stage (what the wall finally let through; particles)",
       .section = "Penetration",
       .format = CF::Count,
       .comparison = Shown::Always,
       .refinement = Shown::Always,
       .gate = {GateKind::OneSided, true, 2},
       .rank = {RankBy::Value},
       .plots = {"sweep"}},
      {.name = "crossings",
       .pointer = "/penetration/crossings",
       .unit = "particle-steps",
       .header = "crossings",
       .legend = "particle-steps that ended outside the container BEFORE the plugin's constraint stage (a particle "
                 "outside at the end of 3 steps counts 3): what the integrator and the wall forces let through, "
                 "whether or not a constraint then returned it (particle-steps)",
       .section = "Penetration",
       .format = CF::Count,
       .refinement = Shown::IfMeasured,
       .gate = {GateKind::OneSided, true, 2},
       .rank = {RankBy::Value},
       .plots = {"sweep"}},
      {.name = "crossed_particles",
       .pointer = "/penetration/crossed_particles",
       .unit = "particles",
       .header = "crossed",
       .legend = "distinct fluid particles that ended at least one step outside BEFORE the constraint stage (particles)",
       .section = "Penetration",
       .format = CF::Count,
       .refinement = Shown::IfMeasured,
       .gate = {GateKind::OneSided, true, 2}},
      {.name = "max_depth_over_dx",
       .pointer = "/penetration/max_depth_over_dx",
       .unit = "1",
       .header = "depth/dx",
       .legend = "deepest distance behind the wall that a fluid particle reached BEFORE the constraint stage, divided "
                 "by the spacing dx (0: none crossed) (1)",
       .section = "Penetration",
       .format = CF::Fixed,
       .refinement = Shown::IfMeasured,
       .gate = {GateKind::Band, false, 0.01}},
      {.name = "outside_max",
       .pointer = "/penetration/outside_max",
       .unit = "particles",
       .header = "out max",
       .legend = "largest number of fluid particles outside at one time (after the constraint stage)",
       .section = "Penetration",
       .format = CF::Count,
       .comparison = Shown::Always,
       .refinement = Shown::Always,
       .gate = {GateKind::OneSided, false, 2}},
      {.name = "outside_final",
       .pointer = "/penetration/outside_final",
       .unit = "particles",
       .header = "out end",
       .legend = "fluid particles outside at the end (after the constraint stage)",
       .section = "Penetration",
       .format = CF::Count,
       .comparison = Shown::Always},

      // ---- mass
      {.name = "mass_rel",
       .pointer = "/drift/mass_rel",
       .unit = "1",
       .header = "mass drift",
       .legend = "(M_end - M_0)/M_0, total fluid mass (1)",
       .section = "Mass and momentum",
       .comparison = Shown::Always,
       .gate = {GateKind::Band, false, 1e-9}},
      {.name = "removed_particles",
       .pointer = "/mass/removed_particles",
       .unit = "particles",
       .header = "removed",
       .legend = "fluid particles removed from the run (by the core or a plugin; never hidden)",
       .section = "Mass and momentum",
       .format = CF::Count,
       .comparison = Shown::Never},

      // ---- energy ledger
      {.name = "energy_mech_rel",
       .pointer = "/drift/energy_mech_rel",
       .unit = "1",
       .header = "E drift",
       .legend = "(K + Φ + U - E0)/E0 at the end: kinetic + potential + internal energy change (1)",
       .section = "Energy ledger",
       .comparison = Shown::Always,
       .refinement = Shown::Always,
       .gate = {GateKind::Band, true, 2e-5},
       .plots = {"sweep"}},
      {.name = "energy_residual_rel",
       .pointer = "/drift/energy_residual_rel",
       .unit = "1",
       .header = "E residual",
       .legend = "(K + Φ + U + D - W - E0)/E0 at the end: energy created (+) or destroyed (-) without accounting, "
                 "D = viscous dissipation, W = W_force + W_constr the wall work (1)",
       .section = "Energy ledger",
       .comparison = Shown::Always,
       .refinement = Shown::Always,
       .gate = {GateKind::Band, true, 2e-5},
       .rank = {RankBy::Magnitude, 0, "|E res|", "energy_residual_abs"},
       .plots = {"sweep"}},
      {.name = "energy_residual_max_rel",
       .pointer = "/drift/energy_residual_max_rel",
       .unit = "1",
       .header = "E res max",
       .legend = "largest |K + Φ + U + D - W - E0|/E0 over the run (1)",
       .section = "Energy ledger",
       .refinement = Shown::IfMeasured,
       .gate = {GateKind::Band, true, 2e-5}},
      {.name = "wall_work_force_rel",
       .pointer = "/drift/wall_work_force_rel",
       .unit = "1",
       .header = "W_force",
       .legend = "wall work of forces, / E0 at the end: time integral of the power of the wall's accelerations and "
                 "density rates on the fluid (wall particles in the sums and wall terms), booked by the core; < 0: "
                 "the wall took energy out of the fluid (1)",
       .section = "Energy ledger",
       .refinement = Shown::IfMeasured,
       .gate = {GateKind::Band, false, 2e-5}},
      {.name = "wall_work_constraint_rel",
       .pointer = "/drift/wall_work_constraint_rel",
       .unit = "1",
       .header = "W_constr",
       .legend = "wall work of the constraint stage, / E0 at the end: the change of K + Φ made by the plugin's "
                 "position/velocity corrections, summed over the steps (0 for plugins without a constraint) (1)",
       .section = "Energy ledger",
       .refinement = Shown::IfMeasured,
       .gate = {GateKind::Band, false, 2e-5}},
      {.name = "early_wall_work_rel",
       .pointer = "/fair_start/early/wall_work_rel",
       .unit = "1",
       .header = "W 0.1 s",
       .legend = "wall work W_force + W_constr from the release to t = 0.1 s, / E0 (summary fair_start.early): how "
                 "much of the wall work is the start-up transient (1)",
       .section = "Fair start"},
      {.name = "early_wall_work_force_rel",
       .pointer = "/fair_start/early/wall_work_force_rel",
       .unit = "1",
       .header = "W_force 0.1 s",
       .legend = "the W_force part of the early wall work, / E0 (1)",
       .section = "Fair start",
       .comparison = Shown::Never},
      {.name = "early_wall_work_constraint_rel",
       .pointer = "/fair_start/early/wall_work_constraint_rel",
       .unit = "1",
       .header = "W_constr 0.1 s",
       .legend = "the W_constr part of the early wall work, / E0 (1)",
       .section = "Fair start",
       .comparison = Shown::Never},
      {.name = "early_top_rise_over_dx",
       .pointer = "/fair_start/early/top_rise_over_dx",
       .unit = "1",
       .header = "top rise/dx",
       .legend = "how far the fluid's top rose in the first rise window after release, / dx: a wall that kicks the "
                 "settled fluid lifts it (1)",
       .section = "Fair start",
       .comparison = Shown::Never,
       .absent_from = {"rotating_tank"}},

      // ---- momentum
      {.name = "momentum_x_rel",
       .pointer = "/drift/momentum_x_rel",
       .unit = "1",
       .header = "Px drift",
       .legend = "horizontal momentum at the end, P_x / (M √(g H)), M fluid mass, H fall height (1); the "
                 "scenario is symmetric, so P_x should stay 0",
       .section = "Mass and momentum",
       .comparison = Shown::IfSymmetric,
       .gate = {GateKind::Band, false, 1e-3}},
      {.name = "momentum_y_rel",
       .pointer = "/drift/momentum_y_rel",
       .unit = "1",
       .header = "Py drift",
       .legend = "vertical momentum at the end, P_y / (M √(g H)) (1)",
       .section = "Mass and momentum",
       .comparison = Shown::Never},
      {.name = "momentum_x_abs_max_rel",
       .pointer = "/drift/momentum_x_abs_max_rel",
       .unit = "1",
       .header = "|Px| max",
       .legend = "largest |P_x| / (M √(g H)) over the run (1)",
       .section = "Mass and momentum",
       .comparison = Shown::Never},

      // ---- resolution study (the driver's)
      {.name = "order_energy_residual",
       .pointer = "/driver/order_energy_residual",
       .unit = "1",
       .header = "E res order",
       .legend = "observed order of the energy residual against the next coarser spacing, ln(|e_coarse|/|e|)/ln(dx_coarse/dx); "
                 "the time integration alone would give ~2 at fixed CFL (1)",
       .section = "Resolution study",
       .format = CF::Fixed,
       .comparison = Shown::Never,
       .refinement = Shown::Always,
       .producer = Producer::Driver},
      {.name = "order_energy_mech",
       .pointer = "/driver/order_energy_mech",
       .unit = "1",
       .header = "E drift order",
       .legend = "observed order of the mechanical-energy loss against the next coarser spacing (the artificial viscosity's "
                 "dissipation, which shrinks with h at a rate set by the flow) (1)",
       .section = "Resolution study",
       .format = CF::Fixed,
       .comparison = Shown::Never,
       .refinement = Shown::Always,
       .producer = Producer::Driver},

      // ---- surge front and residual column against Martin & Moyce (1952)
      {.name = "surge_front_rms_error_Z",
       .pointer = "/validation/surge_front/rms_error_Z",
       .unit = "1",
       .header = "front rms",
       .legend = "RMS of Z_sim - Z_M&M, Z = (x_front - x0)/a, over the Martin & Moyce points with T = t√(n²g/a) ≤ T_max, "
                 "no time shift (1)",
       .section = "Surge front and residual column",
       .format = CF::Fixed,
       .refinement = Shown::IfMeasured,
       .gate = {GateKind::Band, true, 0.01},
       .rank = {RankBy::Value, 1, "front rms"},
       .plots = {"front_fit", "sweep"},
       .scenarios = {"dam_break"}},
      {.name = "surge_front_max_error_Z",
       .pointer = "/validation/surge_front/max_error_Z",
       .unit = "1",
       .header = "front max",
       .legend = "largest |Z_sim - Z_M&M| over the same points, no time shift (1)",
       .section = "Surge front and residual column",
       .format = CF::Fixed,
       .scenarios = {"dam_break"}},
      {.name = "surge_front_time_shift_T",
       .pointer = "/validation/surge_front/time_shift_T",
       .unit = "1",
       .header = "front shift T",
       .legend = "best-fit time shift s (T units) minimising the RMS of Z_sim(T - s) - Z_M&M; s > 0: the simulated "
                 "front is AHEAD of the experiment (1)",
       .section = "Surge front and residual column",
       .format = CF::Fixed,
       .refinement = Shown::IfMeasured,
       .plots = {"front_fit"},
       .scenarios = {"dam_break"}},
      {.name = "surge_front_rms_error_Z_shifted",
       .pointer = "/validation/surge_front/rms_error_Z_shifted",
       .unit = "1",
       .header = "front rms@shift",
       .legend = "RMS of Z_sim(T - s) - Z_M&M after that shift: the error of the front's shape once the start-up "
                 "offset is removed (1)",
       .section = "Surge front and residual column",
       .format = CF::Fixed,
       .refinement = Shown::IfMeasured,
       .gate = {GateKind::Band, false, 0.01},
       .plots = {"front_fit"},
       .scenarios = {"dam_break"}},
      {.name = "surge_front_slope_dZdT",
       .pointer = "/validation/surge_front/slope_dZdT",
       .unit = "1",
       .header = "front dZ/dT sim / M&M",
       .legend = "front speed: least-squares slope dZ/dT of the simulated front / of the Martin & Moyce points, over "
                 "the points' window (1)",
       .section = "Surge front and residual column",
       .format = CF::Fixed,
       .plots = {"front_fit"},
       .scenarios = {"dam_break"},
       .paired_name = "surge_front_slope_dZdT_reference",
       .paired_pointer = "/validation/surge_front/slope_dZdT_reference"},
      {.name = "residual_height_rms_error_H",
       .pointer = "/validation/residual_height/rms_error_H",
       .unit = "1",
       .header = "height rms",
       .legend = "RMS of H_sim - H_M&M, H = η/(n²a) residual column height, vs τ = t√(g/a), M&M table 6 (1)",
       .section = "Surge front and residual column",
       .format = CF::Fixed,
       .refinement = Shown::IfMeasured,
       .gate = {GateKind::Band, true, 0.01},
       .scenarios = {"dam_break"}},
      {.name = "residual_height_max_error_H",
       .pointer = "/validation/residual_height/max_error_H",
       .unit = "1",
       .header = "height max",
       .legend = "largest |H_sim - H_M&M| over the same points (1)",
       .section = "Surge front and residual column",
       .format = CF::Fixed,
       .comparison = Shown::Never,
       .scenarios = {"dam_break"}},

      // ---- hydrostatic tank: the field (interior fit) and, apart, the row next to the wall
      {.name = "hydrostatic_intercept_rel_error",
       .pointer = "/validation/hydrostatic_field/intercept_rel_error",
       .unit = "1",
       .header = "p intercept err",
       .legend = "a/(ρ0 g η) - 1, a the intercept of p = a + b z fitted to the interior particles (more than 2h "
                 "from every wall and from the free surface, in x_range), η the free-surface height, time-averaged "
                 "after settle_time (1)",
       .section = "Hydrostatic tank",
       .refinement = Shown::IfMeasured,
       .gate = {GateKind::Band, true, 0.01},
       .rank = {RankBy::Magnitude, 5, "|p err|"},
       .plots = {"hydrostatic", "sweep"},
       .scenarios = kSettledTanks},
      {.name = "hydrostatic_slope_rel_error",
       .pointer = "/validation/hydrostatic_field/slope_rel_error",
       .unit = "1",
       .header = "p slope err",
       .legend = "-b/(ρ0 g) - 1 for the slope b of the same interior fit (1)",
       .section = "Hydrostatic tank",
       .refinement = Shown::IfMeasured,
       .gate = {GateKind::Band, true, 0.01},
       .plots = {"hydrostatic"},
       .scenarios = kSettledTanks},
      {.name = "hydrostatic_wall_load_rel_error",
       .pointer = "/validation/hydrostatic_field/wall_load_rel_error",
       .unit = "1",
       .header = "wall-load err",
       .legend = "F·(-ĝ)/(M g) - 1: the walls' total force on the fluid along -g against the fluid's weight (1)",
       .section = "Hydrostatic tank",
       .refinement = Shown::IfMeasured,
       .gate = {GateKind::Band, true, 0.01},
       .plots = {"hydrostatic"},
       .scenarios = kSettledTanks},
      {.name = "hydrostatic_near_wall_row_anomaly",
       .pointer = "/validation/hydrostatic_field/near_wall_row_anomaly",
       .unit = "1",
       .header = "row-1 anomaly",
       .legend = "p_row/(ρ0 g (η - z_row)) - 1 for the FIRST particle row next to the bottom wall only (within dx/2 of "
                 "the lowest particle): the wall treatment's pressure in its contact row, not the field (the field is "
                 "p intercept err and p slope err) (1)",
       .section = "Hydrostatic tank",
       .refinement = Shown::IfMeasured,
       .gate = {GateKind::Band, false, 0.01},
       .plots = {"hydrostatic"},
       .scenarios = kSettledTanks},
      {.name = "spurious_velocity",
       .pointer = "/validation/spurious_velocity/max_over_sqrt_gH",
       .unit = "1",
       .header = "v_spurious",
       .legend = "largest fluid speed / √(gH) in a tank that should stay at rest (1)",
       .section = "Hydrostatic tank",
       .gate = {GateKind::Band, false, 0.01},
       .scenarios = kSettledTanks},
      {.name = "spurious_speed",
       .pointer = "/validation/spurious_velocity/max_speed",
       .unit = "m/s",
       .header = "v_spurious (m/s)",
       .legend = "the same largest speed in m/s",
       .section = "Hydrostatic tank",
       .comparison = Shown::Never,
       .scenarios = kSettledTanks},
      {.name = "hydrostatic_interior_intercept",
       .pointer = "/validation/hydrostatic_field/interior_intercept_pa",
       .unit = "Pa",
       .header = "p intercept (Pa)",
       .legend = "the intercept a of the interior fit p = a + b z (Pa)",
       .section = "Hydrostatic tank",
       .comparison = Shown::Never,
       .scenarios = kSettledTanks},
      {.name = "hydrostatic_interior_slope",
       .pointer = "/validation/hydrostatic_field/interior_slope_pa_per_m",
       .unit = "Pa/m",
       .header = "p slope (Pa/m)",
       .legend = "the slope b of the interior fit (Pa/m)",
       .section = "Hydrostatic tank",
       .comparison = Shown::Never,
       .scenarios = kSettledTanks},
      {.name = "hydrostatic_free_surface_height",
       .pointer = "/validation/hydrostatic_field/free_surface_height_m",
       .unit = "m",
       .header = "η (m)",
       .legend = "the free surface's height η, time-averaged after settle_time (m)",
       .section = "Hydrostatic tank",
       .comparison = Shown::Never,
       .scenarios = kSettledTanks},
      {.name = "hydrostatic_near_wall_row_pressure",
       .pointer = "/validation/hydrostatic_field/near_wall_row_pressure_pa",
       .unit = "Pa",
       .header = "p row 1 (Pa)",
       .legend = "the first row's mean pressure (Pa)",
       .section = "Hydrostatic tank",
       .comparison = Shown::Never,
       .scenarios = kSettledTanks},

      // ---- free standing wave: the first sloshing mode against linear theory
      {.name = "standing_wave_period_rel_error",
       .pointer = "/validation/standing_wave/period_rel_error",
       .unit = "1",
       .header = "T err",
       .legend = "T_sim/T_lin - 1: the first mode's period, a damped sinusoid fitted to the fluid's horizontal momentum, "
                 "against T_lin = 2π/√(g k tanh k h), k = π/L (negative: the wave runs fast) (1)",
       .section = "Standing wave",
       .refinement = Shown::IfMeasured,
       .rank = {RankBy::Magnitude, 2, "|T err|"},
       .scenarios = {"standing_wave"}},
      {.name = "standing_wave_decay_rate",
       .pointer = "/validation/standing_wave/decay_rate_per_s",
       .unit = "1/s",
       .header = "decay 1/s",
       .legend = "γ of the same fit: the amplitude decays as e^(-γ t) (1/s)",
       .section = "Standing wave",
       .scenarios = {"standing_wave"}},
      {.name = "standing_wave_decay_ratio",
       .pointer = "/validation/standing_wave/decay_ratio",
       .unit = "1",
       .header = "decay / 2νk²",
       .legend = "γ against the free-slip viscous decay 2νk² with the artificial viscosity's ν = α h c0/8 (Monaghan 2005); "
                 "no-slip walls add boundary-layer damping, so above 1 is expected for wall-particle methods (1)",
       .section = "Standing wave",
       .refinement = Shown::IfMeasured,
       .scenarios = {"standing_wave"}},
      {.name = "standing_wave_fit_rms",
       .pointer = "/validation/standing_wave/fit_rms_rel",
       .unit = "1",
       .header = "T fit rms",
       .legend = "RMS of the fit's residual / its amplitude: large when the signal is not one damped mode (1)",
       .section = "Standing wave",
       .scenarios = {"standing_wave"}},
      {.name = "standing_wave_period",
       .pointer = "/validation/standing_wave/period_s",
       .unit = "s",
       .header = "T (s)",
       .legend = "the fitted period T_sim (s)",
       .section = "Standing wave",
       .comparison = Shown::Never,
       .scenarios = {"standing_wave"}},
      {.name = "standing_wave_periods_fitted",
       .pointer = "/validation/standing_wave/periods_fitted",
       .unit = "1",
       .header = "periods",
       .legend = "how many periods the fit spans (1)",
       .section = "Standing wave",
       .comparison = Shown::Never,
       .scenarios = {"standing_wave"}},

      // ---- moving container: accelerating tank, forced sloshing
      {.name = "accel_slope_rel_error",
       .pointer = "/validation/accelerating_tank/slope_rel_error",
       .unit = "1",
       .header = "slope err",
       .legend = "(s - s_exp)/|s_exp|: the free surface's slope through the surface probes in the tank's frame, averaged over the window, "
                 "against -a_x/(g + a_y) (1)",
       .section = "Accelerating tank",
       .rank = {RankBy::Magnitude, 3, "|slope err|"},
       .scenarios = {"accelerating_tank"}},
      {.name = "accel_pressure_gradient_rel_error",
       .pointer = "/validation/accelerating_tank/pressure_gradient_rel_error",
       .unit = "1",
       .header = "∇p err",
       .legend =
           "|G - ρ0(g - a)| / |ρ0(g - a)|: the interior pressure gradient (a plane fitted to the particles 2h from walls and surface) (1)",
       .section = "Accelerating tank",
       .scenarios = {"accelerating_tank"}},
      {.name = "accel_surface_slope",
       .pointer = "/validation/accelerating_tank/surface_slope",
       .unit = "1",
       .header = "slope",
       .legend = "the measured free-surface slope s in the tank's frame (1)",
       .section = "Accelerating tank",
       .comparison = Shown::Never,
       .scenarios = {"accelerating_tank"}},
      {.name = "accel_pressure_gradient",
       .pointer = "/validation/accelerating_tank/pressure_gradient",
       .unit = "Pa/m",
       .header = "∇p (Pa/m)",
       .legend = "the fitted interior pressure gradient G, [x, y] (Pa/m)",
       .section = "Accelerating tank",
       .comparison = Shown::Never,
       .scenarios = {"accelerating_tank"}},
      {.name = "forced_sloshing_peak_ratio",
       .pointer = "/validation/forced_sloshing/peak_ratio",
       .unit = "1",
       .header = "η peak sim/lin",
       .legend = "the largest elevation at the forced-sloshing probe over linear theory's (1)",
       .section = "Forced sloshing",
       .scenarios = {"forced_sloshing"}},
      {.name = "forced_sloshing_rms_error_rel",
       .pointer = "/validation/forced_sloshing/rms_error_rel",
       .unit = "1",
       .header = "η rms/peak",
       .legend = "RMS of η - η_lin at the probe over linear theory's peak (1)",
       .section = "Forced sloshing",
       .scenarios = {"forced_sloshing"}},
      {.name = "forced_sloshing_natural_period_rel_error",
       .pointer = "/validation/forced_sloshing/natural_period_rel_error",
       .unit = "1",
       .header = "T1 err",
       .legend = "T1_fit/T1_lin - 1: the free mode's period fitted to the forced response, against 2π/√(g k tanh k h) (1)",
       .section = "Forced sloshing",
       .rank = {RankBy::Magnitude, 4, "|T1 err|"},
       .scenarios = {"forced_sloshing"}},
      {.name = "forced_sloshing_peak_elevation",
       .pointer = "/validation/forced_sloshing/peak_elevation",
       .unit = "m",
       .header = "η peak (m)",
       .legend = "the largest elevation at the probe (m)",
       .section = "Forced sloshing",
       .comparison = Shown::Never,
       .scenarios = {"forced_sloshing"}},
      {.name = "forced_sloshing_natural_period",
       .pointer = "/validation/forced_sloshing/natural_period",
       .unit = "s",
       .header = "T1 (s)",
       .legend = "the free mode's fitted period T1_fit (s)",
       .section = "Forced sloshing",
       .comparison = Shown::Never,
       .scenarios = {"forced_sloshing"}},
      {.name = "forced_sloshing_fit_rms",
       .pointer = "/validation/forced_sloshing/fit_rms_rel",
       .unit = "1",
       .header = "T1 fit rms",
       .legend = "RMS of that fit's residual / its amplitude (1)",
       .section = "Forced sloshing",
       .comparison = Shown::Never,
       .scenarios = {"forced_sloshing"}},

      // ---- moving walls: the drive's work and the loads (docs/metrics.md "Wall loads")
      {.name = "drive_work_rel",
       .pointer = "/moving_walls/drive_work_rel",
       .unit = "1",
       .header = "W_drive/E0",
       .legend = "the work the moving wall's drive did on the fluid, ∫ Σ m a_wall·v_wall dt, / E0 (part of W_force) (1)",
       .section = "Moving walls",
       .scenarios = kWallsMove},
      {.name = "drive_work",
       .pointer = "/moving_walls/drive_work",
       .unit = "J/m",
       .header = "W_drive (J/m)",
       .legend = "the same work of the drive, absolute (J per m)",
       .section = "Moving walls",
       .comparison = Shown::Never,
       .scenarios = kWallsMove},
      {.name = "wall_work_own_frame_rel",
       .pointer = "/moving_walls/wall_work_own_frame_rel",
       .unit = "1",
       .header = "W_own/E0",
       .legend = "(W_force - W_drive)/E0: the wall's work in its own frame, ~0 for a wall that neither creates nor destroys energy (1)",
       .section = "Moving walls",
       .scenarios = kWallsMove},
      {.name = "relative_speed_max",
       .pointer = "/moving_walls/relative_speed_max",
       .unit = "m/s",
       .header = "|v-v_w| max",
       .legend = "the fluid's largest speed relative to the container's rigid motion over the run: the spurious speed of a tank moving "
                 "with its water (m/s)",
       .section = "Moving walls",
       .scenarios = kContainerMoves},
      {.name = "relative_speed_final",
       .pointer = "/moving_walls/relative_speed_final",
       .unit = "m/s",
       .header = "|v-v_w| end",
       .legend = "the same relative speed at the end (m/s)",
       .section = "Moving walls",
       .comparison = Shown::Never,
       .scenarios = kContainerMoves},
      {.name = "container_fx_abs_max",
       .pointer = "/moving_walls/container_fx_abs_max",
       .unit = "N/m",
       .header = "|Fx| max",
       .legend = "the largest |horizontal force| of the fluid on the container (N per m)",
       .section = "Moving walls",
       .scenarios = kContainerMoves},
      {.name = "container_fy_abs_max",
       .pointer = "/moving_walls/container_fy_abs_max",
       .unit = "N/m",
       .header = "|Fy| max",
       .legend = "the largest |vertical force| of the fluid on the container (N per m)",
       .section = "Moving walls",
       .comparison = Shown::Never,
       .scenarios = kContainerMoves},
      {.name = "container_moment_abs_max",
       .pointer = "/moving_walls/container_moment_abs_max",
       .unit = "N m/m",
       .header = "|M| max",
       .legend = "the largest |moment| of the fluid on the container about its motion's pivot (N m per m)",
       .section = "Moving walls",
       .comparison = Shown::Never,
       .scenarios = kContainerMoves},
      // ---- wavemakers against linear wavemaker theory
      {.name = "wavemaker_H_rel_error",
       .pointer = "/validation/wavemaker/H_rel_error",
       .unit = "1",
       .header = "H err",
       .legend = "H/H_lin - 1 at the first probe: the wave height (least-squares first harmonic over the window) against linear "
                 "wavemaker theory's H/S times the stroke (1)",
       .section = "Wavemaker",
       .scenarios = kWavemakers},
      {.name = "wavemaker_H_second_over_first",
       .pointer = "/validation/wavemaker/H_second_over_first",
       .unit = "1",
       .header = "H2/H1",
       .legend = "the wave height at the second probe over the first's: 1 for an undamped wave, below it the scheme's damping (1)",
       .section = "Wavemaker",
       .scenarios = kWavemakers},
      {.name = "wavemaker_wavelength_rel_error",
       .pointer = "/validation/wavemaker/wavelength_rel_error",
       .unit = "1",
       .header = "λ err",
       .legend = "λ/λ_lin - 1: the wavelength from the phase lag between the two probes against ω² = g k tanh kh (1)",
       .section = "Wavemaker",
       .scenarios = kWavemakers},
      {.name = "wavemaker_wavelength",
       .pointer = "/validation/wavemaker/wavelength",
       .unit = "m",
       .header = "λ (m)",
       .legend = "the wavelength 2π/k from the phase lag between the two probes (m)",
       .section = "Wavemaker",
       .comparison = Shown::Never,
       .scenarios = kWavemakers},
      {.name = "wavemaker_k",
       .pointer = "/validation/wavemaker/k",
       .unit = "1/m",
       .header = "k (1/m)",
       .legend = "the wavenumber from the phase lag between the two probes (1/m)",
       .section = "Wavemaker",
       .comparison = Shown::Never,
       .scenarios = kWavemakers},

      // ---- wall bodies: each one's loads
      {.name = "body_{body}_fx_abs_max",
       .pointer = "/moving_walls/bodies/{body}/fx_abs_max",
       .unit = "N/m",
       .header = "{body} |Fx| max",
       .legend = "the largest |horizontal force| of the fluid on wall body {body} (N per m; docs/metrics.md \"Wall loads\")",
       .section = "Wall bodies",
       .scenarios = kBodies},
      {.name = "body_{body}_fy_abs_max",
       .pointer = "/moving_walls/bodies/{body}/fy_abs_max",
       .unit = "N/m",
       .header = "{body} |Fy| max",
       .legend = "the largest |vertical force| of the fluid on wall body {body} (N per m)",
       .section = "Wall bodies",
       .comparison = Shown::Never,
       .scenarios = kBodies},
      {.name = "body_{body}_moment_abs_max",
       .pointer = "/moving_walls/bodies/{body}/moment_abs_max",
       .unit = "N m/m",
       .header = "{body} |M| max",
       .legend = "the largest |moment| of the fluid on wall body {body} about its motion's pivot (N m per m)",
       .section = "Wall bodies",
       .comparison = Shown::Never,
       .scenarios = kBodies},
      {.name = "body_{body}_fx_at_release",
       .pointer = "/moving_walls/bodies/{body}/fx_at_release",
       .unit = "N/m",
       .header = "{body} Fx at release",
       .legend = "the horizontal force of the fluid on wall body {body} at release, the settled fluid at rest (N per m)",
       .section = "Wall bodies",
       .comparison = Shown::Never,
       .scenarios = kBodies},
      {.name = "body_{body}_fy_at_release",
       .pointer = "/moving_walls/bodies/{body}/fy_at_release",
       .unit = "N/m",
       .header = "{body} Fy at release",
       .legend = "the vertical force of the fluid on wall body {body} at release (N per m)",
       .section = "Wall bodies",
       .comparison = Shown::Never,
       .scenarios = kBodies},

      // ---- wall pressure probes against experiment (one set of figures per probe)
      {.name = "probe_{probe}_rms_error_over_rhogH",
       .pointer = "/validation/probes/{probe}/rms_error_over_rhogH",
       .unit = "1",
       .header = "{probe} rms/ρgH",
       .legend = "RMS of p/(ρgH) at probe {probe} minus the experiment's, at the experiment's points T = t√(g/H) in the impact window (1)",
       .section = "Pressure probes",
       .format = CF::Fixed,
       .refinement = Shown::IfMeasured,
       .rank = {RankBy::Value, 6, "probe rms"},
       .plots = {"sweep"},
       .scenarios = kProbes},
      {.name = "probe_{probe}_first_peak_p_over_rhogH",
       .pointer = "/validation/probes/{probe}/first_peak_p_over_rhogH",
       .unit = "1",
       .header = "{probe} peak/ρgH sim / exp",
       .legend = "first pressure peak at probe {probe}, p/(ρgH): the largest value within ΔT = 0.5 after the "
                 "arrival (first T with p/(ρgH) > 0.1), simulation / experiment (the same rule for both) (1)",
       .section = "Pressure probes",
       .format = CF::Fixed,
       .scenarios = kProbes,
       .paired_name = "probe_{probe}_reference_first_peak_p_over_rhogH",
       .paired_pointer = "/validation/probes/{probe}/reference_first_peak_p_over_rhogH"},
      {.name = "probe_{probe}_first_peak_T",
       .pointer = "/validation/probes/{probe}/first_peak_T",
       .unit = "1",
       .header = "{probe} peak T sim / exp",
       .legend = "T = t√(g/H) of that first peak, simulation / experiment (1)",
       .section = "Pressure probes",
       .format = CF::Fixed,
       .scenarios = kProbes,
       .paired_name = "probe_{probe}_reference_first_peak_T",
       .paired_pointer = "/validation/probes/{probe}/reference_first_peak_T"},
      {.name = "probe_{probe}_first_impulse",
       .pointer = "/validation/probes/{probe}/first_impulse",
       .unit = "1",
       .header = "{probe} impulse sim / exp",
       .legend = "impulse of the first impact at probe {probe}: ∫ p/(ρgH) dT over the first peak's window [T_a, T_a + 0.5] "
                 "= I/(ρ H √(gH)), I = ∫ p dt; simulation / experiment (the same rule for both) (1)",
       .section = "Pressure probes",
       .format = CF::Fixed,
       .scenarios = kProbes,
       .paired_name = "probe_{probe}_reference_first_impulse",
       .paired_pointer = "/validation/probes/{probe}/reference_first_impulse"},
      {.name = "probe_{probe}_first_arrival_T",
       .pointer = "/validation/probes/{probe}/first_arrival_T",
       .unit = "1",
       .header = "{probe} arrival T sim / exp",
       .legend = "T = t√(g/H) of the first impact's arrival at probe {probe}, the first T in the window with p/(ρgH) > 0.1; "
                 "simulation / experiment (1)",
       .section = "Pressure probes",
       .format = CF::Fixed,
       .comparison = Shown::Never,
       .scenarios = kProbes,
       .paired_name = "probe_{probe}_reference_first_arrival_T",
       .paired_pointer = "/validation/probes/{probe}/reference_first_arrival_T"},
      {.name = "probe_{probe}_max_p_over_rhogH",
       .pointer = "/validation/probes/{probe}/max_p_over_rhogH",
       .unit = "1",
       .header = "p_max {probe}/ρgH",
       .legend = "largest pressure at probe {probe} over the run, divided by ρgH (1)",
       .section = "Pressure probes",
       .format = CF::Fixed,
       .scenarios = kProbes},

      // ---- the plugin's own facts
      {.name = "n_used",
       .pointer = "/boundary_summary/fitted_shape/n",
       .unit = "1",
       .header = "n_used",
       .legend = "exponent n of the 2nP well that catenary_2np fitted to, and used as, a container that is not a 2nP "
                 "well (boundary_summary.fitted_shape.n; – for every other plugin) (1)",
       .section = "The plugin's own",
       .format = CF::Count,
       .refinement = Shown::IfMeasured,
       .producer = Producer::Plugin,
       .plugin = "catenary_2np"},
      {.name = "run_away_reflections",
       .pointer = "/boundary_summary/run_away_reflections",
       .unit = "particles",
       .header = "reflections",
       .legend = "fluid particles a plugin's run-away guard returned inside (ghost_tangent by default, ferrari with run_away = reflect: "
                 "their constraint stage) "
                 "(particles)",
       .section = "The plugin's own",
       .format = CF::Count,
       .comparison = Shown::Never,
       .producer = Producer::Plugin,
       .plugin = "ghost_tangent"},
  };
  // clang-format on
}

// Summary values that are not figures. A subtree entry ends with "/".
std::vector<Context> context_rows() {
  return {
      {"/boundary_version", "the plugin's version (run.json has its path and hash)"},
      {"/scenario", "the scenario's name"},
      {"/message", "the run's closing message (why it stopped, for a status other than ok)"},
      {"/symmetric", "whether the scenario is symmetric: it decides whether Px drift is a figure of merit"},
      {"/dx", "the scenario's spacing, an input"},
      {"/end_time", "the scenario's end time, an input"},
      {"/sim_time", "the simulated time reached (equal to end_time for a finished run)"},
      {"/frames", "how many particle files were written"},
      {"/threads", "the OpenMP threads of the run"},
      {"/profile_seconds/", "wall seconds per stage of the step (docs/performance.md): a profile, not a result"},
      {"/energy/", "the ledger's absolute terms (J per m); the figures are their relative forms under /drift"},
      {"/mass/initial", "the fluid's mass at release (kg per m), the reference of mass drift"},
      {"/mass/final", "the fluid's mass at the end (kg per m); its relative change is mass drift"},
      {"/drift/energy_residual_bound", "the scenario's bound on |E residual| that decides status unbalanced, an input"},
      {"/drift/momentum_scale", "M √(g H), the scale of the momentum figures"},
      {"/fair_start/settle/", "the settling before release: how it ran and ended (docs/metrics.md \"Fair start\")"},
      {"/fair_start/early/at_s", "the end of the early window, an input"},
      {"/fair_start/early/window_s", "the early window's length, an input"},
      {"/fair_start/early/rise_window_s", "the top-rise window's length, an input"},
      {"/boundary_summary/", "the plugin's own facts (docs/plugins/<name>.md); the figures taken from them are rows"},
      {"/validation/surge_front/T_max", "the last Martin & Moyce time compared, an input"},
      {"/validation/surge_front/column_height", "the column's height, an input"},
      {"/validation/surge_front/column_width", "the column's width a, an input"},
      {"/validation/surge_front/n2", "n² = height/width of the column, an input"},
      {"/validation/surge_front/origin_x", "the wall the front is measured from, an input"},
      {"/validation/surge_front/points", "how many reference points were compared"},
      {"/validation/surge_front/points_shifted", "how many reference points the shifted comparison used"},
      {"/validation/surge_front/reference", "the reference's citation"},
      {"/validation/surge_front/reference_file", "the reference data file"},
      {"/validation/surge_front/window_T", "the compared window in T, an input"},
      {"/validation/residual_height/points", "how many reference points were compared"},
      {"/validation/residual_height/reference", "the reference's citation"},
      {"/validation/residual_height/tau_max", "the last compared τ, an input"},
      {"/validation/hydrostatic_field/expected_intercept_pa", "ρ0 g η, the reference of the intercept"},
      {"/validation/hydrostatic_field/expected_slope_pa_per_m", "-ρ0 g, the reference of the slope"},
      {"/validation/hydrostatic_field/near_wall_row_expected_pa", "ρ0 g (η - z_row), the reference of the row-1 pressure"},
      {"/validation/hydrostatic_field/interior_samples", "how many interior particle samples the fit used"},
      {"/validation/hydrostatic_field/samples", "how many time samples were averaged"},
      {"/validation/hydrostatic_field/settle_time", "the time after which the field is averaged, an input"},
      {"/validation/standing_wave/depth", "the water depth h, an input"},
      {"/validation/standing_wave/length", "the tank length L, an input"},
      {"/validation/standing_wave/fit_from", "the time the fit starts, an input"},
      {"/validation/standing_wave/samples", "how many series rows the fit used"},
      {"/validation/standing_wave/start_period_s", "the period guess that starts the fit"},
      {"/validation/standing_wave/theory_period_s", "linear theory's T_lin, the reference"},
      {"/validation/standing_wave/nu_artificial_m2_per_s", "α h c0/8, the artificial viscosity's ν (Monaghan 2005)"},
      {"/validation/standing_wave/viscous_decay_rate_per_s", "2νk², the reference of the decay ratio"},
      {"/validation/accelerating_tank/expected_slope", "-a_x/(g + a_y), the reference of the slope"},
      {"/validation/accelerating_tank/expected_pressure_gradient", "ρ0(g - a), the reference of the gradient"},
      {"/validation/accelerating_tank/window", "the averaging window, an input"},
      {"/validation/forced_sloshing/depth", "the water depth, an input"},
      {"/validation/forced_sloshing/forcing_period", "the forcing's period, an input"},
      {"/validation/forced_sloshing/natural_period_theory", "linear theory's T1, the reference"},
      {"/validation/forced_sloshing/peak_elevation_theory", "linear theory's peak elevation, the reference"},
      {"/validation/forced_sloshing/probe", "the surface probe compared, an input"},
      {"/validation/wavemaker/type", "piston or flap, an input"},
      {"/validation/wavemaker/kh", "k h of linear theory for the forcing period, an input"},
      {"/validation/wavemaker/H_over_S_theory", "linear wavemaker theory's H/S (Dean & Dalrymple 1991)"},
      {"/validation/wavemaker/H_theory", "H/S times the stroke, the reference height"},
      {"/validation/wavemaker/wavelength_theory", "2π/k of linear theory, the reference wavelength"},
      {"/validation/wavemaker/window", "the fit window, an input"},
      {"/validation/wavemaker/probes",
       "each probe's fit (H, crest-to-trough H, its error, the fit's RMS, or why it was refused); "
       "the first probe's error and the ratio of the two heights are the figures"},
      {"/validation/probes/{probe}/face_length", "the sensor's face, an input"},
      {"/validation/probes/{probe}/sample_rate_hz", "the sensor's sampling rate, an input"},
      {"/validation/probes/{probe}/points", "how many reference points were compared"},
      {"/validation/probes/{probe}/reference", "the reference's citation"},
      {"/validation/probes/{probe}/rhogH_pa", "ρ g H, the pressure scale"},
      {"/validation/probes/{probe}/window_T", "the impact window in T, an input"},
  };
}

const char* kPlaceholders[] = {"{probe}", "{body}"};

std::string replace_all(std::string s, const std::string& from, const std::string& to) {
  for (std::size_t at = s.find(from); at != std::string::npos; at = s.find(from, at + to.size())) s.replace(at, from.size(), to);
  return s;
}

// `pointer` matches `pattern` where the pattern's placeholder stands for one key of any name.
bool pointer_matches(const std::string& pattern, const std::string& pointer) {
  for (const char* p : kPlaceholders) {
    const auto at = pattern.find(p);
    if (at == std::string::npos) continue;
    const std::string head = pattern.substr(0, at), tail = pattern.substr(at + std::string(p).size());
    if (pointer.size() <= head.size() + tail.size() || pointer.compare(0, head.size(), head) != 0) return false;
    if (pointer.compare(pointer.size() - tail.size(), tail.size(), tail) != 0) return false;
    const std::string key = pointer.substr(head.size(), pointer.size() - head.size() - tail.size());
    return key.find('/') == std::string::npos;
  }
  return pattern == pointer;
}

}  // namespace

const char* Figure::family_placeholder() const {
  for (const char* p : kPlaceholders)
    if (pointer.find(p) != std::string::npos) return p;
  return nullptr;
}

std::string Figure::family_object() const {
  const char* p = family_placeholder();
  return p ? pointer.substr(0, pointer.find(p) - 1) : std::string();
}

Figure Figure::member(const std::string& key) const {
  const char* p = family_placeholder();
  if (!p) return *this;
  Figure f = *this;
  for (std::string* s : {&f.name, &f.pointer, &f.header, &f.legend, &f.paired_name, &f.paired_pointer}) *s = replace_all(*s, p, key);
  return f;
}

const std::vector<Figure>& figure_catalogue() {
  static const std::vector<Figure> all = rows();
  return all;
}

const std::vector<Context>& summary_context() {
  static const std::vector<Context> all = context_rows();
  return all;
}

const Figure* find_figure(const std::string& name) {
  for (const auto& f : figure_catalogue())
    if (f.name == name) return &f;
  return nullptr;
}

Figure figure(const std::string& name) {
  if (const Figure* f = find_figure(name)) return *f;
  for (const auto& f : figure_catalogue()) {
    const char* p = f.family_placeholder();
    if (!p) continue;
    const std::string head = f.name.substr(0, f.name.find(p)), tail = f.name.substr(f.name.find(p) + std::string(p).size());
    if (name.size() > head.size() + tail.size() && name.compare(0, head.size(), head) == 0 &&
        name.compare(name.size() - tail.size(), tail.size(), tail) == 0)
      return f.member(name.substr(head.size(), name.size() - head.size() - tail.size()));
  }
  throw std::logic_error("figure catalogue: no figure named '" + name + "'");
}

double figure_value(const nlohmann::json& row, const std::string& name) {
  try {
    const nlohmann::json::json_pointer p(figure(name).pointer);
    if (!row.is_object() || !row.contains(p) || !row.at(p).is_number()) return std::nan("");
    return row.at(p).get<double>();
  } catch (const nlohmann::json::exception&) {
    return std::nan("");
  }
}

// Consecutive rows of one family are expanded member by member (P1's figures, then P3's), so a
// table keeps each probe's or body's columns together.
std::vector<Figure> expand_families(const std::vector<Figure>& figures, const std::vector<nlohmann::json>& rows) {
  std::vector<Figure> out;
  for (std::size_t i = 0; i < figures.size();) {
    const Figure& f = figures[i];
    if (!f.family()) {
      out.push_back(f);
      ++i;
      continue;
    }
    std::size_t end = i + 1;
    while (end < figures.size() && figures[end].family() && figures[end].family_object() == f.family_object()) ++end;
    std::vector<std::string> keys;  // sorted, as the summaries' objects are
    const nlohmann::json::json_pointer object(f.family_object());
    for (const auto& r : rows) {
      if (!r.is_object() || !r.contains(object) || !r.at(object).is_object()) continue;
      for (auto it = r.at(object).begin(); it != r.at(object).end(); ++it)
        if (std::find(keys.begin(), keys.end(), it.key()) == keys.end()) keys.push_back(it.key());
    }
    std::sort(keys.begin(), keys.end());
    for (const auto& k : keys)
      for (std::size_t j = i; j < end; ++j) out.push_back(figures[j].member(k));
    i = end;
  }
  return out;
}

// A paired figure (the reference beside the simulation) is named by its row.
bool names_a_figure(const std::string& pointer) {
  for (const auto& f : figure_catalogue())
    if (pointer_matches(f.pointer, pointer) || (!f.paired_pointer.empty() && pointer_matches(f.paired_pointer, pointer))) return true;
  return false;
}

namespace {

bool is_context(const std::string& pointer) {
  for (const auto& c : summary_context()) {
    if (c.pointer.back() == '/') {
      if (pointer.compare(0, c.pointer.size(), c.pointer) == 0) return true;
    } else if (pointer_matches(c.pointer, pointer)) {
      return true;
    }
  }
  return false;
}

void collect_unlisted(const nlohmann::json& j, const std::string& at, std::vector<std::string>& out) {
  if (j.is_object()) {  // an empty object has no leaves
    for (auto it = j.begin(); it != j.end(); ++it) collect_unlisted(*it, at + "/" + it.key(), out);
    return;
  }
  if (!names_a_figure(at) && !is_context(at)) out.push_back(at);
}

}  // namespace

std::vector<std::string> unlisted_leaves(const nlohmann::json& summary) {
  std::vector<std::string> out;
  collect_unlisted(summary, "", out);
  return out;
}

}  // namespace wallbench::driver
