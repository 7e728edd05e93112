// Prescribed rigid motion (core/include/wallbench/motion_law.hpp, docs/motion.md): each law's
// velocity and acceleration against central differences of its own positions, the ramp, the start
// delay, sums of laws, the table's spline, bad input, and the rigid-body formulas of
// BodyKinematics (sdk/include/wallbench/body_kinematics.hpp).
#include <gtest/gtest.h>

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <limits>
#include <string>

#include <nlohmann/json.hpp>

#include "wallbench/body_kinematics.hpp"
#include "wallbench/errors.hpp"
#include "wallbench/motion_law.hpp"

using namespace wallbench;
using nlohmann::json;
namespace fs = std::filesystem;

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kEps = std::numeric_limits<double>::epsilon();
constexpr double kTimeEnd = 10.0;  // the run's time.end handed to from_json
const std::string kWhere = "case.json: /container/motion";

RigidMotion motion(const json& spec, double time_end = kTimeEnd, const fs::path& base_dir = {}) {
  return RigidMotion::from_json(spec, kWhere, base_dir, time_end);
}

json one_law(const json& law) { return {{"laws", json::array({law})}}; }

json smoothstep(double duration) { return {{"form", "smoothstep"}, {"duration", duration}}; }

// ---- central differences with their error bounds ----

// Bounds on |x'''| and |x''''| of every position component (x, y, θ) over the stencil, and on |x|
// itself: they set the differences' truncation and rounding errors.
struct Bounds {
  double third = 0.0, fourth = 0.0, size = 1.0;
};

// Step of the first difference: its error is h²/6·|x'''| (Taylor) + ε|x|/h (rounding of two values
// of size |x| divided by 2h), balanced near h = (3ε|x|/|x'''|)^(1/3) ≈ 1e-5 for |x| ~ |x'''|; 1e-4
// keeps the rounding part at 1e-12.
constexpr double kStepVelocity = 1e-4;
// Step of the second difference: h²/12·|x''''| + 4ε|x|/h²; at 1e-4 rounding alone is 1e-7|x|, at
// 1e-3 it is 1e-9|x| with the truncation part at 1e-7·|x''''|.
constexpr double kStepAcceleration = 1e-3;

double velocity_tolerance(const Bounds& b) {
  const double h = kStepVelocity;
  return 1.5 * (h * h / 6.0 * b.third + 2.0 * kEps * b.size / h);  // 1.5: headroom over the bound's rounding estimate
}

double acceleration_tolerance(const Bounds& b) {
  const double h = kStepAcceleration;
  return 1.5 * (h * h / 12.0 * b.fourth + 8.0 * kEps * b.size / (h * h));
}

struct Pose {
  double x, y, theta;
};

Pose pose_at(const RigidMotion& m, double t) {
  const BodyKinematics k = m.at(t);
  return {k.displacement.x, k.displacement.y, k.angle};
}

// The motion's velocity and acceleration at t against central differences of its own positions.
// The stencil [t − h, t + h] must lie where the positions are smooth (not across a ramp's end).
void expect_rates_match_differences(const RigidMotion& m, double t, const Bounds& b) {
  SCOPED_TRACE("t = " + std::to_string(t));
  const BodyKinematics k = m.at(t);
  const double hv = kStepVelocity, ha = kStepAcceleration;
  const Pose pv = pose_at(m, t + hv), mv = pose_at(m, t - hv);
  const Pose pa = pose_at(m, t + ha), ma = pose_at(m, t - ha), c = pose_at(m, t);
  const double tv = velocity_tolerance(b), ta = acceleration_tolerance(b);
  EXPECT_NEAR(k.velocity.x, (pv.x - mv.x) / (2 * hv), tv);
  EXPECT_NEAR(k.velocity.y, (pv.y - mv.y) / (2 * hv), tv);
  EXPECT_NEAR(k.omega, (pv.theta - mv.theta) / (2 * hv), tv);
  EXPECT_NEAR(k.acceleration.x, (pa.x - 2 * c.x + ma.x) / (ha * ha), ta);
  EXPECT_NEAR(k.acceleration.y, (pa.y - 2 * c.y + ma.y) / (ha * ha), ta);
  EXPECT_NEAR(k.alpha, (pa.theta - 2 * c.theta + ma.theta) / (ha * ha), ta);
}

// Smoothstep r(s) = 3s² − 2s³ on [0, T]: |r'| ≤ 1.5/T (at s = ½), |r''| ≤ 6/T² (at the ends),
// |r'''| = 12/T³, r'''' = 0 inside.
struct RampBounds {
  double d1, d2, d3;
};
RampBounds ramp_bounds(double T) { return T > 0 ? RampBounds{1.5 / T, 6.0 / (T * T), 12.0 / (T * T * T)} : RampBounds{0, 0, 0}; }

// X = A r(t) sin(Ωt + φ): by Leibniz, |X'''| ≤ A(|r'''| + 3|r''|Ω + 3|r'|Ω² + Ω³) and
// |X''''| ≤ A(4|r'''|Ω + 6|r''|Ω² + 4|r'|Ω³ + Ω⁴) (r ≤ 1, r'''' = 0). T = 0: no ramp.
Bounds sine_bounds(double amplitude, double omega, double T) {
  const RampBounds r = ramp_bounds(T);
  const double w = omega;
  return {amplitude * (r.d3 + 3 * r.d2 * w + 3 * r.d1 * w * w + w * w * w),
          amplitude * (4 * r.d3 * w + 6 * r.d2 * w * w + 4 * r.d1 * w * w * w + w * w * w * w), 2 * amplitude + 1.0};
}

// Sample times inside the ramp of duration 0.8 s and after it, at least kStepAcceleration from its ends.
const double kTimes[] = {0.13, 0.4, 0.71, 1.3, 2.9};
constexpr double kRamp = 0.8;

}  // namespace

