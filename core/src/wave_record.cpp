#include "wallbench/wave_record.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cstdio>
#include <utility>

namespace wallbench::wave_record {
namespace {

constexpr double kMinPeriods = 2.0;
constexpr double kMinSamplesPerPeriod = 4.0;

std::string format(const char* fmt, double a, double b) {
  char buf[160];
  std::snprintf(buf, sizeof buf, fmt, a, b);
  return buf;
}

WaveFit refuse(WaveFit out, std::string reason) {
  out.ok = false;
  out.reason = std::move(reason);
  return out;
}

// φ wrapped into (−π, π].
double wrap(double phi) {
  double r = std::remainder(phi, 2.0 * M_PI);  // in [−π, π]
  if (r <= -M_PI) r += 2.0 * M_PI;
  return r;
}

// Zero-up-crossing analysis (IAHR Working Group on Wave Generation and Analysis, IAHR/PIANC 1986,
// List of Sea State Parameters; Goda 2010, Random Seas and Design of Maritime Structures, 3rd ed.,
// ch. 2): a wave is the record between two successive up-crossings of the mean level, its height
// the difference of its highest and lowest samples.
void zero_up_crossing(const std::vector<double>& t, const std::vector<double>& y, WaveFit& out) {
  double level = 0.0;
  for (const double v : y) level += v;
  level /= static_cast<double>(y.size());
  // An up-crossing between samples i and i + 1: y_i < level ≤ y_{i+1}; its time by linear interpolation.
  std::vector<std::size_t> up;
  std::vector<double> t_up;
  for (std::size_t i = 0; i + 1 < y.size(); ++i)
    if (y[i] < level && y[i + 1] >= level) {
      up.push_back(i);
      t_up.push_back(t[i] + (t[i + 1] - t[i]) * (level - y[i]) / (y[i + 1] - y[i]));
    }
  if (up.size() < 2) return;
  double sum = 0.0;
  for (std::size_t w = 0; w + 1 < up.size(); ++w) {
    // The wave's samples: from the first at or above the level after one crossing to the last below it
    // before the next.
    const auto first = y.begin() + static_cast<std::ptrdiff_t>(up[w] + 1), last = y.begin() + static_cast<std::ptrdiff_t>(up[w + 1] + 1);
    const auto [lo, hi] = std::minmax_element(first, last);
    sum += *hi - *lo;
  }
  out.waves = static_cast<int>(up.size() - 1);
  out.crest_to_trough_height = sum / out.waves;
  out.crossing_period = (t_up.back() - t_up.front()) / out.waves;
}

}  // namespace

// The three-parameter least-squares sine fit at a known frequency (IEEE Std 1057-1994, Standard for
// Digitizing Waveform Recorders): η ≈ m + a cos ωt + b sin ωt is linear in (m, a, b), solved
// here on the design matrix by Householder QR with column pivoting rather than by the normal
// equations (Björck 1996, Numerical Methods for Least Squares Problems, ch. 2), so an exact
// sinusoid is recovered to round-off. With white noise σ and whole periods, Σcos² = Σsin² = N/2 gives
// var a = var b = 2σ²/N, so A and H = 2A have standard errors σ√(2/N) and 2σ√(2/N), and φ has σ√(2/N)/A
// (the regression covariance σ²(XᵀX)⁻¹; tests/unit/test_wave_record.cpp bounds the fit by it).
WaveFit fit_wave(const std::vector<double>& t, const std::vector<double>& eta, double omega, double from, double to) {
  WaveFit out;
  if (t.size() != eta.size()) return refuse(out, "t and eta differ in length");
  if (!(omega > 0.0) || !std::isfinite(omega)) return refuse(out, "omega is not positive and finite");
  std::vector<double> ts, ys;
  for (std::size_t k = 0; k < t.size(); ++k)
    if (std::isfinite(t[k]) && std::isfinite(eta[k]) && t[k] >= from && t[k] <= to) {
      ts.push_back(t[k]);
      ys.push_back(eta[k]);
    }
  out.samples = ts.size();
  if (ts.empty()) return refuse(out, format("no finite sample in the window [%g, %g]", from, to));
  for (std::size_t k = 1; k < ts.size(); ++k)
    if (!(ts[k] > ts[k - 1])) return refuse(out, format("times are not strictly increasing at t = %g (after %g)", ts[k], ts[k - 1]));
  const double period = 2.0 * M_PI / omega;
  out.periods = (ts.back() - ts.front()) / period;
  // The window's span is known to within one sample interval (a record sampled every few steps has
  // its first and last samples up to an interval inside the window's ends): a window of exactly
  // two periods passes.
  const double interval = ts.size() > 1 ? (ts.back() - ts.front()) / static_cast<double>(ts.size() - 1) / period : 0.0;
  if (out.periods + interval < kMinPeriods * (1.0 - 1e-9))
    return refuse(out, format("the samples span %.3g periods, fewer than %.0f", out.periods, kMinPeriods));
  if (static_cast<double>(ts.size()) < kMinSamplesPerPeriod * out.periods)
    return refuse(out,
                  format("%.3g samples per period, fewer than %.0f", static_cast<double>(ts.size()) / out.periods, kMinSamplesPerPeriod));

  const Eigen::Index n = static_cast<Eigen::Index>(ts.size());
  Eigen::MatrixXd x(n, 3);
  Eigen::VectorXd y(n);
  for (Eigen::Index k = 0; k < n; ++k) {
    const double w = omega * ts[static_cast<std::size_t>(k)];
    x(k, 0) = 1.0;
    x(k, 1) = std::cos(w);
    x(k, 2) = std::sin(w);
    y(k) = ys[static_cast<std::size_t>(k)];
  }
  const Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(x);
  if (qr.rank() < 3) return refuse(out, "the constant, cos and sin columns are not independent on these samples");
  const Eigen::Vector3d c = qr.solve(y);
  const double m = c(0), a = c(1), b = c(2);
  out.mean = m;
  out.amplitude = std::hypot(a, b);
  out.height = 2.0 * out.amplitude;
  // a cos ωt + b sin ωt = A cos(ωt + φ) with A cos φ = a, −A sin φ = b.
  out.phase = wrap(std::atan2(-b, a));
  out.rms_rel = std::sqrt((y - x * c).squaredNorm() / static_cast<double>(n)) / out.amplitude;
  zero_up_crossing(ts, ys, out);
  out.ok = std::isfinite(out.amplitude) && std::isfinite(out.phase);
  if (!out.ok) out.reason = "the fit is not finite";
  return out;
}

// φ(x) = φ0 − kx + 2π·(any integer) for η = A cos(ωt − kx + φ0) (the header's convention), so
// φ2 − φ1 = −kΔx + 2πn with Δx = x2 − x1, and k = (2πn − Δφ)/Δx. The n that puts k nearest to k_guess
// is the integer nearest to (k_guess Δx + Δφ)/(2π), for either sign of Δx.
Wavenumber wavenumber_from_phases(double x1, double phase1, double x2, double phase2, double k_guess) {
  Wavenumber out;
  if (!std::isfinite(x1) || !std::isfinite(x2) || !std::isfinite(phase1) || !std::isfinite(phase2) || !std::isfinite(k_guess)) {
    out.reason = "a position, phase or k_guess is not finite";
    return out;
  }
  if (!(k_guess > 0.0)) {
    out.reason = "k_guess is not positive";
    return out;
  }
  const double dx = x2 - x1;
  if (dx == 0.0) {
    out.reason = "the probes are at the same x";
    return out;
  }
  const double dphi = phase2 - phase1;
  out.branch_spacing = 2.0 * M_PI / std::fabs(dx);
  out.branch = std::lround((k_guess * dx + dphi) / (2.0 * M_PI));
  out.k = (2.0 * M_PI * static_cast<double>(out.branch) - dphi) / dx;
  out.wavelength = 2.0 * M_PI / out.k;
  out.ok = out.k > 0.0;
  if (!out.ok) out.reason = "the branch nearest to k_guess has k <= 0";
  return out;
}

}  // namespace wallbench::wave_record
