// Wall bodies besides the container (docs/core.md "Wall bodies"): the solid view's conventions
// (geometry::Container::solid), the scenario's "bodies" (fill clipped, bad input named), particles
// a body sweeps through counted as outside, wall particles carried with their own body, and each
// fluid particle's wall force booked to the walls within its reach.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "test_support.hpp"
#include "wallbench/errors.hpp"
#include "wallbench/geometry/container.hpp"
#include "wallbench/scenario.hpp"
#include "wallbench/simulation.hpp"

using namespace wallbench;
using geometry::Container;
using geometry::Point2;

namespace {

// A plate 0.09 m thick about the segment (0.5, 0.105)–(0.5, 0.5): the box [0.455, 0.545] ×
// [0.105, 0.5]; its faces lie between the pool's lattice lines, so no lattice point ties dx/2 or 0.
geometry::ContainerPtr plate() {
  return Container::solid_from_json({{"type", "plate"}, {"from", {0.5, 0.105}}, {"to", {0.5, 0.5}}, {"thickness", 0.09}},
                                    "case.json: /bodies/0/shape");
}

nlohmann::json pool_with_body(const nlohmann::json& body) {
  return {{"name", "wall_bodies"},
          {"container", {{"type", "box"}, {"width", 1.0}, {"height", 1.0}}},
          {"bodies", nlohmann::json::array({body})},
          {"fluid", {{{"min", {0.0, 0.0}}, {"max", {1.0, 0.3}}}}},
          {"resolution", {{"dx", 0.02}}},
          {"physics", {{"gravity", {0.0, 0.0}}, {"c0", 10.0}}},
          {"settle", {{"enabled", false}}},
          {"time", {{"end", 1.0}}}};
}

nlohmann::json plate_body(const nlohmann::json& motion = nullptr) {
  nlohmann::json b = {{"name", "piston"}, {"shape", {{"type", "plate"}, {"from", {0.5, 0.105}}, {"to", {0.5, 0.5}}, {"thickness", 0.09}}}};
  if (!motion.is_null()) b["motion"] = motion;
  return b;
}

Scenario load(const std::string& name, const nlohmann::json& spec) {
  const auto dir = test::temp_dir(name);
  return load_scenario(test::write_json(dir / "scenario.json", spec), {});
}

// One wall particle on the container's floor (body 0) and one on the plate's left face (body 1),
// neither regenerated: the core carries each with its own body.
class TwoBodies final : public BoundaryTreatment {
 public:
  unsigned stages() const override { return kStageWallParticles; }
  void setup(const SetupContext& ctx, WallParticles& wall) override {
    bodies = ctx.motion ? ctx.motion->bodies.size() : 0;
    wall.joins_sums = true;
    wall.push_back(0.2, -0.01, 0.0, 0.0, 1000.0, 0.0, 10.0, 0.4, 0.0, 1.0, 0, -1, 0);
    wall.push_back(0.46, 0.2, 0.0, 0.0, 1000.0, 0.0, 10.0, 0.4, -1.0, 0.0, 0, -1, 1);
  }
  void refresh_wall_particles(const StepContext& ctx, const FluidParticles&, WallParticles& wall) override {
    const BodyKinematics& k = ctx.motion->bodies[1].kinematics;
    max_floor_error = std::max(max_floor_error, std::abs(wall.x[0] - 0.2) + std::abs(wall.vx[0]));
    max_body_error = std::max(max_body_error, std::abs(wall.x[1] - (0.46 + k.displacement.x)) + std::abs(wall.vx[1] - k.velocity.x));
    max_placed_error = std::max(max_placed_error, std::abs(ctx.motion->bodies[1].where().lower_left().x - (0.455 + k.displacement.x)));
  }
  std::size_t bodies = 0;
  double max_floor_error = 0.0, max_body_error = 0.0, max_placed_error = 0.0;
};

// A uniform wall acceleration (1, 0) on every fluid particle: the loads then count particles.
class UniformPush final : public BoundaryTreatment {
 public:
  unsigned stages() const override { return kStageWallTerms; }
  void setup(const SetupContext&, WallParticles&) override {}
  void add_wall_terms(const StepContext&, const FluidParticles& fluid, WallParticles&, WallTerms& out) override {
    for (std::size_t i = 0; i < fluid.size(); ++i) out.ax[i] += 1.0;
  }
};

}  // namespace

