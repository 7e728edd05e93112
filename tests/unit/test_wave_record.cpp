// The wave-train measurements (core/include/wallbench/wave_record.hpp) on synthetic elevation
// records with known height, phase and wavenumber, and with the piston wavemaker theory of
// wave_theory.hpp (Dean & Dalrymple 1991, Water Wave Mechanics for Engineers and Scientists, ch. 6).
#include "wallbench/wave_record.hpp"
#include "wallbench/wave_theory.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

namespace wr = wallbench::wave_record;
namespace wt = wallbench::wave_theory;

namespace {
constexpr double kG = 9.81;
// The hand case of test_wave_theory.cpp: h = 0.5 m, T = 1.5 s, so k = 2.2230 1/m, kh = 1.111.
constexpr double kDepth = 0.5, kPeriod = 1.5;
const double kOmega = 2.0 * M_PI / kPeriod;
constexpr double kDt = 0.01;  // 100 Hz, 150 samples per period

struct Record {
  std::vector<double> t, eta;
};
// η(t_j) at t_j = j Δt, j = 0 .. t_end/Δt.
template <class F>
Record sample(F eta, double t_end, double dt = kDt) {
  Record r;
  for (long j = 0; j <= std::lround(t_end / dt); ++j) {
    const double t = static_cast<double>(j) * dt;
    r.t.push_back(t);
    r.eta.push_back(eta(t));
  }
  return r;
}

// The difference of two phases, wrapped into (−π, π].
double phase_diff(double a, double b) { return std::remainder(a - b, 2.0 * M_PI); }

// The bound on the crest-to-trough figure's sampling error: each extreme low by at most A(1 − cos(ωΔt/2)).
double sampling_bound(double H, double dt = kDt) { return H * (1.0 - std::cos(0.5 * kOmega * dt)); }
}  // namespace

TEST(WaveRecord, RecoversAnExactSinusoid) {
  const double A = 0.04, m = 0.01;
  for (const double phi : {-3.1, -1.0, 0.0, 0.7, 3.1, M_PI}) {
    Record r = sample([&](double t) { return m + A * std::cos(kOmega * t + phi); }, 20.0);
    r.eta[500] = NAN;  // a probe that found no surface: skipped
    // 12.7 s = 8.47 periods: not whole periods, which the least squares does not need.
    const wr::WaveFit f = wr::fit_wave(r.t, r.eta, kOmega, 3.0 - 0.5 * kDt, 15.7 + 0.5 * kDt);
    ASSERT_TRUE(f.ok) << f.reason;
    EXPECT_TRUE(f.reason.empty());
    EXPECT_EQ(f.samples, 1271u - 1u);
    EXPECT_NEAR(f.periods, 12.7 / kPeriod, 1e-12);
    EXPECT_NEAR(f.amplitude, A, 1e-13);
    EXPECT_EQ(f.height, 2.0 * f.amplitude);
    EXPECT_NEAR(f.height, 2.0 * A, 1e-12);
    EXPECT_NEAR(phase_diff(f.phase, phi), 0.0, 1e-12) << phi;
    EXPECT_GT(f.phase, -M_PI);
    EXPECT_LE(f.phase, M_PI);
    EXPECT_NEAR(f.mean, m, 1e-13);
    EXPECT_LT(f.rms_rel, 1e-11);
    // Zero up-crossing: 8.47 periods hold 7 or 8 whole waves, each of max − min within the sampling bound
    // (ωΔt = 0.042: 1.8e-5 m); the mean crossing period is T to the linear interpolation's error, which
    // is of third order at a crossing of the mean level (η'' = 0 there): round-off.
    EXPECT_GE(f.waves, 7);
    EXPECT_LE(f.waves, 8);
    EXPECT_LE(f.crest_to_trough_height, 2.0 * A + 1e-12);
    EXPECT_GE(f.crest_to_trough_height, 2.0 * A - sampling_bound(2.0 * A));
    EXPECT_NEAR(f.crossing_period, kPeriod, 1e-12);
  }
}

