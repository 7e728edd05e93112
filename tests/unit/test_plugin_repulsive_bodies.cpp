// The repulsive-force treatments (monaghan_kos, monaghan_2005, lennard_jones) on wall bodies besides
// the container (plugin_api.hpp WallBody; common/container_frame.hpp BodyFrame): one marker line per
// body, published with its body; each body's fixed-wall law evaluated in that body's frame (a moved,
// turned body gives the fixed body's force on the relative position and velocity, turned); the
// stiffness bound of a particle between two bodies from the sum of both bodies' ω².
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "wall_test_physics.hpp"
#include "wallbench/geometry/container.hpp"
#include "wallbench/host/plugin_host.hpp"
#include "wallbench/plugin_api.hpp"

using namespace wallbench;
using geometry::Container;
using geometry::Point2;

namespace {

const char* const kPlugins[] = {"monaghan_kos", "monaghan_2005", "lennard_jones"};

// A plugin set up in a 2 m × 1 m box with the given solid bodies (at rest at set-up), evaluated on
// one fluid particle with the bodies at the kinematics given.
class BodiesProbe {
 public:
  BodiesProbe(const std::string& plugin, std::vector<geometry::ContainerPtr> bodies)
      : container_(Container::box(2.0, 1.0)), bodies_(std::move(bodies)), ph_(test::wall_test_physics(1.0)) {
    lib_ = PluginHost::load(std::filesystem::path(WALLBENCH_PLUGIN_DIR) / ("libwallbench_" + plugin + ".so"));
    EXPECT_TRUE(lib_->info().moving_walls.bodies) << plugin;
    treatment_ = lib_->create(ParameterSet::resolve(lib_->info().parameters, nullptr, "test"));
    motion_.bodies.push_back(WallBody{container_.get(), BodyKinematics{}, container_.get(), "container"});
    for (std::size_t k = 0; k < bodies_.size(); ++k)
      motion_.bodies.push_back(WallBody{bodies_[k].get(), BodyKinematics{}, bodies_[k].get(), "body" + std::to_string(k + 1)});
    FluidParticles none;
    SetupContext setup{*container_, ph_, none, &motion_};
    treatment_->setup(setup, wall_);
  }

  // Body k (≥ 1) placed by `kin` (moving) for the evaluations that follow; an empty one: at rest.
  void move(std::size_t k, const BodyKinematics& kin) {
    motion_.bodies[k].kinematics = kin;
    placed_ = kin.moving ? Container::placed(bodies_[k - 1], {kin.pivot0, kin.displacement, kin.cos_angle, kin.sin_angle}) : bodies_[k - 1];
    motion_.bodies[k].placed = placed_.get();
  }

  Point2 acceleration(Point2 p, Point2 v) {
    FluidParticles f = test::one_fluid_particle(ph_, p, v);
    WallTerms out;
    out.resize_and_zero(1);
    StepContext ctx{*container_, ph_, 0.0, 1e-4, 0, nullptr, &motion_};
    treatment_->add_wall_terms(ctx, f, wall_, out);
    return {out.ax[0], out.ay[0]};
  }
  double max_time_step(Point2 p) {
    FluidParticles f = test::one_fluid_particle(ph_, p, {0, 0});
    StepContext ctx{*container_, ph_, 0.0, 1e-4, 0, nullptr, &motion_};
    return treatment_->max_time_step(ctx, f);
  }

  const WallParticles& wall() const { return wall_; }
  const Physics& physics() const { return ph_; }
  const Container& body(std::size_t k) const { return *bodies_[k - 1]; }

  // The marker of body k whose normal is closest to n and that lies nearest to `near`.
  std::size_t marker(std::size_t k, Point2 n, Point2 near) const {
    std::size_t best = wall_.size();
    double dbest = std::numeric_limits<double>::infinity();
    for (std::size_t b = 0; b < wall_.size(); ++b) {
      if (static_cast<std::size_t>(wall_.body[b]) != k || wall_.nx[b] * n.x + wall_.ny[b] * n.y < 1.0 - 1e-12) continue;
      const double d = std::hypot(wall_.x[b] - near.x, wall_.y[b] - near.y);
      if (d < dbest) {
        dbest = d;
        best = b;
      }
    }
    return best;
  }

 private:
  geometry::ContainerPtr container_;
  std::vector<geometry::ContainerPtr> bodies_;
  geometry::ContainerPtr placed_;
  Physics ph_;
  std::shared_ptr<LoadedPlugin> lib_;
  std::shared_ptr<BoundaryTreatment> treatment_;
  WallMotion motion_;
  WallParticles wall_;
};

// A solid box body [x0, x0 + w] × [y0, y0 + h].
geometry::ContainerPtr solid_box(double x0, double y0, double w, double h) { return Container::solid(Container::box(w, h, {x0, y0})); }

}  // namespace

