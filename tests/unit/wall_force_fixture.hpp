#pragma once
// Shared by test_plugin_monaghan_kos.cpp, test_plugin_monaghan_2005.cpp, test_plugin_lennard_jones.cpp:
// loads a force-type wall plugin, sets it up in a container, and evaluates its wall acceleration
// on single fluid particles placed relative to one of its boundary markers.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <memory>
#include <string>

#include <nlohmann/json.hpp>

#include "wallbench/geometry/container.hpp"
#include "wallbench/host/plugin_host.hpp"
#include "wallbench/plugin_api.hpp"
#include "wall_test_physics.hpp"

namespace wallbench::test {

class WallForceProbe {
 public:
  WallForceProbe(const std::string& plugin, const nlohmann::json& params, geometry::ContainerPtr container,
                 Physics ph = wall_test_physics(1.0))  // a dam-break-like case, H = 1 m
      : container_(std::move(container)), ph_(ph) {
    plugin_ = PluginHost::load(std::filesystem::path(WALLBENCH_PLUGIN_DIR) / ("libwallbench_" + plugin + ".so"));
    treatment_ = plugin_->create(ParameterSet::resolve(plugin_->info().parameters, params, "test"));
    FluidParticles none;
    SetupContext setup{*container_, ph_, none};
    treatment_->setup(setup, wall_);
  }

  const WallParticles& wall() const { return wall_; }
  const Physics& physics() const { return ph_; }
  BoundaryTreatment& treatment() { return *treatment_; }

  // The marker nearest to the middle of the wall closest to the container's centre (far from corners).
  std::size_t middle_marker() const {
    const geometry::Point2 c = (container_->lower_left() + container_->upper_right()) * 0.5;
    const geometry::Point2 w = container_->closest(c).point;
    std::size_t best = 0;
    double dbest = 1e300;
    for (std::size_t b = 0; b < wall_.size(); ++b) {
      const double d = std::hypot(wall_.x[b] - w.x, wall_.y[b] - w.y);
      if (d < dbest) {
        dbest = d;
        best = b;
      }
    }
    return best;
  }
  geometry::Point2 normal(std::size_t b) const { return {wall_.nx[b], wall_.ny[b]}; }
  geometry::Point2 tangent(std::size_t b) const { return {wall_.ny[b], -wall_.nx[b]}; }  // rot(−90°) n
  geometry::Point2 position(std::size_t b) const { return {wall_.x[b], wall_.y[b]}; }

  // Wall acceleration on one fluid particle at p with velocity v (fluid at ρ0, c0).
  geometry::Point2 acceleration(geometry::Point2 p, geometry::Point2 v = {0, 0}) {
    FluidParticles f = one_fluid_particle(ph_, p, v);
    WallTerms out;
    out.resize_and_zero(1);
    StepContext ctx{*container_, ph_, 0.0, 1e-4, 0, nullptr};
    treatment_->add_wall_terms(ctx, f, wall_, out);
    return {out.ax[0], out.ay[0]};
  }
  double max_time_step(geometry::Point2 p) {
    FluidParticles f = one_fluid_particle(ph_, p, {0, 0});
    StepContext ctx{*container_, ph_, 0.0, 1e-4, 0, nullptr};
    return treatment_->max_time_step(ctx, f);
  }

 private:
  geometry::ContainerPtr container_;
  Physics ph_;
  std::shared_ptr<LoadedPlugin> plugin_;
  std::shared_ptr<BoundaryTreatment> treatment_;
  WallParticles wall_;
};

// |a × b| / (|a||b|): zero when parallel.
inline double sin_angle(geometry::Point2 a, geometry::Point2 b) { return std::abs(a.cross(b)) / (a.norm() * b.norm()); }

}  // namespace wallbench::test