TEST(WaveRecord, SecondHarmonicLeavesTheFirstHarmonicHeight) {
  // η = A cos θ + A2 cos 2(θ + ψ), θ = ωt + φ. Over whole periods of uniform samples the harmonic is
  // orthogonal (discretely) to the fitted columns, so the fit returns A to round-off for any ψ. With a
  // Stokes-like harmonic (ψ = 0) and 4A2 < A the extremes stay at θ = 0, π: crest A + A2, trough −A + A2,
  // so the crest-to-trough height is 2A too, within the sampling bound.
  const double A = 0.04, A2 = 0.004, phi = 0.7;
  for (const double psi : {0.0, 1.0}) {
    const Record r = sample(
        [&](double t) {
          const double th = kOmega * t + phi;
          return A * std::cos(th) + A2 * std::cos(2.0 * (th + psi));
        },
        20.0);
    // [2, 17) s: 10 periods, 1500 samples.
    const wr::WaveFit f = wr::fit_wave(r.t, r.eta, kOmega, 2.0 - 0.5 * kDt, 17.0 - 0.5 * kDt);
    ASSERT_TRUE(f.ok) << f.reason;
    EXPECT_EQ(f.samples, 1500u);
    EXPECT_NEAR(f.height, 2.0 * A, 1e-12) << psi;
    EXPECT_NEAR(phase_diff(f.phase, phi), 0.0, 1e-11) << psi;
    EXPECT_NEAR(f.rms_rel, A2 / std::sqrt(2.0) / A, 1e-10);  // the harmonic is the whole residual
    if (psi == 0.0) {
      EXPECT_EQ(f.waves, 9);  // the first and last crossings bound whole waves only
      EXPECT_LE(f.crest_to_trough_height, 2.0 * A + 1e-12);
      EXPECT_GE(f.crest_to_trough_height, 2.0 * A - sampling_bound(2.0 * A));
    }
  }
}

TEST(WaveRecord, NoiseMovesTheHeightByItsStatisticalError) {
  // The same record plus white noise σ = 2 mm (5 % of A). Over whole periods the least squares has
  // var a = var b = 2σ²/N (the regression covariance σ²(XᵀX)⁻¹ with Σcos² = Σsin² = N/2), so the standard
  // errors are 2σ√(2/N) for H (1.46e-4 m at N = 1500, 0.18 % of H), σ√(2/N)/A for φ (1.8e-3 rad) and σ/√N
  // for m; the harmonic adds no bias (orthogonal, above). Tolerance: 4 standard errors (a Gaussian
  // exceeds it with probability 6e-5; the seed is fixed, so the test is deterministic anyway).
  const double A = 0.04, A2 = 0.004, phi = 0.7, sigma = 0.002;
  std::mt19937 rng(11);
  std::normal_distribution<double> noise(0.0, sigma);
  const Record r = sample(
      [&](double t) {
        const double th = kOmega * t + phi;
        return A * std::cos(th) + A2 * std::cos(2.0 * th) + noise(rng);
      },
      20.0);
  const wr::WaveFit f = wr::fit_wave(r.t, r.eta, kOmega, 2.0 - 0.5 * kDt, 17.0 - 0.5 * kDt);
  ASSERT_TRUE(f.ok) << f.reason;
  const double N = static_cast<double>(f.samples);
  EXPECT_NEAR(f.height, 2.0 * A, 4.0 * 2.0 * sigma * std::sqrt(2.0 / N));
  EXPECT_NEAR(phase_diff(f.phase, phi), 0.0, 4.0 * sigma * std::sqrt(2.0 / N) / A);
  EXPECT_NEAR(f.mean, 0.0, 4.0 * sigma / std::sqrt(N));
  // The residual holds the noise and the harmonic: RMS √(σ² + A2²/2) = 3.5e-3 m, 8.7 % of A; its
  // sample estimate scatters by about 1/√(2N) ≈ 2 % relative: 10 % bounds it.
  EXPECT_NEAR(f.rms_rel, std::sqrt(sigma * sigma + 0.5 * A2 * A2) / A, 0.1 * std::sqrt(sigma * sigma + 0.5 * A2 * A2) / A);
  // The model-free figure is not for such a record: the signal changes by AωΔt = 1.7 mm per sample at
  // the mean level, less than σ, so noise adds crossings there and splits waves (10 periods, more waves).
  EXPECT_GT(f.waves, 10);
}

