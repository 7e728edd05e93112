#pragma once
// The particle files of `wallbench run` (README.md "Outputs").
#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "wallbench/particles.hpp"

namespace wallbench {

// ParaView series: vtk/fluid_NNNNN.vtu and vtk/wall_NNNNN.vtu (ASCII UnstructuredGrid with
// velocity, density, pressure, id, type and the physical time as field data), listed in
// particles.pvd, which is rewritten after every frame so that a partial run opens.
class VtkSeries {
 public:
  explicit VtkSeries(std::filesystem::path dir);
  void write_frame(double time, const FluidParticles& fluid, const WallParticles& wall);
  int frames() const { return frames_; }
  // The frames written so far, for checkpoints. restore() lists exactly those frames in
  // particles.pvd again and deletes any later frame files (written after the checkpoint).
  nlohmann::json state() const;
  void restore(const nlohmann::json& state);

 private:
  void write_pvd() const;
  std::filesystem::path dir_;
  int frames_ = 0;
  std::vector<std::pair<double, std::string>> entries_;  // (time, "part:file")
};

}  // namespace wallbench
