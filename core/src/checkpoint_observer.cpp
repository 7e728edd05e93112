#include "checkpoint_observer.hpp"

#include "run_loop.hpp"

namespace wallbench {
using nlohmann::json;

json checkpoint_identity(const Scenario& scenario, const ParameterSet& params, const std::string& plugin, int threads) {
  return {{"format", kRunCheckpointFormat},
          {"scenario", scenario.resolved},
          {"plugin", {{"name", plugin}, {"parameters", params.values()}}},
          {"threads", threads}};
}

void CheckpointObserver::start(const RunContext& c) {
  no_particle_files_ = {{"vtk", nullptr}, {"next_frame", c.sim.time()}};
  next_ = c.scenario.time.checkpoint_every;
}

void CheckpointObserver::resume(const RunContext&, const json& r) {
  no_particle_files_ = {{"vtk", nullptr}, {"next_frame", r.at("next_frame")}};
  next_ = r.at("next_checkpoint");
  at_written_ = r.at("checkpoint_at_written");
}

void CheckpointObserver::step(const RunContext& c) {
  if (!before_end(c)) return;
  const auto& T = c.scenario.time;
  if (!at_written_ && T.checkpoint_at > 0 && c.sim.time() >= T.checkpoint_at) {
    at_written_ = true;
    write(c, true);
  }
  if (T.checkpoint_every > 0 && c.sim.time() >= next_ - 1e-12) {
    next_ = next_due(c.sim.time(), next_, T.checkpoint_every);
    write(c, false);
  }
}

void CheckpointObserver::save(json& run_state) const {
  run_state["next_checkpoint"] = next_;
  run_state["checkpoint_at_written"] = at_written_;
}

void CheckpointObserver::write(const RunContext& c, bool keep) {
  json run_state = no_particle_files_;
  loop_.save(run_state);
  json state = identity_;
  state["simulation"] = c.sim.checkpoint();
  state["run"] = run_state;
  folder_.write(c.sim.steps(), state, keep);
}

}  // namespace wallbench