TEST(WaveRecord, AWindowAfterTheRampSeesTheSteadyWave) {
  // A paddle's ramp-up: η = A r(t) cos(ωt + φ), r = (1 − cos(πt/t_r))/2 for t < t_r = 3T, 1 after.
  const double A = 0.04, phi = -2.0, t_ramp = 3.0 * kPeriod;
  const Record r = sample(
      [&](double t) {
        const double ramp = t < t_ramp ? 0.5 * (1.0 - std::cos(M_PI * t / t_ramp)) : 1.0;
        return A * ramp * std::cos(kOmega * t + phi);
      },
      20.0);
  const wr::WaveFit steady = wr::fit_wave(r.t, r.eta, kOmega, 6.0, 19.3);
  ASSERT_TRUE(steady.ok) << steady.reason;
  EXPECT_NEAR(steady.height, 2.0 * A, 1e-12);
  EXPECT_NEAR(phase_diff(steady.phase, phi), 0.0, 1e-12);
  EXPECT_GE(steady.crest_to_trough_height, 2.0 * A - sampling_bound(2.0 * A));
  EXPECT_LE(steady.crest_to_trough_height, 2.0 * A + 1e-12);
  // The whole record, ramp included, comes out lower: the window is what makes the figures the steady
  // wave's: the ramp's small first oscillations pull the fit down, and those that do not cross the
  // record's mean count as no wave.
  const wr::WaveFit all = wr::fit_wave(r.t, r.eta, kOmega, 0.0, 19.3);
  ASSERT_TRUE(all.ok) << all.reason;
  EXPECT_LT(all.height, 0.9 * 2.0 * A);
  EXPECT_LT(all.crest_to_trough_height, 0.97 * 2.0 * A);
}

TEST(WaveRecord, RefusesWhatItCannotFit) {
  const double A = 0.04;
  const Record r = sample([&](double t) { return A * std::cos(kOmega * t); }, 20.0);
  // 1.9 periods: too short; 2.05 periods: enough.
  const wr::WaveFit short_window = wr::fit_wave(r.t, r.eta, kOmega, 3.0, 3.0 + 1.9 * kPeriod);
  EXPECT_FALSE(short_window.ok);
  EXPECT_NE(short_window.reason.find("periods"), std::string::npos) << short_window.reason;
  EXPECT_GT(short_window.samples, 0u);
  EXPECT_TRUE(std::isnan(short_window.height));
  const wr::WaveFit enough = wr::fit_wave(r.t, r.eta, kOmega, 3.0, 3.0 + 2.05 * kPeriod);
  EXPECT_TRUE(enough.ok) << enough.reason;
  EXPECT_NEAR(enough.height, 2.0 * A, 1e-12);
  // No sample in the window, an empty record, a record whose window is all NaN.
  const wr::WaveFit outside = wr::fit_wave(r.t, r.eta, kOmega, 30.0, 40.0);
  EXPECT_FALSE(outside.ok);
  EXPECT_EQ(outside.samples, 0u);
  EXPECT_FALSE(outside.reason.empty());
  EXPECT_FALSE(wr::fit_wave({}, {}, kOmega, 0.0, 10.0).ok);
  Record gaps = r;
  for (std::size_t j = 0; j < gaps.eta.size(); ++j)
    if (gaps.t[j] > 4.0 && gaps.t[j] < 12.0) gaps.eta[j] = NAN;
  EXPECT_EQ(wr::fit_wave(gaps.t, gaps.eta, kOmega, 4.5, 11.5).samples, 0u);
  EXPECT_FALSE(wr::fit_wave(gaps.t, gaps.eta, kOmega, 4.5, 11.5).ok);
  // Three samples per period, under the required four (twice the Nyquist rate).
  const Record coarse = sample([&](double t) { return A * std::cos(kOmega * t); }, 20.0, kPeriod / 3.0);
  const wr::WaveFit c = wr::fit_wave(coarse.t, coarse.eta, kOmega, 0.0, 20.0);
  EXPECT_FALSE(c.ok);
  EXPECT_NE(c.reason.find("samples per period"), std::string::npos) << c.reason;
  // ω not positive; t and η of different lengths; times out of order.
  EXPECT_FALSE(wr::fit_wave(r.t, r.eta, 0.0, 0.0, 20.0).ok);
  EXPECT_FALSE(wr::fit_wave(r.t, r.eta, -kOmega, 0.0, 20.0).ok);
  std::vector<double> one_short(r.eta.begin(), r.eta.end() - 1);
  EXPECT_FALSE(wr::fit_wave(r.t, one_short, kOmega, 0.0, 20.0).ok);
  Record shuffled = r;
  std::swap(shuffled.t[700], shuffled.t[701]);
  const wr::WaveFit unordered = wr::fit_wave(shuffled.t, shuffled.eta, kOmega, 0.0, 20.0);
  EXPECT_FALSE(unordered.ok);
  EXPECT_NE(unordered.reason.find("increasing"), std::string::npos) << unordered.reason;
}