// ---- no motion, rest before release ----

TEST(RigidMotion, DefaultIsTheIdentityAndDoesNotMove) {
  const RigidMotion m;
  EXPECT_FALSE(m.moves());
  const BodyKinematics k = m.at(1.0);
  EXPECT_FALSE(k.moving);
  EXPECT_EQ(k.displacement.x, 0.0);
  EXPECT_EQ(k.angle, 0.0);
  EXPECT_EQ(k.cos_angle, 1.0);
  EXPECT_EQ(k.sin_angle, 0.0);
}

TEST(RigidMotion, AtReleaseTheBodyStandsAtItsFilePoseWithTheLawsVelocity) {
  json spec = one_law({{"type", "constant_velocity"}, {"velocity", {1.0, 2.0}}});
  spec["pivot"] = {0.3, -0.2};
  const RigidMotion m = motion(spec);
  EXPECT_TRUE(m.moves());
  for (double t : {-1.0, 0.0}) {  // before release at rest; at release (t = 0) moving at the law's speed
    const BodyKinematics k = m.at(t);
    EXPECT_TRUE(k.moving);
    EXPECT_EQ(k.pivot0.x, 0.3);
    EXPECT_EQ(k.pivot0.y, -0.2);
    EXPECT_EQ(k.displacement.x, 0.0);
    EXPECT_EQ(k.velocity.x, t < 0.0 ? 0.0 : 1.0);
    EXPECT_EQ(k.velocity.y, t < 0.0 ? 0.0 : 2.0);
    EXPECT_EQ(k.cos_angle, 1.0);
    EXPECT_EQ(k.sin_angle, 0.0);
  }
}

TEST(MotionLaw, BeforeItsClockStartsALawHoldsItsStartPoseAtRest) {
  // MotionLaw::at(t < 0): nothing moves before release, whatever the law's rate at 0.
  const RigidMotion m = motion(one_law({{"type", "sinusoidal_translation"}, {"amplitude", {0.1, 0}}, {"period", 1.0}}));
  EXPECT_EQ(m.at(-0.5).velocity.x, 0.0);
  EXPECT_NEAR(m.at(1e-12).velocity.x, 0.1 * 2 * kPi, 1e-9);  // impulsive: the full speed just after release
}

// ---- constant_velocity ----

TEST(ConstantVelocity, WithoutRampTheDisplacementIsUt) {
  const RigidMotion m = motion(one_law({{"type", "constant_velocity"}, {"velocity", {0.5, -0.25}}}));
  const BodyKinematics k = m.at(2.0);
  EXPECT_DOUBLE_EQ(k.displacement.x, 1.0);
  EXPECT_DOUBLE_EQ(k.displacement.y, -0.5);
  EXPECT_EQ(k.velocity.x, 0.5);
  EXPECT_EQ(k.velocity.y, -0.25);
  EXPECT_EQ(k.acceleration.x, 0.0);
  EXPECT_EQ(k.angle, 0.0);
}

TEST(ConstantVelocity, RampedRatesAreTheDerivativesOfThePositions) {
  const double u = 0.6;
  const RigidMotion m = motion(one_law({{"type", "constant_velocity"}, {"velocity", {u, -u}}, {"ramp", smoothstep(kRamp)}}));
  // X = U ∫r: X''' = U r'', X'''' = U r'''.
  const RampBounds r = ramp_bounds(kRamp);
  for (double t : kTimes) expect_rates_match_differences(m, t, {u * r.d2, u * r.d3, u * 3.0});
}

TEST(ConstantVelocity, AfterTheRampItLagsTheUnrampedMotionByHalfTheRamp) {
  // ∫₀ᵀ (1 − r) dt = T − T/2 = T/2.
  const RigidMotion m = motion(one_law({{"type", "constant_velocity"}, {"velocity", {2.0, 0}}, {"ramp", smoothstep(kRamp)}}));
  const BodyKinematics k = m.at(3.0);
  EXPECT_NEAR(k.displacement.x, 2.0 * (3.0 - kRamp / 2), 1e-12);
  EXPECT_EQ(k.velocity.x, 2.0);
  EXPECT_EQ(k.acceleration.x, 0.0);
  EXPECT_NEAR(m.at(1e-9).velocity.x, 0.0, 1e-15);  // no impulsive start
}

// ---- constant_acceleration ----

TEST(ConstantAcceleration, WithoutRampTheDisplacementIsHalfAtSquared) {
  const RigidMotion m = motion(one_law({{"type", "constant_acceleration"}, {"acceleration", {-2.0, 1.0}}}));
  const BodyKinematics k = m.at(3.0);
  EXPECT_DOUBLE_EQ(k.displacement.x, -9.0);
  EXPECT_DOUBLE_EQ(k.displacement.y, 4.5);
  EXPECT_DOUBLE_EQ(k.velocity.x, -6.0);
  EXPECT_EQ(k.acceleration.x, -2.0);
}

TEST(ConstantAcceleration, RampedRatesAreTheDerivativesOfThePositions) {
  const double a = 3.0;
  const RigidMotion m = motion(one_law({{"type", "constant_acceleration"}, {"acceleration", {a, a}}, {"ramp", smoothstep(kRamp)}}));
  // X = a ∫∫r: X''' = a r', X'''' = a r''; |X| ≤ a t²/2 ≤ 13 at 2.9 s.
  const RampBounds r = ramp_bounds(kRamp);
  for (double t : kTimes) expect_rates_match_differences(m, t, {a * r.d1, a * r.d2, 15.0});
}

