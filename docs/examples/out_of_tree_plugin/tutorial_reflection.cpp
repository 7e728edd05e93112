/*---------------------------------------------------------------------------------------------------*\
  tutorial_reflection — the smallest complete wall treatment (a tutorial, not a literature method)

Description
    Uses one stage only: the post-step constraint. A fluid particle that ended the step outside the
    container is put back at its mirror image about the closest wall point (the wall tangent), a
    small distance inside, and the normal component of its velocity is reversed and scaled by the
    restitution coefficient e: v ← v − (1 + e)(v·n) n for v·n < 0. The core measures the energy
    this changes and books it as wall work, so the ledger still closes.
    It shows the plugin API end to end: declared parameters, geometry queries, one stage.

Usage
    | parameter   | meaning                                   | unit | default |
    |-------------|-------------------------------------------|------|---------|
    | restitution | normal restitution coefficient e in [0,1] | 1    | 1.0     |
    | margin      | how far inside a corrected particle goes  | dx   | 0.01    |

Example
    "boundary": {"name": "tutorial_reflection", "params": {"restitution": 0.5}}

Reference
    Tutorial example of wallbench (docs/writing-a-plugin.md); specular reflection as in hard-wall
    particle methods. Not a bundled treatment.
\*---------------------------------------------------------------------------------------------------*/
#include <algorithm>

#include "wallbench/plugin_export.hpp"

namespace tutorial {

class TutorialReflection final : public wallbench::BoundaryTreatment {
 public:
  explicit TutorialReflection(const wallbench::ParameterSet& p)
      : restitution_(p.number_in("restitution", 0.0, 1.0)), margin_(p.number_in("margin", 0.0, 0.5)) {}

  static wallbench::PluginInfo info() {
    return {"tutorial_reflection",
            "1.0",
            "tutorial: reflect fluid particles that crossed the wall back inside",
            "wallbench tutorial example (docs/writing-a-plugin.md); not a literature method",
            {{"restitution", 1.0, "1", "normal restitution coefficient e"},
             {"margin", 0.01, "dx", "distance inside the wall where a corrected particle is put"}}};
  }

  unsigned stages() const override { return wallbench::kStageConstraint; }
  void setup(const wallbench::SetupContext&, wallbench::WallParticles& wall) override { wall.joins_sums = false; }

  void constrain(const wallbench::StepContext& ctx, wallbench::FluidParticles& f) override {
    const double margin = margin_ * ctx.physics.dx;
    for (std::size_t i = 0; i < f.size(); ++i) {
      const wallbench::geometry::Point2 p{f.x[i], f.y[i]};
      if (ctx.container.inside(p) && ctx.container.signed_distance(p) > 0.0) continue;
      const auto w = ctx.container.closest(p);
      // Mirror about the tangent at the closest point, at least `margin` inside.
      const double depth = std::max(-w.distance, 0.0) + margin;
      f.x[i] = w.point.x + w.normal.x * depth;
      f.y[i] = w.point.y + w.normal.y * depth;
      const double vn = f.vx[i] * w.normal.x + f.vy[i] * w.normal.y;
      if (vn < 0.0) {
        f.vx[i] -= (1.0 + restitution_) * vn * w.normal.x;
        f.vy[i] -= (1.0 + restitution_) * vn * w.normal.y;
      }
    }
  }

 private:
  double restitution_, margin_;
};

}  // namespace tutorial

WALLBENCH_REGISTER_PLUGIN(tutorial::TutorialReflection)