namespace {
// A progressive wave η = A cos(ωt − kx + φ0) at a probe at x, fitted over [6, 19.3] s.
wr::WaveFit probe(double x, double A, double k, double phi0) {
  const Record r = sample([&](double t) { return A * std::cos(kOmega * t - k * x + phi0); }, 20.0);
  return wr::fit_wave(r.t, r.eta, kOmega, 6.0, 19.3);
}
}  // namespace

TEST(WaveRecord, WavenumberFromTwoProbes) {
  const double k = wt::wavenumber(kOmega, kDepth, kG), lambda = 2.0 * M_PI / k;  // 2.2230 1/m, 2.826 m
  const double A = 0.03, phi0 = 0.4, x1 = 1.0;
  const wr::WaveFit p1 = probe(x1, A, k, phi0);
  ASSERT_TRUE(p1.ok) << p1.reason;
  // The convention: φ(x) = φ0 − kx (mod 2π).
  EXPECT_NEAR(phase_diff(p1.phase, phi0 - k * x1), 0.0, 1e-12);
  // Probes 0.4 m apart (0.14 λ) and 1.7 λ apart: for the second the phase lag is 3.4π, so its principal
  // value is not −kΔx and the branch nearest to the guess must be taken. The guess is 10 % off, as a
  // real wave may be from linear theory; at 1.7 λ the guess must be within 29 % of k (π/Δx).
  for (const double dx : {0.4, 1.7 * lambda}) {
    const double x2 = x1 + dx;
    const wr::WaveFit p2 = probe(x2, A, k, phi0);
    ASSERT_TRUE(p2.ok) << p2.reason;
    const wr::Wavenumber w = wr::wavenumber_from_phases(x1, p1.phase, x2, p2.phase, 0.9 * k);
    ASSERT_TRUE(w.ok) << w.reason;
    EXPECT_NEAR(w.k, k, 1e-11 * k) << dx;
    EXPECT_NEAR(w.wavelength, lambda, 1e-11 * lambda) << dx;
    EXPECT_NEAR(w.branch_spacing, 2.0 * M_PI / dx, 1e-12);
    // Either probe order.
    const wr::Wavenumber back = wr::wavenumber_from_phases(x2, p2.phase, x1, p1.phase, 0.9 * k);
    ASSERT_TRUE(back.ok) << back.reason;
    EXPECT_NEAR(back.k, k, 1e-11 * k) << dx;
    // The principal value of the lag alone.
    const double principal = -phase_diff(p2.phase, p1.phase) / dx;
    if (dx > lambda) {
      EXPECT_GT(std::fabs(principal - k), 0.1 * k);
      // A guess past half a branch spacing picks the next branch: the limit the header states.
      const wr::Wavenumber off = wr::wavenumber_from_phases(x1, p1.phase, x2, p2.phase, k + 0.6 * w.branch_spacing);
      ASSERT_TRUE(off.ok) << off.reason;
      EXPECT_NEAR(off.k, k + w.branch_spacing, 1e-10 * k);
      EXPECT_EQ(off.branch, w.branch + 1);
    } else {
      EXPECT_NEAR(principal, k, 1e-11 * k);
      // Closer than λ/2 apart, any guess in (0, 2k) picks the right branch.
      for (const double g : {0.05 * k, 1.95 * k}) EXPECT_NEAR(wr::wavenumber_from_phases(x1, p1.phase, x2, p2.phase, g).k, k, 1e-11 * k);
    }
  }
}