TEST(SolidBody, TheFluidSideIsOutsideThePolygonWithNormalsIntoTheFluid) {
  const auto body = plate();
  EXPECT_TRUE(body->inside({0.3, 0.3}));   // fluid side
  EXPECT_FALSE(body->inside({0.5, 0.3}));  // in the solid
  EXPECT_NEAR(body->signed_distance({0.3, 0.3}), 0.155, 1e-12);
  EXPECT_NEAR(body->signed_distance({0.5, 0.3}), -0.045, 1e-12);
  const auto w = body->closest({0.3, 0.3});
  EXPECT_NEAR(w.point.x, 0.455, 1e-12);
  EXPECT_NEAR(w.normal.x, -1.0, 1e-12);         // out of the solid, towards the point
  EXPECT_NEAR(w.tangent.x, w.normal.y, 1e-12);  // tangent = normal turned by −90°
  EXPECT_NEAR(w.tangent.y, -w.normal.x, 1e-12);
  // Samples: normals into the fluid, tangents the normal turned by −90°, order along the tangent.
  const auto samples = body->sample_by_arc_length(0.02);
  ASSERT_GT(samples.size(), 40u);
  for (std::size_t i = 0; i < samples.size(); ++i) {
    const auto& s = samples[i];
    const Point2 out = s.point + s.normal * 1e-3;
    EXPECT_TRUE(body->inside(out)) << "sample " << i << " normal points into the solid";
    EXPECT_NEAR(s.tangent.x, s.normal.y, 1e-12);
    const auto& next = samples[(i + 1) % samples.size()];
    EXPECT_GT((next.point - s.point).dot(s.tangent) + (next.point - s.point).dot(next.tangent), 0.0) << "sample " << i;
  }
  // Corners through the fluid: 270°.
  const auto corners = body->corners();
  ASSERT_EQ(corners.size(), 4u);
  for (const auto& c : corners) EXPECT_NEAR(c.interior_angle_deg, 270.0, 1e-9);
}

TEST(SolidBody, AnOffsetBehindTheWallGoesIntoTheSolidAndAThinBodyIsRefused) {
  const auto body = plate();
  const auto layer = body->offset(0.02);
  EXPECT_NEAR(layer->lower_left().x, 0.475, 1e-12);
  EXPECT_NEAR(layer->upper_right().x, 0.525, 1e-12);
  EXPECT_FALSE(layer->inside({0.5, 0.3}));
  try {
    body->offset(0.05);  // deeper than half the 0.09 m thickness
    FAIL() << "an offset through a thin body was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("too thin"), std::string::npos) << e.what();
    EXPECT_EQ(e.where(), "case.json: /bodies/0/shape");  // the body is named
  }
}

TEST(WallBodies, TheFillIsClippedByTheBodyKeepingHalfASpacing) {
  Simulation sim(load("bodies_fill", pool_with_body(plate_body())), std::make_shared<test::NoWall>());
  sim.initialise();
  std::size_t near_plate = 0;
  for (std::size_t i = 0; i < sim.fluid().size(); ++i) {
    const double x = sim.fluid().x[i], y = sim.fluid().y[i];
    if (y > 0.105 - 0.01 && x > 0.455 - 0.01 && x < 0.545 + 0.01) ++near_plate;
  }
  EXPECT_EQ(near_plate, 0u);
  // 50 × 15 lattice points (centres 0.01, 0.03, ...), less those closer than dx/2 to the plate or in
  // it: x = 0.45 ... 0.55 (6 columns, 0.45 and 0.55 are 0.005 from a face; 0.43 is 0.025 away) at
  // y = 0.11 ... 0.29 (10 rows; 0.09 is 0.015 below the lower face).
  EXPECT_EQ(sim.fluid().size(), 50u * 15u - 6u * 10u);
}

TEST(WallBodies, WallParticlesAreCarriedWithTheirOwnBody) {
  const nlohmann::json motion = {{"laws", {{{"type", "constant_velocity"}, {"velocity", {0.3, 0.0}}}}}};
  auto wall = std::make_shared<TwoBodies>();
  Simulation sim(load("bodies_carried", pool_with_body(plate_body(motion))), wall);
  sim.initialise();
  while (sim.time() < 0.1) ASSERT_TRUE(sim.advance());
  EXPECT_EQ(wall->bodies, 2u);
  EXPECT_EQ(wall->max_floor_error, 0.0);
  EXPECT_LT(wall->max_body_error, 1e-12);
  EXPECT_LT(wall->max_placed_error, 1e-12);
}