TEST(ConstantAcceleration, RampedAccelerationRisesMonotonicallyAndNeverExceedsA) {
  const double a = 4.0, T = 0.5;
  const RigidMotion m = motion(one_law({{"type", "constant_acceleration"}, {"acceleration", {0, -a}}, {"ramp", smoothstep(T)}}));
  double previous = 0.0;
  for (int i = 1; i <= 2000; ++i) {
    const double t = 2.0 * T * i / 2000, magnitude = std::abs(m.at(t).acceleration.y);
    EXPECT_LE(magnitude, a) << "t = " << t;
    EXPECT_GE(magnitude, previous) << "t = " << t;
    previous = magnitude;
  }
  EXPECT_EQ(m.at(1.5 * T).acceleration.y, -a);
  // After the ramp v = a ∫₀ᵗ r = a(t − T/2).
  EXPECT_NEAR(m.at(3.0).velocity.y, -a * (3.0 - T / 2), 1e-12);
}

// ---- sinusoidal_translation ----

TEST(SinusoidalTranslation, DisplacementIsCountedFromReleaseForAnyPhase) {
  const double A = 0.05, P = 1.3, phi = 30.0 * kPi / 180, w = 2 * kPi / P;
  const RigidMotion m =
      motion(one_law({{"type", "sinusoidal_translation"}, {"amplitude", {A, -2 * A}}, {"period", P}, {"phase_deg", 30.0}}));
  EXPECT_NEAR(m.at(1e-12).displacement.x, 0.0, 1e-12);  // A sin φ subtracted
  for (double t : kTimes) {
    const BodyKinematics k = m.at(t);
    EXPECT_NEAR(k.displacement.x, A * (std::sin(w * t + phi) - std::sin(phi)), 1e-15);
    EXPECT_NEAR(k.displacement.y, -2 * A * (std::sin(w * t + phi) - std::sin(phi)), 1e-15);
    EXPECT_NEAR(k.velocity.x, A * w * std::cos(w * t + phi), 1e-14);  // rates are not shifted
  }
  EXPECT_NEAR(m.at(1e-12).velocity.x, A * w * std::cos(phi), 1e-12);  // an impulsive start (docs/motion.md)
}

TEST(SinusoidalTranslation, PhaseMinus90StartsAtRest) {
  // A sin(Ωt − π/2) − A sin(−π/2) = A(1 − cos Ωt): zero velocity at release.
  const double A = 0.1, P = 2.0, w = 2 * kPi / P;
  const RigidMotion m = motion(one_law({{"type", "sinusoidal_translation"}, {"amplitude", {A, 0}}, {"period", P}, {"phase_deg", -90.0}}));
  EXPECT_NEAR(m.at(1e-9).velocity.x, 0.0, 1e-9);
  EXPECT_NEAR(m.at(0.7).displacement.x, A * (1 - std::cos(w * 0.7)), 1e-15);
}

TEST(SinusoidalTranslation, RatesAreTheDerivativesOfThePositionsWithAndWithoutRamp) {
  const double A = 0.08, P = 0.9, w = 2 * kPi / P;
  json law = {{"type", "sinusoidal_translation"}, {"amplitude", {A, A / 2}}, {"period", P}, {"phase_deg", 20.0}};
  const RigidMotion plain = motion(one_law(law));
  for (double t : kTimes) expect_rates_match_differences(plain, t, sine_bounds(A, w, 0.0));
  law["ramp"] = smoothstep(kRamp);
  const RigidMotion ramped = motion(one_law(law));
  for (double t : kTimes) expect_rates_match_differences(ramped, t, sine_bounds(A, w, kRamp));
  EXPECT_NEAR(ramped.at(1e-9).velocity.x, 0.0, 1e-9);  // r(0) = r'(0) = 0: no impulsive start
}

// ---- sinusoidal_rotation ----

TEST(Polynomial, TheGateLawItsDerivativesAndItsContinuationAtTheLastSpeed) {
  // Sun, Le Touzé & Zhang (2019): y = 0.1463 t + 72.305 t² − 285.115 t³ for t < 0.1 s.
  const double c1 = 0.1463, c2 = 72.305, c3 = -285.115, until = 0.1;
  const RigidMotion m = motion(one_law({{"type", "polynomial"}, {"y", {c1, c2, c3}}, {"until", until}}));
  for (double t : {0.02, 0.05, 0.08}) {
    const BodyKinematics k = m.at(t);
    EXPECT_NEAR(k.displacement.y, c1 * t + c2 * t * t + c3 * t * t * t, 1e-14);
    EXPECT_NEAR(k.velocity.y, c1 + 2 * c2 * t + 3 * c3 * t * t, 1e-13);
    EXPECT_NEAR(k.acceleration.y, 2 * c2 + 6 * c3 * t, 1e-12);
    EXPECT_EQ(k.displacement.x, 0.0);
    // |y'''| = 6|c3|, y'''' = 0.
    expect_rates_match_differences(m, t, {6 * std::abs(c3), 0.0, 1.0});
  }
  // After `until`: the value and the velocity at 0.1 s continue, the acceleration is 0.
  const double y1 = c1 * until + c2 * until * until + c3 * until * until * until, v1 = c1 + 2 * c2 * until + 3 * c3 * until * until;
  const BodyKinematics k = m.at(0.3);
  EXPECT_NEAR(k.displacement.y, y1 + v1 * 0.2, 1e-13);
  EXPECT_NEAR(k.velocity.y, v1, 1e-13);
  EXPECT_EQ(k.acceleration.y, 0.0);
  EXPECT_GT(v1, 6.0);  // 6.05 m/s: the gate is still rising when the fit ends
}