TEST(WaveRecord, WavenumberRefusals) {
  EXPECT_FALSE(wr::wavenumber_from_phases(1.0, 0.2, 1.0, -0.5, 2.0).ok);  // the same x
  EXPECT_FALSE(wr::wavenumber_from_phases(1.0, 0.2, 1.5, -0.5, 0.0).ok);  // no guess
  EXPECT_FALSE(wr::wavenumber_from_phases(1.0, 0.2, 1.5, -0.5, -2.0).ok);
  EXPECT_FALSE(wr::wavenumber_from_phases(1.0, NAN, 1.5, -0.5, 2.0).ok);
  // φ2 − φ1 = +1 rad over Δx = 0.5 m: the phase rises along +x, k = −2 (a wave toward −x) or, a branch up,
  // 4π − 2 = 10.6. A guess of 0.5 picks n = round((0.5·0.5 + 1)/2π) = 0, k = −2 ≤ 0: refused, k reported.
  const wr::Wavenumber back = wr::wavenumber_from_phases(1.0, 0.0, 1.5, 1.0, 0.5);
  EXPECT_FALSE(back.ok);
  EXPECT_NEAR(back.k, -2.0, 1e-15);
  EXPECT_FALSE(back.reason.empty());
}

TEST(WaveRecord, PistonWavemakerTheoryGivesRatioOne) {
  // A piston of full stroke S in h = 0.5 m at T = 1.5 s: linear theory's H/S = 1.082 at kh = 1.111
  // (Dean & Dalrymple 1991, ch. 6; wave_theory.hpp). A synthetic record at that height, ramped in, at two
  // probes 1.3 λ apart: the measured H over the theory's, and the measured k over the dispersion
  // relation's, are both 1.
  const double k = wt::wavenumber(kOmega, kDepth, kG), stroke = 0.08;
  const double H_theory = wt::piston_height_to_stroke(k * kDepth) * stroke;
  const double x1 = 2.0, x2 = x1 + 1.3 * 2.0 * M_PI / k, t_ramp = 2.0 * kPeriod;
  auto record = [&](double x) {
    return sample(
        [&](double t) {
          const double ramp = t < t_ramp ? 0.5 * (1.0 - std::cos(M_PI * t / t_ramp)) : 1.0;
          return 0.5 * H_theory * ramp * std::cos(kOmega * t - k * x);
        },
        20.0);
  };
  const Record r1 = record(x1), r2 = record(x2);
  const wr::WaveFit f1 = wr::fit_wave(r1.t, r1.eta, kOmega, 4.0, 19.0), f2 = wr::fit_wave(r2.t, r2.eta, kOmega, 4.0, 19.0);
  ASSERT_TRUE(f1.ok) << f1.reason;
  ASSERT_TRUE(f2.ok) << f2.reason;
  EXPECT_NEAR(H_theory / stroke, 1.082, 5e-4);
  EXPECT_NEAR(f1.height / H_theory, 1.0, 1e-12);
  EXPECT_NEAR(f2.height / H_theory, 1.0, 1e-12);
  const wr::Wavenumber w = wr::wavenumber_from_phases(x1, f1.phase, x2, f2.phase, k);
  ASSERT_TRUE(w.ok) << w.reason;
  EXPECT_NEAR(w.k / k, 1.0, 1e-12);
}
