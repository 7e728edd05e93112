#pragma once
// The run's checkpoints (docs/core.md "Checkpoints and resume"): at time.checkpoint_at (kept) and
// every time.checkpoint_every (the two newest kept), never at the end (the run is complete). Added
// after every other observer that steps, so that a checkpoint describes exactly the files its
// step has written and a resumed run starts from them.
#include <string>

#include "run_checkpoint.hpp"
#include "run_observer.hpp"
#include "wallbench/parameters.hpp"

namespace wallbench {

class RunLoop;

class CheckpointObserver : public RunObserver {
 public:
  // `loop` collects every observer's state; `identity` is what a checkpoint must match to resume
  // (the resolved scenario, the plugin and its parameters, the thread count).
  CheckpointObserver(const RunLoop& loop, const std::filesystem::path& out, nlohmann::json identity)
      : loop_(loop), folder_(out), identity_(std::move(identity)) {}
  void start(const RunContext& c) override;
  void resume(const RunContext& c, const nlohmann::json& run_state) override;
  void step(const RunContext& c) override;
  void save(nlohmann::json& run_state) const override;

 private:
  void write(const RunContext& c, bool keep);
  const RunLoop& loop_;
  CheckpointFolder folder_;
  nlohmann::json identity_;
  // What a run without particle files still records, so that every checkpoint has one form (the
  // particle files' observer replaces both).
  nlohmann::json no_particle_files_;
  double next_ = 0.0;        // when the next periodic checkpoint is due
  bool at_written_ = false;  // the time.checkpoint_at one
};

// The identity of a run's checkpoints (see CheckpointObserver).
nlohmann::json checkpoint_identity(const Scenario& scenario, const ParameterSet& params, const std::string& plugin, int threads);

}  // namespace wallbench