TEST(WallBodies, AParticleTheBodySweepsThroughIsOutside) {
  // No wall force and no gravity: the water stays while the plate moves down into it at 1 m/s.
  const nlohmann::json motion = {{"laws", {{{"type", "constant_velocity"}, {"velocity", {0.0, -1.0}}}}}};
  Simulation sim(load("bodies_swept", pool_with_body(plate_body(motion))), std::make_shared<test::NoWall>());
  sim.initialise();
  while (sim.time() < 0.1) ASSERT_TRUE(sim.advance());
  const double bottom = 0.105 - sim.time();  // the plate's lower face
  std::int64_t in_solid = 0;
  for (std::size_t i = 0; i < sim.fluid().size(); ++i) {
    const double x = sim.fluid().x[i], y = sim.fluid().y[i];
    in_solid += x > 0.455 && x < 0.545 && y > bottom;
  }
  EXPECT_GT(in_solid, 10);
  EXPECT_EQ(sim.penetration().outside_now, in_solid);
  EXPECT_EQ(sim.penetration().escaped_total, in_solid);
  EXPECT_GT(sim.penetration().max_depth, 0.0);
  EXPECT_LE(sim.penetration().max_depth, 0.045 + 1e-12);  // at most half the plate's thickness
  EXPECT_GT(sim.penetration().crossings, 0);
}

TEST(WallBodies, AWallForceIsBookedToTheWallsInReachSplitAlongTheirNormalsAtAJunction) {
  // The plate stands on the floor; every fluid particle gets the wall acceleration (1, 0). Within
  // reach of the plate's faces (normals ±x) the whole push is the plate's, also where the floor
  // (normal +y) is in reach too: F = α n_plate + β n_floor has β = 0. Everything else is the
  // container's, and the two loads add up to the whole.
  nlohmann::json standing = plate_body();
  standing["shape"]["from"] = {0.5, 0.0};
  Simulation sim(load("bodies_loads", pool_with_body(standing)), std::make_shared<UniformPush>());
  sim.initialise();
  const auto& f = sim.fluid();
  const auto& body = *sim.scenario().bodies.front().shape;
  const double reach = sim.physics().kernel.support() + sim.physics().dx;  // docs/core.md "Wall bodies"
  double mass_plate = 0.0, mass_all = 0.0;
  for (std::size_t i = 0; i < f.size(); ++i) {
    mass_all += f.mass[i];
    if (body.signed_distance({f.x[i], f.y[i]}) < reach) mass_plate += f.mass[i];
  }
  ASSERT_GT(mass_plate, 0.0);
  double fx = 0.0, fy = 0.0, moment = 0.0, cx = 0.0, cy = 0.0, cm = 0.0;
  sim.body_load(1, fx, fy, moment);
  sim.container_load(cx, cy, cm);
  EXPECT_NEAR(fx, -mass_plate, 1e-9 * mass_all);
  EXPECT_NEAR(fx + cx, -mass_all, 1e-9 * mass_all);
  EXPECT_NEAR(fy, 0.0, 1e-12 * mass_all);
  EXPECT_NEAR(cy, 0.0, 1e-12 * mass_all);
}

TEST(WallBodies, BadBodiesAreNamedWithTheirPath) {
  const auto expect_refused = [](const std::string& name, nlohmann::json bodies, const std::string& path) {
    nlohmann::json spec = pool_with_body(plate_body());
    spec["bodies"] = std::move(bodies);
    try {
      load(name, spec);
      FAIL() << "accepted " << path;
    } catch (const InputError& e) {
      EXPECT_NE(e.where().find(path), std::string::npos) << e.what();
    }
  };
  expect_refused("bodies_not_array", {{"name", "piston"}}, "/bodies");
  nlohmann::json named_container = plate_body();
  named_container["name"] = "container";
  expect_refused("bodies_container", nlohmann::json::array({named_container}), "/bodies/0/name");
  expect_refused("bodies_twice", nlohmann::json::array({plate_body(), plate_body()}), "/bodies/1/name");
  expect_refused("bodies_no_shape", nlohmann::json::array({{{"name", "piston"}}}), "/bodies/0/shape");
  nlohmann::json thin = plate_body();
  thin["shape"]["thickness"] = -0.1;
  expect_refused("bodies_thickness", nlohmann::json::array({thin}), "/bodies/0/shape/thickness");
  nlohmann::json typo = plate_body();
  typo["shape"]["thicknes"] = 0.1;
  expect_refused("bodies_typo", nlohmann::json::array({typo}), "/bodies/0/shape/thicknes");
  nlohmann::json unknown = plate_body();
  unknown["moton"] = nlohmann::json::object();
  expect_refused("bodies_unknown_key", nlohmann::json::array({unknown}), "/bodies/0");
}
