#pragma once
// The figures of moving-wall scenarios (docs/metrics.md "Wall loads", "Surface probes",
// "Accelerating tank", "Forced sloshing"): the series columns they add (SeriesRow::extra), filled
// each row from the state, and their summary sections from the rows at the end.
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "run_series.hpp"
#include "wallbench/scenario.hpp"
#include "wallbench/simulation.hpp"

namespace wallbench {

// Where each group sits in SeriesRow::extra (npos: the scenario has none).
struct ExtraColumns {
  static constexpr std::size_t npos = static_cast<std::size_t>(-1);
  std::vector<std::string> names;
  std::size_t container = npos;     // drive_work, container_fx, _fy, _moment, _dx, _dy, _angle
  std::size_t drive = npos;         // drive_work when only wall bodies move (else in the container group)
  std::size_t bodies = npos;        // <body>_fx, _fy, _moment, _dx, _dy, _angle of each wall body
  std::size_t surface = npos;       // surface_<name> of each surface probe
  std::size_t accelerating = npos;  // accel_surface_slope, accel_pressure_gx, accel_pressure_gy
  explicit ExtraColumns(const Scenario& s);
};

// The row's extra columns from the state; `tank` is the fluid in the container's frame.
void sample_extra_columns(const Simulation& sim, const FluidParticles& tank, const ExtraColumns& layout, SeriesRow& row);

// summary.json "moving_walls": the drive's work, the container's and each wall body's largest loads.
nlohmann::json moving_wall_summary(const Scenario& s, const ExtraColumns& layout, const std::vector<SeriesRow>& rows,
                                   const EnergyLedger& ledger, double e0);

// The validation sections these scenarios add, into `v`.
void moving_wall_validation(const Scenario& s, const ExtraColumns& layout, const std::vector<SeriesRow>& rows, std::size_t fluid_particles,
                            nlohmann::json& v);

}  // namespace wallbench