TEST(Polynomial, NeedsCoefficientsAndUntil) {
  const auto refused = [](const json& law, const std::string& path) {
    try {
      motion(one_law(law));
      ADD_FAILURE() << "accepted " << law.dump();
    } catch (const InputError& e) {
      EXPECT_NE(e.where().find(path), std::string::npos) << e.what();
    }
  };
  refused({{"type", "polynomial"}, {"until", 0.1}}, "/laws/0");
  refused({{"type", "polynomial"}, {"y", {1.0}}}, "/laws/0/until");
  refused({{"type", "polynomial"}, {"y", json::array()}, {"until", 0.1}}, "/laws/0/y");
  refused({{"type", "polynomial"}, {"y", {1.0, "two"}}, {"until", 0.1}}, "/laws/0/y/1");
}

TEST(SinusoidalRotation, AngleInRadiansAboutThePivotWithItsDerivatives) {
  const double A = 12.0 * kPi / 180, P = 1.7, w = 2 * kPi / P;
  json spec = one_law({{"type", "sinusoidal_rotation"}, {"amplitude_deg", 12.0}, {"period", P}, {"phase_deg", -90.0}});
  spec["pivot"] = {0.5, 0.25};
  const RigidMotion m = motion(spec);
  const BodyKinematics k = m.at(0.6);
  EXPECT_NEAR(k.angle, A * (1 - std::cos(w * 0.6)), 1e-15);
  EXPECT_NEAR(k.cos_angle, std::cos(k.angle), 1e-15);
  EXPECT_NEAR(k.sin_angle, std::sin(k.angle), 1e-15);
  EXPECT_EQ(k.displacement.x, 0.0);
  EXPECT_EQ(k.pivot0.x, 0.5);
  EXPECT_EQ(k.pivot0.y, 0.25);
  for (double t : kTimes) expect_rates_match_differences(m, t, sine_bounds(A, w, 0.0));
  spec["laws"][0]["ramp"] = smoothstep(kRamp);
  const RigidMotion ramped = motion(spec);
  for (double t : kTimes) expect_rates_match_differences(ramped, t, sine_bounds(A, w, kRamp));
}

// ---- the ramp's end ----

TEST(Ramp, EveryRampedLawIsContinuousWithItsSlopeAtTheRampsEnd) {
  // Across T the smoothstep joins with r(1) = 1, r'(1) = 0: the position and the velocity are
  // continuous; their change over [T − δ, T + δ] is at most 2δ times the bound on the next derivative.
  const double T = 0.6, delta = 1e-7;
  const json laws[] = {
      {{"type", "constant_velocity"}, {"velocity", {1.0, 0}}},
      {{"type", "constant_acceleration"}, {"acceleration", {1.0, 0}}},
      {{"type", "sinusoidal_translation"}, {"amplitude", {1.0, 0}}, {"period", 1.0}, {"phase_deg", 40.0}},
  };
  for (json law : laws) {
    SCOPED_TRACE(law.dump());
    law["ramp"] = smoothstep(T);
    const RigidMotion m = motion(one_law(law));
    const BodyKinematics before = m.at(T - delta), after = m.at(T + delta);
    // At amplitude 1 and Ω = 2π: |v| ≤ |r'| + Ω < 10 and |a| ≤ |r''| + 2|r'|Ω + Ω² < 100 for all three.
    EXPECT_NEAR(before.displacement.x, after.displacement.x, 2 * delta * 10);
    EXPECT_NEAR(before.velocity.x, after.velocity.x, 2 * delta * 100);
  }
  // For the two constant laws the acceleration is continuous too (U r' and a r, with r'(T) = 0 and
  // r(T) = 1; their next derivatives U r'' and a r' are below 6/T²).
  for (const char* type : {"constant_velocity", "constant_acceleration"}) {
    const std::string key = std::string(type) == "constant_velocity" ? "velocity" : "acceleration";
    const RigidMotion m = motion(one_law({{"type", type}, {key, {1.0, 0}}, {"ramp", smoothstep(T)}}));
    EXPECT_NEAR(m.at(T - delta).acceleration.x, m.at(T + delta).acceleration.x, 2 * delta * 6 / (T * T)) << type;
  }
  // The sinusoid's acceleration r''g + 2r'g' + rg'' jumps by −r''(T⁻)·g(T) = 6 g(T)/T² there
  // (docs/motion.md "The ramp"), g(T) = sin(2πT + 40°); the rest changes by less than 2δ·10³.
  const RigidMotion sine = motion(one_law(
      {{"type", "sinusoidal_translation"}, {"amplitude", {1.0, 0}}, {"period", 1.0}, {"phase_deg", 40.0}, {"ramp", smoothstep(T)}}));
  const double g = std::sin(2 * kPi * T + 40.0 * kPi / 180);
  EXPECT_NEAR(sine.at(T + delta).acceleration.x - sine.at(T - delta).acceleration.x, 6 * g / (T * T), 2 * delta * 1e3);
}

// ---- start delay and sums ----

TEST(RigidMotion, StartDelaysTheLawsClocks) {
  const json law = {{"type", "sinusoidal_translation"}, {"amplitude", {0.1, 0}}, {"period", 1.0}, {"phase_deg", 10.0}};
  json delayed = one_law(law);
  delayed["start"] = 0.5;
  const RigidMotion now = motion(one_law(law)), later = motion(delayed);
  const BodyKinematics waiting = later.at(0.3);
  EXPECT_TRUE(waiting.moving);
  EXPECT_EQ(waiting.displacement.x, 0.0);
  EXPECT_EQ(waiting.velocity.x, 0.0);
  // At start itself the laws run from τ = 0: no displacement yet, the law's own velocity (a tank
  // carried at a constant speed moves from release on).
  EXPECT_EQ(later.at(0.5).displacement.x, 0.0);
  EXPECT_EQ(later.at(0.5).velocity.x, now.at(0.0).velocity.x);
  EXPECT_NE(later.at(0.5).velocity.x, 0.0);
  for (double tau : {0.25, 0.75, 1.5}) {  // 0.5 + τ − 0.5 = τ exactly
    EXPECT_EQ(later.at(0.5 + tau).displacement.x, now.at(tau).displacement.x);
    EXPECT_EQ(later.at(0.5 + tau).velocity.x, now.at(tau).velocity.x);
    EXPECT_EQ(later.at(0.5 + tau).acceleration.x, now.at(tau).acceleration.x);
  }
}

