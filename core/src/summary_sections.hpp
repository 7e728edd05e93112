#pragma once
// The sections of summary.json (docs/metrics.md), each an observer of the run: a new figure of a
// run is one more section, not an edit of a schema written in one place.
#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "probe_observer.hpp"
#include "run_observer.hpp"
#include "series_observer.hpp"

namespace wallbench {

// JSON has no NaN or infinity: a figure that is not a number is null.
inline nlohmann::json finite_or_null(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); }

// |E0|, the scale of every relative energy figure (1 J when E0 is 0).
inline double energy_scale(const EnergyLedger& L) { return std::abs(L.e0) > 0 ? std::abs(L.e0) : 1.0; }

// summary.json in the run's folder (created if need be), written atomically: it is absent while a
// run lasts (removed when it starts) and whole once it ends, so a summary always is a result.
void write_summary(const std::filesystem::path& run_folder, const nlohmann::json& summary);

// The largest |energy residual| of the rows.
double largest_energy_residual(const std::vector<SeriesRow>& rows);

// A run that reached its end time with a broken ledger is not a result (docs/metrics.md "Status"):
// "ok" becomes "unbalanced" when the largest residual exceeds time.energy_residual_bound of E0.
void judge_energy_balance(const RunContext& c, const std::vector<SeriesRow>& rows, RunOutcome& outcome);

// Who ran what, how it ended, how long it took, and the plugin's own run summary.
class RunFactsSection : public RunObserver {
 public:
  RunFactsSection(std::string boundary, std::string boundary_version, int threads)
      : boundary_(std::move(boundary)), version_(std::move(boundary_version)), threads_(threads) {}
  void summarise(const RunContext& c, const RunOutcome& outcome, nlohmann::json& summary) const override;

 private:
  std::string boundary_, version_;
  int threads_;
};

// "penetration" (docs/core.md "Penetration").
class PenetrationSection : public RunObserver {
 public:
  void summarise(const RunContext& c, const RunOutcome& outcome, nlohmann::json& summary) const override;
};

// "mass": the fluid's mass at release (kept across a resume) and at the end.
class MassSection : public RunObserver {
 public:
  void start(const RunContext& c) override { mass0_ = c.sim.total_mass(); }
  void resume(const RunContext&, const nlohmann::json& run_state) override { mass0_ = run_state.at("mass0"); }
  void save(nlohmann::json& run_state) const override { run_state["mass0"] = mass0_; }
  void summarise(const RunContext& c, const RunOutcome& outcome, nlohmann::json& summary) const override;
  double initial() const { return mass0_; }

 private:
  double mass0_ = 0.0;
};

// "energy": the ledger at the end (docs/core.md "The energy ledger").
class EnergySection : public RunObserver {
 public:
  void summarise(const RunContext& c, const RunOutcome& outcome, nlohmann::json& summary) const override;
};

// "drift": mass, energy and momentum relative to their scales, at the end and at their worst.
class DriftSection : public RunObserver {
 public:
  DriftSection(const MassSection& mass, const SeriesObserver& series) : mass_(mass), series_(series) {}
  void summarise(const RunContext& c, const RunOutcome& outcome, nlohmann::json& summary) const override;

 private:
  const MassSection& mass_;
  const SeriesObserver& series_;
};

// "fair_start": the settle phase's report and the early-time figures it is judged by.
class FairStartSection : public RunObserver {
 public:
  explicit FairStartSection(const SeriesObserver& series) : series_(series) {}
  void summarise(const RunContext& c, const RunOutcome& outcome, nlohmann::json& summary) const override;

 private:
  const SeriesObserver& series_;
};

// "validation": the scenario's figures against theory or experiment (docs/metrics.md).
class ValidationSection : public RunObserver {
 public:
  ValidationSection(const SeriesObserver& series, const ProbeObserver& probes) : series_(series), probes_(probes) {}
  void summarise(const RunContext& c, const RunOutcome& outcome, nlohmann::json& summary) const override;

 private:
  const SeriesObserver& series_;
  const ProbeObserver& probes_;
};

// "moving_walls", when the container or a wall body moves (moving_wall_figures.hpp).
class MovingWallsSection : public RunObserver {
 public:
  explicit MovingWallsSection(const SeriesObserver& series) : series_(series) {}
  void summarise(const RunContext& c, const RunOutcome& outcome, nlohmann::json& summary) const override;

 private:
  const SeriesObserver& series_;
};

}  // namespace wallbench