TEST(PluginRepulsiveBodies, OneMarkerLinePerBodyPublishedWithItsBody) {
  for (const char* plugin : kPlugins) {
    const auto box = solid_box(0.9, 0.3, 0.2, 0.4);
    BodiesProbe probe(plugin, {box});
    const auto& wall = probe.wall();
    EXPECT_FALSE(wall.joins_sums) << plugin;
    EXPECT_FALSE(wall.positions_change) << plugin;
    std::size_t on_container = 0, on_body = 0;
    double lo = std::numeric_limits<double>::infinity(), hi = -lo;
    for (std::size_t b = 0; b < wall.size(); ++b) {
      if (wall.body[b] == 0) {
        ++on_container;
        continue;
      }
      ASSERT_EQ(wall.body[b], 1) << plugin;
      ++on_body;
      // On the body's faces, or `offset` behind them inside the solid (signed_distance < 0 there).
      const double d = box->signed_distance({wall.x[b], wall.y[b]});
      lo = std::min(lo, d);
      hi = std::max(hi, d);
    }
    const double dx = probe.physics().dx, offset = std::string(plugin) == "lennard_jones" ? 0.5 * dx : 0.0;
    // Each line at the fluid spacing along its perimeter (the container's 6 m, the body's 1.2 m).
    EXPECT_NEAR(on_container, (6.0 + 8.0 * offset) / dx, 1.0) << plugin;
    EXPECT_NEAR(on_body, (1.2 - 8.0 * offset) / dx, 1.0) << plugin;
    EXPECT_NEAR(lo, -offset, 1e-9) << plugin;
    EXPECT_NEAR(hi, -offset, 1e-9) << plugin;
  }
}

// The relative form: a body moved by d, turned by θ about its pivot, translating at U and turning
// at ω acts on a particle at x_w = to_world(p) with v_w = R v + v_b(x_w) as the body at rest acts
// on p with v, turned by R (v enters monaghan_kos's approach factor).
TEST(PluginRepulsiveBodies, AMovingBodyActsInItsOwnFrame) {
  for (const char* plugin : kPlugins) {
    BodiesProbe probe(plugin, {solid_box(0.9, 0.3, 0.2, 0.4)});
    const auto& ph = probe.physics();
    const std::size_t b = probe.marker(1, {1.0, 0.0}, {1.1, 0.5});
    ASSERT_LT(b, probe.wall().size()) << plugin;
    const Point2 n{probe.wall().nx[b], probe.wall().ny[b]}, t{n.y, -n.x};
    const Point2 p = Point2{probe.wall().x[b], probe.wall().y[b]} + n * (0.5 * ph.dx) + t * (0.2 * ph.dx);
    const Point2 v = n * (-0.02 * ph.eos.c0) + t * 0.3;
    const Point2 a0 = probe.acceleration(p, v);
    ASSERT_GT(a0.dot(n), 0.0) << plugin;
    const double dt0 = probe.max_time_step(p);

    BodyKinematics k;
    k.pivot0 = {1.0, 0.5};
    k.displacement = {0.03, -0.01};
    k.angle = 0.2;
    k.cos_angle = std::cos(k.angle);
    k.sin_angle = std::sin(k.angle);
    k.velocity = {0.5, -0.2};
    k.omega = 0.3;
    k.moving = true;
    probe.move(1, k);
    const Point2 xw = k.to_world(p), vw = k.rotate(v) + k.velocity_at(xw);
    const Point2 aw = probe.acceleration(xw, vw), expected = k.rotate(a0);
    EXPECT_NEAR(aw.x, expected.x, 1e-9 * a0.norm()) << plugin;
    EXPECT_NEAR(aw.y, expected.y, 1e-9 * a0.norm()) << plugin;
    if (std::isfinite(dt0)) EXPECT_NEAR(probe.max_time_step(xw), dt0, 1e-9 * dt0) << plugin;
    // The world position without the body's motion: the fixed body's force there is not this one.
    if (std::string(plugin) == "monaghan_kos") {
      const Point2 a_abs = probe.acceleration(xw, k.rotate(v));
      EXPECT_GT((a_abs - aw).norm(), 1e-3 * a0.norm()) << "the approach factor must see the relative velocity";
    }
  }
}

// ω_a² is a sum over every boundary particle acting on a, whichever body it is on: a particle in a
// 0.75 dx gap between the floor and a body's bottom face takes 1/dt² = 1/dt_floor² + 1/dt_body².
TEST(PluginRepulsiveBodies, StiffnessBoundSumsOverBodies) {
  for (const char* plugin : {"monaghan_2005", "lennard_jones"}) {
    const double dx = test::wall_test_physics(1.0).dx, gap = 0.75 * dx, lift = 0.5;
    const Point2 p{1.0 + 0.3 * dx, 0.5 * gap};
    BodiesProbe both(plugin, {solid_box(0.8, gap, 0.4, 0.3)});
    BodiesProbe floor_only(plugin, {});
    BodiesProbe body_only(plugin, {solid_box(0.8, gap + lift, 0.4, 0.3)});
    const double dt_both = both.max_time_step(p), dt_floor = floor_only.max_time_step(p),
                 dt_body = body_only.max_time_step(p + Point2{0.0, lift});
    ASSERT_TRUE(std::isfinite(dt_floor) && std::isfinite(dt_body)) << plugin;
    EXPECT_NEAR(1.0 / (dt_both * dt_both), 1.0 / (dt_floor * dt_floor) + 1.0 / (dt_body * dt_body), 1e-9 / (dt_both * dt_both)) << plugin;
    EXPECT_LT(dt_both, std::min(dt_floor, dt_body)) << plugin;
  }
}
