#pragma once
// What watches a run (docs/core.md "A run: one loop, many observers"). RunLoop owns the time loop
// and nothing else; every output of a run (series.csv, particle files, probe CSVs, checkpoints, each
// section of summary.json) is one RunObserver. A new output format is one new observer, added to
// the list in run_case.cpp: neither the loop nor the other outputs change.
//
// A virtual call per observer per time step, never per particle or pair: the pair loops stay
// templates (sph_rates.hpp).
#include <cstdint>
#include <filesystem>
#include <string>

#include <nlohmann/json.hpp>

#include "moving_wall_figures.hpp"
#include "wallbench/scenario.hpp"
#include "wallbench/simulation.hpp"

namespace wallbench {

// What every observer may read: the run's simulation, scenario, column layout and folder.
struct RunContext {
  Simulation& sim;
  const Scenario& scenario;
  const ExtraColumns& layout;
  std::filesystem::path out;
};

// How the loop ended, for the summary and the exit code (docs/metrics.md "Status").
struct RunOutcome {
  std::string status = "ok", message;
  double wall_seconds = 0.0;    // of the time loop (the settle phase is reported on its own)
  double settle_seconds = 0.0;  // of the fair start before release
  std::int64_t first_step = 0;  // the step the loop started at (> 0 for a resumed run)
  bool ok() const { return status == "ok"; }
};

// Each hook is called on every observer in the order they were added; the loop's order is the
// files' order (a checkpoint, added last, sees this step's row and frame already written).
class RunObserver {
 public:
  virtual ~RunObserver() = default;
  // A new run, at release: the first row, the first frame.
  virtual void start(const RunContext&) {}
  // A resumed run: `run_state` is the checkpoint's "run" object, which save() filled.
  virtual void resume(const RunContext&, const nlohmann::json& /*run_state*/) {}
  // After every accepted time step.
  virtual void step(const RunContext&) {}
  // The loop stopped before time.end (diverged, failed): the state at the stop, for the post-mortem.
  virtual void stop(const RunContext&) {}
  // This observer's part of a checkpoint's "run" object (keys of its own).
  virtual void save(nlohmann::json& /*run_state*/) const {}
  // The run is over: files written once at the end.
  virtual void finish(const RunContext&) {}
  // This observer's section(s) of summary.json.
  virtual void summarise(const RunContext&, const RunOutcome&, nlohmann::json& /*summary*/) const {}
};

}  // namespace wallbench
