#pragma once
// The particle files (wallbench/vtk_series.hpp): a frame at release, every time.output_interval,
// and at a stop while the state is still finite. Added only when the run writes particle files.
#include "run_observer.hpp"
#include "wallbench/vtk_series.hpp"

namespace wallbench {

class ParticleFilesObserver : public RunObserver {
 public:
  explicit ParticleFilesObserver(const std::filesystem::path& out) : vtk_(out) {}
  void start(const RunContext& c) override;
  void resume(const RunContext& c, const nlohmann::json& run_state) override;
  void step(const RunContext& c) override;
  void stop(const RunContext& c) override;
  void save(nlohmann::json& run_state) const override;
  void summarise(const RunContext& c, const RunOutcome& outcome, nlohmann::json& summary) const override;

 private:
  void frame(const RunContext& c) { vtk_.write_frame(c.sim.time(), c.sim.fluid(), c.sim.wall()); }
  VtkSeries vtk_;
  double next_ = 0.0;  // when the next frame is due
};

}  // namespace wallbench
