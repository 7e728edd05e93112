#pragma once
// The wall-treatment plugin API: the one interface between the fixed SPH core and a boundary
// treatment. A plugin is a shared library whose entry points WALLBENCH_REGISTER_PLUGIN
// (plugin_export.hpp) exports. The host checks the API version before touching anything else,
// then the ABI tag (plugin_abi.hpp), and keeps the library loaded for as long as any object it
// created lives (LAMMPS plugin style).
//
// Stages (the plugin declares which it uses, as a LAMMPS fix declares its mask):
//   1. setup               place wall particles from the geometry (arc-length sampling)
//   2. wall particles      particles that join the fluid's continuity and momentum sums; the
//                          plugin refreshes them before each evaluation (ghosts) and advances
//                          their own state after the step (dynamic boundary density)
//   3. wall terms          extra accelerations / density rates on fluid particles near the wall;
//                          the core computes their power for the energy ledger
//   4. constraint          geometric correction of positions and velocities after the step; the
//                          core measures the energy it changes and books it as wall work
//   5. state               save/load for checkpoints
// Each stage is one virtual call per step over all particles: per-pair work stays inside the
// plugin's own compiled loops.
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include <boost/config.hpp>
#include <nlohmann/json.hpp>

#include "wallbench/neighbour_grid.hpp"
#include "wallbench/parameters.hpp"
#include "wallbench/particles.hpp"
#include "wallbench/physics.hpp"
#include "wallbench/geometry/container.hpp"

// 2: PluginInfo::containers (the containers a treatment supports, checked by the host).
#define WALLBENCH_PLUGIN_API_VERSION 2u

namespace wallbench {

// The containers a treatment supports, declared up front. The host checks them against the
// scenario's container before setup and refuses a pair it does not support (exit 2; `compare`
// shows the pair as "unsupported"), naming the corner and the plugins that do support it
// (docs/writing-a-plugin.md "Containers"). Corners are the container's sharp corners
// (geometry::Container::corners, turning angle above 30°), their angle measured through the fluid.
struct ContainerSupport {
  double min_corner_angle_deg = 0.0;   // the sharpest corner the treatment holds (0: any)
  bool reentrant_corners = true;       // corners above 180° (a notch or step pointing into the fluid)
  std::string limitation;              // why, with its source: printed with a refusal
};

struct PluginInfo {
  std::string name;        // the name used in scenarios (boundary.name, --boundary)
  std::string version;     // the plugin's own version
  std::string summary;     // one line: what the treatment does
  std::string reference;   // full citation, with equation numbers
  std::vector<ParameterSpec> parameters;
  ContainerSupport containers;
};

// Everything a plugin may read at set-up.
struct SetupContext {
  const geometry::Container& container;
  const Physics& physics;
  const FluidParticles& fluid;   // the initial fluid
};

// Everything a plugin may read during a step.
struct StepContext {
  const geometry::Container& container;
  const Physics& physics;
  double time;         // time of the state being evaluated (s)
  double dt;           // current step (s)
  std::int64_t step;
  // The core's fluid neighbour grid, current for `fluid` in the stage it is passed to
  // (wall terms; not in refresh/constraint, where it is null).
  const NeighbourGrid* fluid_grid = nullptr;
};

enum Stage : unsigned {
  kStageWallParticles = 1u << 0,   // wall particles join the sums (refresh_wall_particles is called)
  kStageAdvanceWall   = 1u << 1,   // advance_wall_particles is called after each step
  kStageWallTerms     = 1u << 2,   // add_wall_terms is called in each evaluation
  kStageConstraint    = 1u << 3,   // constrain is called after each step
  kStageTimeStep      = 1u << 4,   // max_time_step is consulted
};

// BOOST_SYMBOL_VISIBLE: plugins build with hidden visibility; the type's vtable and typeinfo must
// still be one across the host and every library (dynamic_cast, exceptions).
class BOOST_SYMBOL_VISIBLE BoundaryTreatment {
 public:
  virtual ~BoundaryTreatment() = default;

  // Bitwise OR of Stage flags.
  virtual unsigned stages() const = 0;

  // Stage 1. Place wall particles (any that join the sums, or markers for display) and precompute.
  // A limit that only setup can see (a fitted shape that does not hold the fluid) is reported by
  // throwing UnsupportedContainer (wallbench/errors.hpp), never by running into a divergence.
  virtual void setup(const SetupContext& ctx, WallParticles& wall) = 0;

  // Stage 2. Called before every evaluation of the rates with the predicted fluid state.
  virtual void refresh_wall_particles(const StepContext&, const FluidParticles&, WallParticles&) {}
  // Stage 2. Called once per step after the core advanced the fluid (dt = the step just taken).
  virtual void advance_wall_particles(const StepContext&, WallParticles&) {}

  // Stage 3. Add wall accelerations and density rates to `out` (zeroed by the core).
  virtual void add_wall_terms(const StepContext&, const FluidParticles&, const WallParticles&, WallTerms&) {}

  // Stage 4. Correct positions/velocities of fluid particles after the step.
  virtual void constrain(const StepContext&, FluidParticles&) {}

  // An upper bound on the step this treatment can take (stiff repulsive forces).
  virtual double max_time_step(const StepContext&, const FluidParticles&) const {
    return std::numeric_limits<double>::infinity();
  }

  // Stage 5. Internal state for checkpoints (anything not in FluidParticles/WallParticles).
  virtual nlohmann::json save_state() const { return nlohmann::json::object(); }
  virtual void load_state(const nlohmann::json&) {}

  // Extra facts for summary.json (e.g. "approximated the container by a fitted 2nP well").
  virtual nlohmann::json run_summary() const { return nlohmann::json::object(); }
};

}  // namespace wallbench
