#pragma once
// A regular wave train measured from free-surface elevation records η(t) at fixed probes, for a
// wavemaker's validation against linear theory (wave_theory.hpp piston_height_to_stroke and wavenumber;
// wavemaker theory: Dean & Dalrymple 1991, Water Wave Mechanics for Engineers and Scientists, ch. 6):
// the height and phase of the wave at the known forcing frequency, a model-free crest-to-trough
// height, and the wavenumber from the phase lag between two probes. Pure functions on plain arrays,
// tested on synthetic records (tests/unit/test_wave_record.cpp).
//
// Phase convention, used by both functions: the fit writes the record as
//     η(t) ≈ m + A cos(ωt + φ),  A ≥ 0, φ ∈ (−π, π],
// with t the record's own time (two probes compared must share the time origin). For a progressive
// wave η = A cos(ωt − kx + φ0) travelling toward +x, the phase at a probe at x is φ(x) = φ0 − kx
// (mod 2π): the phase falls along the direction of travel.
#include <cmath>
#include <cstddef>
#include <string>
#include <vector>

namespace wallbench::wave_record {

struct WaveFit {
  bool ok = false;
  std::string reason;       // why ok is false (empty when ok)
  double amplitude = NAN;   // A = √(a² + b²) of the fit m + a cos ωt + b sin ωt
  double height = NAN;      // H = 2A
  double phase = NAN;       // φ = atan2(−b, a) ∈ (−π, π], so that a cos ωt + b sin ωt = A cos(ωt + φ)
  double mean = NAN;        // m
  double rms_rel = NAN;     // RMS of the residual / A
  std::size_t samples = 0;  // finite samples inside the window (also when refused)
  double periods = NAN;     // the span of those samples, t_last − t_first, in periods 2π/ω
  // Zero-up-crossing analysis of the same samples about their arithmetic mean: each whole wave
  // between successive up-crossings gives max − min of its samples; their mean, the number of
  // whole waves, and the mean up-crossing period (crossing times interpolated linearly). NaN
  // (waves = 0) when the window holds no whole wave.
  double crest_to_trough_height = NAN;
  int waves = 0;
  double crossing_period = NAN;
};

// Least-squares fit of η(t) ≈ m + a cos ωt + b sin ωt over the samples with from ≤ t ≤ to and
// both t and η finite (a probe that found no surface gives NaN; it is skipped), at the known
// forcing frequency ω (rad/s). ok = false, with a reason, when t and eta differ in length, ω is not
// positive and finite, the window is empty, the times in it are not strictly increasing, the
// samples span fewer than 2 periods (less one sample interval: the window's ends fall between
// samples), or there are fewer than 4 samples per period on average
// (twice the Nyquist rate). The window should exclude the paddle's ramp-up and the time after the
// first reflection from the far end reaches the probe: the fit assumes a steady wave.
// The crest-to-trough figure is the zero-up-crossing definition as it stands: it counts every
// crossing of the mean, so noise of the order of the sample-to-sample change near the mean level
// splits waves and lowers it (tested); it is a figure for clean records. From samples, each extreme
// is low by at most A(1 − cos(ωΔt/2)), so the figure by at most H(1 − cos(ωΔt/2)) ≈ H(ωΔt)²/8.
WaveFit fit_wave(const std::vector<double>& t, const std::vector<double>& eta, double omega, double from, double to);

struct Wavenumber {
  bool ok = false;
  std::string reason;
  double k = NAN;               // rad/m
  double wavelength = NAN;      // 2π/k (m)
  double branch_spacing = NAN;  // 2π/|x2 − x1|: the candidates k differ by multiples of it
  long branch = 0;              // n in k = (2πn − (φ2 − φ1))/(x2 − x1)
};

// The wavenumber of a progressive wave η = A cos(ωt − kx + φ0) from the phases φ1, φ2 of
// fit_wave at probes x1, x2 (the convention above): φ2 − φ1 = −k(x2 − x1) + 2πn, so
//     k = (2πn − (φ2 − φ1))/(x2 − x1),
// with the integer n chosen to put k nearest to k_guess (linear theory's k, say): the branch is the
// right one when the true k is within branch_spacing/2 = π/|x2 − x1| of k_guess. For probes less
// than half a wavelength apart that holds for any guess in (0, 2k); farther apart the guess must be
// closer (at 1.7 wavelengths, within 29 % of k). Either probe order. The phase is linear in x only for a purely
// progressive wave: a reflected wave makes it oscillate about that line (two-probe separation of
// incident and reflected waves: Goda & Suzuki 1976, Proc. 15th ICCE). ok = false for x1 = x2,
// non-finite inputs, k_guess not positive, or a chosen k that is not positive.
Wavenumber wavenumber_from_phases(double x1, double phase1, double x2, double phase2, double k_guess);

}  // namespace wallbench::wave_record
