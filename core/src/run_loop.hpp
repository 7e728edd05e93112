#pragma once
// The owner of a run's time loop (docs/core.md "A run: one loop, many observers"): it advances the
// simulation until time.end, a divergence, time.max_steps or an error, and tells its observers at
// each stage. What a run writes is the observers' business, not the loop's.
#include <algorithm>
#include <cmath>
#include <memory>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "run_observer.hpp"

namespace wallbench {

class RunLoop {
 public:
  RunLoop(RunContext context, bool quiet) : context_(std::move(context)), quiet_(quiet) {}

  // Observers are called in the order they are added.
  template <class Observer, class... Args>
  Observer& add(Args&&... args) {
    observers_.push_back(std::make_unique<Observer>(std::forward<Args>(args)...));
    return static_cast<Observer&>(*observers_.back());
  }

  void start();                                  // a new run, at release
  void resume(const nlohmann::json& run_state);  // a checkpoint's "run" object
  // Steps to the end; a loop that stops short calls every observer's stop().
  RunOutcome run(double settle_seconds);
  void finish();
  // Every observer's part of a checkpoint's "run" object, added to `run_state`.
  void save(nlohmann::json& run_state) const;
  nlohmann::json summary(const RunOutcome& outcome) const;
  const RunContext& context() const { return context_; }

 private:
  RunContext context_;
  bool quiet_;
  std::vector<std::unique_ptr<RunObserver>> observers_;
};

// Each output is due at a multiple of its interval; a step that jumps past several schedules the
// next one after it.
inline double next_due(double time, double due, double interval) {
  return due + interval * std::max(1.0, std::floor((time - due) / interval) + 1.0);
}

// Whether the simulation is short of time.end, or has reached it (to a relative 1e-12: the last
// step lands on it). Two tests, not one negated: a time that is not a number is neither.
inline bool before_end(const RunContext& c) { return c.sim.time() < c.scenario.time.end * (1.0 - 1e-12); }
inline bool reached_end(const RunContext& c) { return c.sim.time() >= c.scenario.time.end * (1.0 - 1e-12); }

}  // namespace wallbench
