#include "particle_files_observer.hpp"

#include <cmath>

#include "run_loop.hpp"

namespace wallbench {
using nlohmann::json;

void ParticleFilesObserver::start(const RunContext& c) {
  next_ = c.sim.time();
  frame(c);
  next_ += c.scenario.time.output_interval;
}

void ParticleFilesObserver::resume(const RunContext&, const json& r) {
  next_ = r.at("next_frame");
  vtk_.restore(r.at("vtk"));
}

void ParticleFilesObserver::step(const RunContext& c) {
  if (c.sim.time() >= next_ - 1e-12) {
    frame(c);
    next_ = next_due(c.sim.time(), next_, c.scenario.time.output_interval);
  }
}

void ParticleFilesObserver::stop(const RunContext& c) {
  // A state that is not finite any more would be a frame of NaN, which ParaView cannot open.
  if (std::isfinite(c.sim.ledger().kinetic)) frame(c);
}

void ParticleFilesObserver::save(json& run_state) const {
  run_state["vtk"] = vtk_.state();
  run_state["next_frame"] = next_;
}

void ParticleFilesObserver::summarise(const RunContext&, const RunOutcome&, json& summary) const { summary["frames"] = vtk_.frames(); }

}  // namespace wallbench