TEST(RigidMotion, SeveralLawsAddUp) {
  const json a = {{"type", "constant_velocity"}, {"velocity", {0.2, 0.1}}, {"ramp", smoothstep(0.4)}};
  const json b = {{"type", "sinusoidal_translation"}, {"amplitude", {0.03, 0.05}}, {"period", 0.7}, {"phase_deg", 45.0}};
  const json c = {{"type", "sinusoidal_rotation"}, {"amplitude_deg", 5.0}, {"period", 1.1}, {"phase_deg", 60.0}};
  const RigidMotion sum = motion({{"laws", {a, b, c}}});
  const RigidMotion ma = motion(one_law(a)), mb = motion(one_law(b)), mc = motion(one_law(c));
  for (double t : kTimes) {
    const BodyKinematics s = sum.at(t), ka = ma.at(t), kb = mb.at(t), kc = mc.at(t);
    EXPECT_NEAR(s.displacement.x, ka.displacement.x + kb.displacement.x + kc.displacement.x, 1e-15);
    EXPECT_NEAR(s.displacement.y, ka.displacement.y + kb.displacement.y + kc.displacement.y, 1e-15);
    EXPECT_NEAR(s.angle, ka.angle + kb.angle + kc.angle, 1e-15);
    EXPECT_NEAR(s.velocity.y, ka.velocity.y + kb.velocity.y + kc.velocity.y, 1e-15);
    EXPECT_NEAR(s.omega, ka.omega + kb.omega + kc.omega, 1e-15);
    EXPECT_NEAR(s.acceleration.x, ka.acceleration.x + kb.acceleration.x + kc.acceleration.x, 1e-13);
    EXPECT_NEAR(s.alpha, ka.alpha + kb.alpha + kc.alpha, 1e-13);
  }
}

TEST(RigidMotion, DescribeFillsInTheDefaults) {
  const json d =
      motion(one_law({{"type", "sinusoidal_rotation"}, {"amplitude_deg", 3.0}, {"period", 2.0}, {"ramp", {{"duration", 1.0}}}})).describe();
  EXPECT_EQ(d["pivot"], json({0.0, 0.0}));
  EXPECT_EQ(d["start"], 0.0);
  ASSERT_EQ(d["laws"].size(), 1u);
  const json& law = d["laws"][0];
  EXPECT_EQ(law["type"], "sinusoidal_rotation");
  EXPECT_EQ(law["amplitude_deg"], 3.0);
  EXPECT_EQ(law["period"], 2.0);
  EXPECT_EQ(law["phase_deg"], 0.0);
  EXPECT_EQ(law["ramp"]["form"], "smoothstep");
  EXPECT_EQ(law["ramp"]["duration"], 1.0);
  // What describe() writes reads back to the same motion.
  const RigidMotion again = motion(d);
  EXPECT_EQ(again.at(0.9).angle, motion(d).at(0.9).angle);
}

// ---- table ----

namespace {

// A folder of its own for each test's table files, removed afterwards.
class MotionTable : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("wallbench_test_motion_law_" + std::to_string(::getpid()) + "_" +
                                        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  fs::path write(const std::string& name, const std::string& text) const {
    std::ofstream(dir_ / name) << text;
    return dir_ / name;
  }
  // A table of rows t_i = t0 + i·dt, i < n, of the given column functions (17 digits: exact doubles).
  fs::path write_sampled(const std::string& name, double t0, double dt, int n, const std::function<double(double)>& x,
                         const std::function<double(double)>& y, const std::function<double(double)>& theta_deg) const {
    std::string text = "# sampled in the test\nt,x,y,theta_deg\n";
    char row[200];
    for (int i = 0; i < n; ++i) {
      const double t = t0 + i * dt;
      std::snprintf(row, sizeof row, "%.17g, %.17g, %.17g, %.17g\n", t, x(t), y(t), theta_deg(t));
      text += row;
    }
    return write(name, text);
  }
  static json table_law(const fs::path& file) { return one_law({{"type", "table"}, {"file", file.string()}}); }

  fs::path dir_;
};

}  // namespace

TEST_F(MotionTable, SplineReproducesASmoothFunction) {
  // x = sin t, y = t/2, θ = 10° sin t at 0.01 s up to t = 3.14, where sin'' = −sin is 0 to 2e-3, as
  // the natural spline's end condition S'' = 0 assumes. Inside, the cubic spline's errors are
  // (5/384)h⁴|f''''| ≈ 1e-10 in value and h³|f''''|/24 ≈ 4e-8 in slope (de Boor 1978, ch. IV).
  const fs::path file = write_sampled(
      "sine.csv", 0.0, 0.01, 315, [](double t) { return std::sin(t); }, [](double t) { return 0.5 * t; },
      [](double t) { return 10.0 * std::sin(t); });
  const RigidMotion m = motion(table_law(file), 3.0);
  for (double t = 0.003; t < 3.14; t += 0.0371) {
    const BodyKinematics k = m.at(t);
    EXPECT_NEAR(k.displacement.x, std::sin(t), 1e-6) << t;
    EXPECT_NEAR(k.velocity.x, std::cos(t), 1e-4) << t;
    EXPECT_NEAR(k.acceleration.x, -std::sin(t), 1e-2) << t;
    EXPECT_NEAR(k.displacement.y, 0.5 * t, 1e-12) << t;  // a straight line is a natural spline
    EXPECT_NEAR(k.velocity.y, 0.5, 1e-10) << t;
    EXPECT_NEAR(k.angle, 10.0 * kPi / 180 * std::sin(t), 1e-6) << t;
    EXPECT_NEAR(k.omega, 10.0 * kPi / 180 * std::cos(t), 1e-4) << t;
  }
}

TEST_F(MotionTable, SplineIsC2AcrossKnotsAndInterpolatesThem) {
  // Uneven knots and rough values: at each inner knot the value, slope and curvature from either
  // side agree. Over ±δ they change by at most 2δ times the next derivative (|S'''| here ≲ 10³),
  // far below the O(1) jump a missing continuity would give.
  const fs::path file = write("rough.csv",
                              "t, x, y, theta_deg\n"
                              "0, 0, 0, 0\n0.1, 0.3, -0.2, 2\n0.25, 0.1, 0.4, -1\n0.3, 0.5, 0.1, 3\n"
                              "0.55, -0.2, 0.0, 0\n0.7, 0.2, 0.3, 1\n1.0, 0.0, 0.0, 0\n");
  const RigidMotion m = motion(table_law(file), 1.0);
  const double knots[] = {0.1, 0.25, 0.3, 0.55, 0.7}, xs[] = {0.3, 0.1, 0.5, -0.2, 0.2};
  const double delta = 1e-9, tol = 2 * delta * 1e4;
  for (int i = 0; i < 5; ++i) {
    const double t = knots[i];
    SCOPED_TRACE("knot " + std::to_string(t));
    EXPECT_NEAR(m.at(t).displacement.x, xs[i], 1e-12);  // x(0) = 0: nothing subtracted
    const BodyKinematics a = m.at(t - delta), b = m.at(t + delta);
    EXPECT_NEAR(a.displacement.x, b.displacement.x, tol);
    EXPECT_NEAR(a.velocity.x, b.velocity.x, tol);
    EXPECT_NEAR(a.acceleration.x, b.acceleration.x, tol);
    EXPECT_NEAR(a.omega, b.omega, tol);
    EXPECT_NEAR(a.alpha, b.alpha, tol);
  }
  EXPECT_NEAR(m.at(1e-12).acceleration.x, 0.0, 1e-6);  // the natural end: S'' = 0
  EXPECT_NEAR(m.at(1.0).acceleration.y, 0.0, 1e-12);
}

TEST_F(MotionTable, RatesAreTheDerivativesOfThePositions) {
  // Between knots S is a cubic: S'''' = 0 and |S'''| = |M_{i+1} − M_i|/h ≤ 2·max|M|/h; for
  // x = sin 3t at 0.05 s, |M| ≲ 9 and the bound is 360; y = cos 2t and θ = 20t² ° give less. The
  // times are mid-interval, so no stencil straddles a knot (where S''' jumps).
  const fs::path file = write_sampled(
      "s3.csv", -0.1, 0.05, 80, [](double t) { return std::sin(3 * t); }, [](double t) { return std::cos(2 * t); },
      [](double t) { return 20 * t * t; });
  const RigidMotion m = motion(table_law(file), 3.0);
  for (double t : {0.125, 0.775, 1.525, 2.475}) expect_rates_match_differences(m, t, {400.0, 0.0, 20.0});
  // Its start before 0 is fine: the displacement is counted from t = 0. (The natural end S'' = 0
  // against cos'' = −4 cos at the first knot costs ~1e-4 two knots away, at t = 0.)
  EXPECT_NEAR(m.at(0.5).displacement.y, std::cos(1.0) - 1.0, 2e-4);
}

TEST_F(MotionTable, RelativeFileResolvesAgainstBaseDirAndDescribeNamesIt) {
  write_sampled(
      "motion.csv", 0.0, 0.5, 9, [](double t) { return t; }, [](double) { return 0.0; }, [](double) { return 0.0; });
  const RigidMotion m = motion(one_law({{"type", "table"}, {"file", "motion.csv"}}), 4.0, dir_);
  EXPECT_NEAR(m.at(2.0).displacement.x, 2.0, 1e-12);
  const json law = m.describe()["laws"][0];
  EXPECT_EQ(law["file"], "motion.csv");
  EXPECT_EQ(law["rows"], 9);
  EXPECT_EQ(law["time_range"], json({0.0, 4.0}));
}

// ---- bad input: every refusal is an InputError naming its JSON path ----

namespace {

void expect_refused(const json& spec, const std::string& path, const std::string& words = "", double time_end = kTimeEnd) {
  try {
    motion(spec, time_end);
    ADD_FAILURE() << "no InputError for " << spec.dump();
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find(kWhere + path), std::string::npos) << what;
    EXPECT_NE(what.find(words), std::string::npos) << what;
  }
}

const json kSine = {{"type", "sinusoidal_translation"}, {"amplitude", {0.1, 0}}, {"period", 1.0}};

}  // namespace

TEST(MotionBadInput, LawsMissingOrEmpty) {
  expect_refused(json::object(), "/laws", "required");
  expect_refused({{"laws", json::array()}}, "/laws", "non-empty");
  expect_refused({{"laws", 3}}, "/laws", "non-empty");
}

TEST(MotionBadInput, UnknownKeysAreNamedWithTheKnownOnes) {
  json spec = one_law(kSine);
  spec["pivto"] = {0, 0};
  expect_refused(spec, "/pivto", "known keys here: pivot, start, laws");
  json law = kSine;
  law["perido"] = 2.0;
  expect_refused(one_law(law), "/laws/0/perido", "period");
  law = kSine;
  law["ramp"] = {{"duration", 1.0}, {"shape", "linear"}};
  expect_refused(one_law(law), "/laws/0/ramp/shape", "duration");
}

TEST(MotionBadInput, NonPositivePeriodNamesItsLaw) {
  json law = kSine;
  law["period"] = -1.0;
  expect_refused({{"laws", {kSine, kSine, law}}}, "/laws/2/period", "must be > 0");
  law["period"] = 0.0;
  expect_refused({{"laws", {law}}}, "/laws/0/period", "must be > 0");
}

TEST(MotionBadInput, UnknownOrMissingType) {
  expect_refused(one_law({{"type", "sinusoidal"}, {"period", 1.0}}), "/laws/0/type", "sinusoidal_translation");
  expect_refused(one_law({{"period", 1.0}}), "/laws/0/type", "required");
  expect_refused(one_law(3.0), "/laws/0", "object");
}

TEST(MotionBadInput, MissingRequiredValuesAndRanges) {
  expect_refused(one_law({{"type", "constant_velocity"}}), "/laws/0/velocity", "required");
  expect_refused(one_law({{"type", "constant_acceleration"}, {"acceleration", {1.0}}}), "/laws/0/acceleration", "2 numbers");
  expect_refused(one_law({{"type", "sinusoidal_rotation"}, {"period", 1.0}}), "/laws/0/amplitude_deg", "required");
  expect_refused(one_law({{"type", "sinusoidal_translation"}, {"amplitude", {1e300, 0}}, {"period", 1.0}}), "/laws/0/amplitude/0");
  json spec = one_law(kSine);
  spec["start"] = -1.0;
  expect_refused(spec, "/start", "[0.0");
  json law = kSine;
  law["ramp"] = {{"form", "smoothstep"}, {"duration", 0.0}};
  expect_refused(one_law(law), "/laws/0/ramp/duration", "must be > 0");
  law["ramp"] = {{"form", "linear"}, {"duration", 1.0}};
  expect_refused(one_law(law), "/laws/0/ramp/form", "smoothstep");
  law["ramp"] = json::object();
  expect_refused(one_law(law), "/laws/0/ramp/duration", "required");
}

TEST_F(MotionTable, RefusesBadTables) {
  const std::string path = "/laws/0/file";
  const fs::path flat = write("flat.csv", "t,x,y,theta_deg\n0,0,0,0\n1,0,0,0\n1,0,0,0\n2,0,0,0\n3,0,0,0\n");
  expect_refused(table_law(flat), path, "line 4: t = 1.0 is not above t = 1.0 of line 3", 2.0);
  const fs::path short_table = write("short.csv", "0,0,0,0\n1,0,0,0\n2,0,0,0\n3,0,0,0\n");
  expect_refused(table_law(short_table), path, "ends at t = 3.0", 5.0);
  expect_refused(table_law(short_table), path, "time.end − start = 5.0", 5.0);
  json delayed = table_law(short_table);
  delayed["start"] = 1.0;
  expect_refused(delayed, path, "time.end − start = 4.5 − 1.0 = 3.5 s", 4.5);  // refused: 3 < 4.5 − 1
  EXPECT_NO_THROW(motion(delayed, 4.0));                                       // 3 = 4 − 1: reaches the end
  const fs::path late = write("late.csv", "0.5,0,0,0\n1,0,0,0\n2,0,0,0\n3,0,0,0\n");
  expect_refused(table_law(late), path, "the table must start at t ≤ 0", 2.0);
  const fs::path three = write("three.csv", "# comment\n0,0,0,0\n1,0,0,0\n2,0,0,0\n");
  expect_refused(table_law(three), path, "3 rows", 1.0);
  const fs::path word = write("word.csv", "t,x,y,theta_deg\n0,0,0,0\n1,zero,0,0\n2,0,0,0\n3,0,0,0\n");
  expect_refused(table_law(word), path, "line 3: 'zero' is not a number", 2.0);
  const fs::path five = write("five.csv", "0,0,0,0,0\n");
  expect_refused(table_law(five), path, "5 columns", 2.0);
  expect_refused(table_law(dir_ / "absent.csv"), path, "cannot open", 2.0);
  expect_refused(one_law({{"type", "table"}}), path, "required");
  expect_refused(one_law({{"type", "table"}, {"file", flat.string()}, {"ramp", smoothstep(1.0)}}), "/laws/0/ramp", "no ramp");
}

// ---- BodyKinematics: the rigid-body formulas ----

TEST(BodyKinematics, PureRotationAboutAPivot) {
  json spec = one_law({{"type", "sinusoidal_rotation"}, {"amplitude_deg", 30.0}, {"period", 2.0}, {"phase_deg", 25.0}});
  spec["pivot"] = {1.0, 2.0};
  const RigidMotion m = motion(spec);
  const BodyKinematics k = m.at(0.37);
  const geometry::Point2 X{1.5, 2.3}, c{1.0, 2.0};
  EXPECT_EQ(k.pivot().x, 1.0);  // a pure rotation leaves the pivot where it is
  EXPECT_EQ(k.pivot().y, 2.0);
  const geometry::Point2 x = k.to_world(X), back = k.to_body(x);
  EXPECT_NEAR(back.x, X.x, 1e-15);
  EXPECT_NEAR(back.y, X.y, 1e-15);
  const geometry::Point2 r = x - c;
  EXPECT_NEAR(r.norm(), (X - c).norm(), 1e-15);
  EXPECT_NEAR(std::atan2(r.y, r.x) - std::atan2(X.y - c.y, X.x - c.x), k.angle, 1e-14);  // turned by θ counter-clockwise
  // v = ω ẑ × r, a = α ẑ × r − ω² r.
  const geometry::Point2 v = k.velocity_at(x), a = k.acceleration_at(x);
  EXPECT_NEAR(v.x, -k.omega * r.y, 1e-15);
  EXPECT_NEAR(v.y, k.omega * r.x, 1e-15);
  EXPECT_NEAR(a.x, -k.alpha * r.y - k.omega * k.omega * r.x, 1e-14);
  EXPECT_NEAR(a.y, k.alpha * r.x - k.omega * k.omega * r.y, 1e-14);
  EXPECT_NEAR(v.dot(r), 0.0, 1e-15);                            // no radial speed
  EXPECT_NEAR(a.dot(r), -k.omega * k.omega * r.dot(r), 1e-14);  // the radial part is the centripetal −ω²|r|²
}

TEST(BodyKinematics, MaterialPointVelocityAndAccelerationAreTheDerivativesOfItsPath) {
  // A point of the body frame followed through a roll with a heave: x(t) = c(t) + R(θ(t))(X − c₀).
  // Its differences against velocity_at and acceleration_at. For e^{iθ} with |θ^(k)| ≤ AΩ^k,
  // |d³/dt³| ≤ θ''' + 3θ'θ'' + θ'³ and |d⁴/dt⁴| ≤ θ'''' + 4θ'θ''' + 3θ''² + 6θ'²θ'' + θ'⁴ (Faà di
  // Bruno), times |X − c₀|; the heave adds its own A_y Ω_y³ and A_y Ω_y⁴.
  json spec = {{"pivot", {0.2, 0.1}},
               {"laws",
                {{{"type", "sinusoidal_rotation"}, {"amplitude_deg", 20.0}, {"period", 1.5}, {"phase_deg", 10.0}},
                 {{"type", "sinusoidal_translation"}, {"amplitude", {0.0, 0.05}}, {"period", 0.8}}}}};
  const RigidMotion m = motion(spec);
  const geometry::Point2 X{0.9, -0.3};
  const double A = 20.0 * kPi / 180, w = 2 * kPi / 1.5, q1 = A * w, arm = (X - geometry::Point2{0.2, 0.1}).norm() + 0.05;
  const double wy = 2 * kPi / 0.8;
  const Bounds b{arm * (q1 * w * w + 3 * q1 * q1 * w + q1 * q1 * q1) + 0.05 * wy * wy * wy,
                 arm * (q1 * w * w * w + 4 * q1 * q1 * w * w + 3 * q1 * q1 * w * w + 6 * q1 * q1 * q1 * w + q1 * q1 * q1 * q1) +
                     0.05 * wy * wy * wy * wy,
                 2.0};
  const auto path = [&](double t) { return m.at(t).to_world(X); };
  for (double t : kTimes) {
    SCOPED_TRACE("t = " + std::to_string(t));
    const BodyKinematics k = m.at(t);
    const geometry::Point2 x = k.to_world(X), v = k.velocity_at(x), a = k.acceleration_at(x);
    const double hv = kStepVelocity, ha = kStepAcceleration;
    const geometry::Point2 dv = (path(t + hv) - path(t - hv)) * (1 / (2 * hv));
    const geometry::Point2 da = (path(t + ha) - x * 2.0 + path(t - ha)) * (1 / (ha * ha));
    EXPECT_NEAR(v.x, dv.x, velocity_tolerance(b));
    EXPECT_NEAR(v.y, dv.y, velocity_tolerance(b));
    EXPECT_NEAR(a.x, da.x, acceleration_tolerance(b));
    EXPECT_NEAR(a.y, da.y, acceleration_tolerance(b));
  }
}

TEST(BodyKinematics, AtRestIsTheIdentity) {
  const BodyKinematics k = BodyKinematics::at_rest({3.0, 4.0});
  const geometry::Point2 p = k.to_world({1.0, -2.0});
  EXPECT_EQ(p.x, 1.0);
  EXPECT_EQ(p.y, -2.0);
  EXPECT_EQ(k.velocity_at(p).x, 0.0);
  EXPECT_EQ(k.acceleration_at(p).y, 0.0);
}

// A tank turning at a constant rate about its pivot (the solid-body rotation check): θ = ω t,
// and with a ramp ω r(t) (the rate itself ramped, as the velocity of constant_velocity is).
TEST(MotionLaws, ConstantAngularVelocityTurnsAboutThePivot) {
  json spec = one_law({{"type", "constant_velocity"}, {"angular_velocity", 0.5}});
  spec["pivot"] = {1.0, 2.0};
  const RigidMotion m = motion(spec);
  const BodyKinematics k = m.at(2.0);
  EXPECT_DOUBLE_EQ(k.angle, 1.0);
  EXPECT_DOUBLE_EQ(k.omega, 0.5);
  EXPECT_EQ(k.alpha, 0.0);
  EXPECT_EQ(k.displacement.x, 0.0);
  const geometry::Point2 v = k.velocity_at({1.0 + 0.4, 2.0});  // ω ẑ × r at r = (0.4, 0)
  EXPECT_NEAR(v.x, 0.0, 1e-15);
  EXPECT_NEAR(v.y, 0.2, 1e-15);
  // A rate with a velocity: both in one law.
  const RigidMotion both = motion(one_law({{"type", "constant_velocity"}, {"velocity", {1.0, 0.0}}, {"angular_velocity", -0.25}}));
  EXPECT_DOUBLE_EQ(both.at(4.0).displacement.x, 4.0);
  EXPECT_DOUBLE_EQ(both.at(4.0).angle, -1.0);
  // The angular acceleration of constant_acceleration: θ = ½ α t².
  const RigidMotion spun = motion(one_law({{"type", "constant_acceleration"}, {"angular_acceleration", 0.2}}));
  EXPECT_DOUBLE_EQ(spun.at(3.0).angle, 0.9);
  EXPECT_DOUBLE_EQ(spun.at(3.0).omega, 0.6);
  EXPECT_DOUBLE_EQ(spun.at(3.0).alpha, 0.2);
}
