// Prescribed rigid motion of a wall body (core/include/wallbench/motion_law.hpp, docs/motion.md):
// the motion laws, each with its exact first and second time derivatives, the smoothstep ramp, the
// natural cubic spline of a motion table, and the reading of the "motion" object.
#include "wallbench/motion_law.hpp"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <map>
#include <sstream>
#include <utility>

#include "wallbench/errors.hpp"
#include "wallbench/json_reader.hpp"

namespace wallbench {
namespace fs = std::filesystem;
using nlohmann::json;

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kRadPerDeg = kPi / 180.0;

// Admissible ranges (docs/motion.md lists each). As in the scenario reader: wide enough for any
// wave maker, sloshing rig or rolling tank, narrow enough that a typo (1e300, a sign) is refused
// before it blows up a run.
constexpr double kMaxCoordinate = 1e6;    // m: the scenario's bound on a point
constexpr double kMaxAmplitude = 1e4;     // m: the scenario's bound on a length (a 10 km tank)
constexpr double kMaxSpeed = 1e5;         // m/s: the scenario's bound on a fluid block's velocity
constexpr double kMaxAcceleration = 1e5;  // m/s²: 10⁴ g, beyond any shaker
constexpr double kMaxTime = 1e5;          // s: the scenario's bound on time.end
constexpr double kMaxAngleDeg = 360.0;    // °: an amplitude or phase beyond one turn is a typo
constexpr std::size_t kMinTableRows = 4;  // fewer: S'' = 0 at both ends leaves a line (2 rows) or one hat of S'' (3)

std::string num(double v) { return json(v).dump(); }

// ---- reading helpers ----

// A value in [lo, hi] (or (lo, hi] with open_lo), refused as the scenario reader refuses one.
void check_in(const std::string& where, double v, double lo, double hi, const std::string& unit, const std::string& fix,
              bool open_lo = false) {
  if ((open_lo ? v > lo : v >= lo) && v <= hi) return;
  if (open_lo && lo == 0.0)
    throw InputError(where, "must be > 0 and at most " + num(hi) + (unit.empty() ? "" : " " + unit) + ", got " + num(v), fix);
  throw InputError(where,
                   "must lie in " + std::string(open_lo ? "(" : "[") + num(lo) + ", " + num(hi) + "]" + (unit.empty() ? "" : " " + unit) +
                       ", got " + num(v),
                   fix);
}

// A required duration in (0, kMaxTime] s.
// Rates about the pivot: 10⁴ rad/s (or rad/s²) is beyond any tank or paddle, and keeps a typo out.
constexpr double kMaxAngularRate = 1e4;

double required_duration(JsonReader& r, const std::string& key, const std::string& fix) {
  const double v = r.required_number(key);
  check_in(r.path(key), v, 0.0, kMaxTime, "s", fix, true);
  return v;
}

// A required [x, y] pair, each component in [−bound, bound].
std::pair<double, double> required_pair(JsonReader& r, const std::string& key, double bound, const std::string& unit,
                                        const std::string& fix) {
  if (!r.has(key)) {
    r.raw(key);  // known, so that the message of a later finish() lists it
    throw InputError(r.path(key), "is required but missing", "add \"" + key + "\": [x, y] in " + unit);
  }
  const auto v = r.numbers(key, 2, {});
  for (std::size_t k = 0; k < 2; ++k) check_in(r.path(key) + "/" + std::to_string(k), v[k], -bound, bound, unit, fix);
  return {v[0], v[1]};
}

// ---- the ramp ----

// The ramp's factor r(t) with its two derivatives and its first and second integrals from 0.
struct RampValues {
  double r = 1.0, dr = 0.0, d2r = 0.0;  // r, dr/dt, d²r/dt²
  double int1 = 0.0, int2 = 0.0;        // ∫₀ᵗ r, ∫₀ᵗ∫₀ᵘ r
};

// The smoothstep ramp r(s) = 3s² − 2s³, s = t/T ∈ [0, 1], r = 1 after: the cubic with r(0) = 0,
// r(1) = 1 and r'(0) = r'(1) = 0, so a ramped quantity starts from zero and joins the unramped law
// with its value and slope (C¹; r'' jumps from ±6/T² to 0 at both ends). No ramp is r ≡ 1.
class Ramp {
 public:
  Ramp() = default;
  explicit Ramp(double duration) : duration_(duration) {}
  bool active() const { return duration_ > 0.0; }

  RampValues at(double t) const {
    RampValues v;
    if (!active()) {  // r ≡ 1: ∫₀ᵗ 1 = t, ∫₀ᵗ∫₀ᵘ 1 = t²/2
      v.int1 = t;
      v.int2 = 0.5 * t * t;
      return v;
    }
    const double T = duration_, s = t / T;
    if (s < 1.0) {
      // d/dt = (1/T) d/ds: r' = 6s(1 − s)/T, r'' = 6(1 − 2s)/T². With dt = T ds,
      // ∫₀ᵗ r = T ∫₀ˢ (3σ² − 2σ³) dσ = T(s³ − s⁴/2) and ∫₀ᵗ∫₀ᵘ r = T² ∫₀ˢ (σ³ − σ⁴/2) dσ = T²(s⁴/4 − s⁵/10).
      v.r = s * s * (3.0 - 2.0 * s);
      v.dr = 6.0 * s * (1.0 - s) / T;
      v.d2r = 6.0 * (1.0 - 2.0 * s) / (T * T);
      v.int1 = T * s * s * s * (1.0 - 0.5 * s);
      v.int2 = T * T * s * s * s * s * (0.25 - 0.1 * s);
      return v;
    }
    // After the ramp r = 1; the integrals continue from their values at s = 1, T/2 and T²(1/4 − 1/10) = 0.15 T².
    const double after = t - T;
    v.int1 = 0.5 * T + after;
    v.int2 = 0.15 * T * T + 0.5 * T * after + 0.5 * after * after;
    return v;
  }

 private:
  double duration_ = 0.0;  // T (s); 0: no ramp
};

// The law's optional "ramp": {"form": "smoothstep", "duration": T}.
Ramp read_ramp(JsonReader& law) {
  const json& spec = law.raw("ramp");
  if (spec.is_null()) return Ramp();
  JsonReader r(spec, law.path("ramp"));
  r.choice("form", "smoothstep", {"smoothstep"});
  const double duration = required_duration(r, "duration", "give the ramp's duration in s (> 0), e.g. one period of the motion");
  r.finish();
  law.set_resolved("ramp", r.resolved());
  return Ramp(duration);
}

// ---- laws of the form e·f(t) ----

// A scalar time function with its first and second derivatives.
struct Shape {
  double f = 0.0, df = 0.0, d2f = 0.0;
};

// Before release nothing moves (motion_law.hpp): a law asked at t < 0 gives its t = 0 pose at rest.
MotionTerm at_rest_from(MotionTerm m) {
  m.vx = m.vy = m.omega = 0.0;
  m.ax = m.ay = m.alpha = 0.0;
  return m;
}

// A law X(t) = e·f(t): a fixed direction e = (x, y, θ) in (m, m, rad) times a scalar function f,
// so that X' = e·f' and X'' = e·f''. Every law but the table is of this form.
class ScaledLaw : public MotionLaw {
 public:
  ScaledLaw(double ex, double ey, double etheta, json description)
      : ex_(ex), ey_(ey), etheta_(etheta), description_(std::move(description)) {}

  MotionTerm at(double t) const final {
    if (t < 0.0) return at_rest_from(at(0.0));
    const Shape s = shape(t);
    MotionTerm m;
    m.x = ex_ * s.f, m.y = ey_ * s.f, m.theta = etheta_ * s.f;
    m.vx = ex_ * s.df, m.vy = ey_ * s.df, m.omega = etheta_ * s.df;
    m.ax = ex_ * s.d2f, m.ay = ey_ * s.d2f, m.alpha = etheta_ * s.d2f;
    return m;
  }
  json describe() const final { return description_; }

 protected:
  virtual Shape shape(double t) const = 0;

 private:
  double ex_, ey_, etheta_;
  json description_;
};

// A rate held constant after its ramp: of order 1 a velocity U·r(t) (displacement U·∫₀ᵗ r,
// acceleration U·r'(t); U·t, U, 0 without a ramp), of order 2 an acceleration a·r(t) (velocity
// a·∫₀ᵗ r, displacement a·∫₀ᵗ∫₀ᵘ r; ½at², at, a without a ramp). The rate itself is ramped, so a
// ramped acceleration rises monotonically from 0 to a and never exceeds |a|: ramping the
// displacement ½at² instead gives the acceleration a·(r''t²/2 + 2r't + r) = a·(18s² − 20s³) within
// the ramp, whose peak at s = 0.6 is 2.16·a (docs/motion.md).
class RampedRate final : public ScaledLaw {
 public:
  RampedRate(int order, double ex, double ey, double etheta, Ramp ramp, json description)
      : ScaledLaw(ex, ey, etheta, std::move(description)), order_(order), ramp_(ramp) {}

 protected:
  Shape shape(double t) const override {
    const RampValues r = ramp_.at(t);
    return order_ == 1 ? Shape{r.int1, r.r, r.dr} : Shape{r.int2, r.int1, r.r};
  }

 private:
  int order_;
  Ramp ramp_;
};

// X = e·r(t)·sin(Ωt + φ), Ω = 2π/P, with e the amplitude (Ax, Ay, 0) of a translation or (0, 0, A)
// of a rotation: the amplitude is ramped. With g = sin(Ωt + φ), g' = Ω cos(Ωt + φ), g'' = −Ω² g,
// the product rule gives (rg)' = r'g + rg' and (rg)'' = r''g + 2r'g' + rg''.
class Sinusoid final : public ScaledLaw {
 public:
  Sinusoid(double ex, double ey, double etheta, double period, double phase_rad, Ramp ramp, json description)
      : ScaledLaw(ex, ey, etheta, std::move(description)), omega_(2.0 * kPi / period), phase_(phase_rad), ramp_(ramp) {}

 protected:
  Shape shape(double t) const override {
    const RampValues r = ramp_.at(t);
    const double g = std::sin(omega_ * t + phase_), dg = omega_ * std::cos(omega_ * t + phase_), d2g = -omega_ * omega_ * g;
    return {r.r * g, r.dr * g + r.r * dg, r.d2r * g + 2.0 * r.dr * dg + r.r * d2g};
  }

 private:
  double omega_, phase_;
  Ramp ramp_;
};

// A measured lifting law written as a polynomial of the laws' clock (a gate's opening, fitted to
// experiment): x(τ) = Σ_k cx_k τ^k, y(τ) = Σ_k cy_k τ^k (k = 1, 2, ...; the displacement is 0 at
// τ = 0), its derivatives term by term, for τ ≤ `until`; after it the body goes on at the
// velocity it has there (the value and slope continue, the acceleration drops to 0), so a fit
// valid while the gate is in the water does not reverse the gate once it is out.
class Polynomial final : public MotionLaw {
 public:
  Polynomial(std::vector<double> cx, std::vector<double> cy, double until, json description)
      : cx_(std::move(cx)), cy_(std::move(cy)), until_(until), description_(std::move(description)) {}

  MotionTerm at(double t) const override {
    if (t < 0.0) return at_rest_from(at(0.0));
    const double tau = std::min(t, until_);
    const Shape x = eval(cx_, tau), y = eval(cy_, tau);
    MotionTerm m;
    m.x = x.f, m.vx = x.df, m.ax = x.d2f;
    m.y = y.f, m.vy = y.df, m.ay = y.d2f;
    if (t > until_) {
      m.x += m.vx * (t - until_), m.y += m.vy * (t - until_);
      m.ax = m.ay = 0.0;
    }
    return m;
  }
  json describe() const override { return description_; }

 private:
  static Shape eval(const std::vector<double>& c, double tau) {  // Horner's rule for f, f', f''
    Shape s;
    for (std::size_t k = c.size(); k-- > 0;) {
      s.d2f = s.d2f * tau + 2.0 * s.df;
      s.df = s.df * tau + s.f;
      s.f = s.f * tau + c[k];
    }
    s.d2f = s.d2f * tau + 2.0 * s.df;  // the τ⁰ term is 0: one more step of Horner's rule
    s.df = s.df * tau + s.f;
    s.f = s.f * tau;
    return s;
  }
  std::vector<double> cx_, cy_;
  double until_;
  json description_;
};

// ---- the table's natural cubic spline ----

// The natural cubic spline through (t_i, y_i): the C² piecewise cubic with S'' = 0 at both ends.
// With M_i = S''(t_i), h_i = t_{i+1} − t_i, continuity of S' at the inner knots gives the
// tridiagonal system h_{i−1} M_{i−1} + 2(h_{i−1} + h_i) M_i + h_i M_{i+1} = 6[(y_{i+1} − y_i)/h_i −
// (y_i − y_{i−1})/h_{i−1}], M_0 = M_{n−1} = 0 (de Boor, A Practical Guide to Splines, 1978, ch. IV;
// Press et al., Numerical Recipes, 3rd ed. 2007, §3.3). The system is strictly diagonally dominant,
// so elimination without pivoting (the Thomas algorithm) is stable.
class NaturalSpline {
 public:
  NaturalSpline(std::vector<double> t, std::vector<double> y) : t_(std::move(t)), y_(std::move(y)), m_(t_.size(), 0.0) {
    const std::size_t n = t_.size();
    std::vector<double> diag(n, 1.0), rhs(n, 0.0);
    for (std::size_t i = 1; i + 1 < n; ++i) {  // forward elimination of the sub-diagonal; row 0 is M_0 = 0
      const double hl = t_[i] - t_[i - 1], hr = t_[i + 1] - t_[i];
      diag[i] = 2.0 * (hl + hr);
      rhs[i] = 6.0 * ((y_[i + 1] - y_[i]) / hr - (y_[i] - y_[i - 1]) / hl);
      if (i == 1) continue;               // M_0 = 0: nothing to eliminate
      const double w = hl / diag[i - 1];  // row i's h_{i−1} M_{i−1} against row i−1's pivot, whose M_i coefficient is h_{i−1}
      diag[i] -= w * hl;
      rhs[i] -= w * rhs[i - 1];
    }
    for (std::size_t i = n - 2; i >= 1; --i) m_[i] = (rhs[i] - (t_[i + 1] - t_[i]) * m_[i + 1]) / diag[i];  // M_{n−1} = 0
  }

  // S, S', S'' at t. On [t_i, t_{i+1}] with a = t_{i+1} − t, b = t − t_i (the same sources):
  //   S = M_i a³/6h + M_{i+1} b³/6h + (y_i/h − M_i h/6) a + (y_{i+1}/h − M_{i+1} h/6) b.
  // Outside the knots S continues as the straight line of its end value and slope: with S'' = 0
  // there, the continuation stays C².
  Shape at(double t) const {
    const std::size_t n = t_.size();
    if (t <= t_.front()) return line(0, t);
    if (t >= t_.back()) return line(n - 1, t);
    const std::size_t i = static_cast<std::size_t>(std::upper_bound(t_.begin(), t_.end(), t) - t_.begin()) - 1;
    const double h = t_[i + 1] - t_[i], a = t_[i + 1] - t, b = t - t_[i];
    const double ca = y_[i] / h - m_[i] * h / 6.0, cb = y_[i + 1] / h - m_[i + 1] * h / 6.0;
    return {m_[i] * a * a * a / (6.0 * h) + m_[i + 1] * b * b * b / (6.0 * h) + ca * a + cb * b,
            -m_[i] * a * a / (2.0 * h) + m_[i + 1] * b * b / (2.0 * h) - ca + cb, m_[i] * a / h + m_[i + 1] * b / h};
  }

 private:
  // The end knot k's value and slope, extended linearly (M_k = 0 at a natural end).
  Shape line(std::size_t k, double t) const {
    const std::size_t i = k == 0 ? 0 : k - 1;  // the interval ending at k
    const double h = t_[i + 1] - t_[i];
    // S' at the ends of [t_i, t_{i+1}]: (y_{i+1} − y_i)/h − h(2M_i + M_{i+1})/6 at t_i, (y_{i+1} − y_i)/h + h(M_i + 2M_{i+1})/6 at t_{i+1}.
    const double secant = (y_[i + 1] - y_[i]) / h;
    const double slope = k == 0 ? secant - h * (2.0 * m_[i] + m_[i + 1]) / 6.0 : secant + h * (m_[i] + 2.0 * m_[i + 1]) / 6.0;
    return {y_[k] + slope * (t - t_[k]), slope, 0.0};
  }

  std::vector<double> t_, y_, m_;
};

// ---- the table law ----

struct TableRows {
  std::vector<double> t, x, y, theta_deg;
  std::vector<std::size_t> line;  // each row's line in the file (1-based), for messages
};

std::string trimmed(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r");
  if (b == std::string::npos) return "";
  return s.substr(b, s.find_last_not_of(" \t\r") - b + 1);
}

// The whole field as a number (strtod under the C locale the program runs in), or false.
bool parse_number(const std::string& field, double& out) {
  if (field.empty()) return false;
  char* end = nullptr;
  errno = 0;
  out = std::strtod(field.c_str(), &end);
  return end == field.c_str() + field.size() && errno != ERANGE;
}

std::vector<std::string> split_fields(const std::string& line) {
  std::vector<std::string> fields;
  std::stringstream ss(line);
  std::string field;
  while (std::getline(ss, field, ',')) fields.push_back(trimmed(field));
  if (!line.empty() && line.back() == ',') fields.emplace_back();  // a trailing comma is an empty column
  return fields;
}

// One CSV row "t, x, y, theta_deg" into `rows`. A first line of non-numbers is the header; it
// returns false then. `at` is "file line N", for messages.
bool read_row(const std::vector<std::string>& fields, bool may_be_header, const std::string& where, const std::string& at,
              TableRows& rows) {
  const std::string fix = "write rows of four numbers t, x, y, theta_deg (s, m, m, °), '#' for comments";
  if (fields.size() != 4)
    throw InputError(where, at + " has " + std::to_string(fields.size()) + " columns; a motion table has 4: t, x, y, theta_deg", fix);
  double v[4];
  int numbers = 0;
  for (int k = 0; k < 4; ++k) numbers += parse_number(fields[k], v[k]) ? 1 : 0;
  if (numbers == 0 && may_be_header) return false;
  for (int k = 0; k < 4; ++k) {
    if (!parse_number(fields[k], v[k])) throw InputError(where, at + ": '" + fields[k] + "' is not a number", fix);
    if (!std::isfinite(v[k])) throw InputError(where, at + ": " + fields[k] + " is not finite", fix);
  }
  rows.t.push_back(v[0]);
  rows.x.push_back(v[1]);
  rows.y.push_back(v[2]);
  rows.theta_deg.push_back(v[3]);
  return true;
}

TableRows read_table_file(const fs::path& file, const std::string& where) {
  std::ifstream in(file);
  if (!in)
    throw InputError(where, "cannot open the motion table " + file.string(), "check the path (relative to the scenario file's folder)");
  TableRows rows;
  std::string line;
  bool content_seen = false;
  for (std::size_t number = 1; std::getline(in, line); ++number) {
    const std::string text = trimmed(line);
    if (text.empty() || text[0] == '#') continue;
    const std::string at = file.string() + " line " + std::to_string(number);
    if (read_row(split_fields(text), !content_seen, where, at, rows)) rows.line.push_back(number);
    content_seen = true;
  }
  return rows;
}

// The table's own conditions and the run's: enough rows, t strictly increasing, starting at t ≤ 0
// (the spline is then defined from release; a first value held with zero rates before it would
// be a jump in velocity), reaching the end of the run on the laws' clock.
void check_table(const TableRows& rows, const std::string& file, const std::string& where, double time_end, double start) {
  const std::size_t n = rows.t.size();
  if (n < kMinTableRows)
    throw InputError(where, "the motion table " + file + " has " + std::to_string(n) + " rows; the spline needs at least 4",
                     "give at least 4 rows t, x, y, theta_deg");
  for (std::size_t i = 1; i < n; ++i)
    if (!(rows.t[i] > rows.t[i - 1]))
      throw InputError(where,
                       file + " line " + std::to_string(rows.line[i]) + ": t = " + num(rows.t[i]) +
                           " is not above t = " + num(rows.t[i - 1]) + " of line " + std::to_string(rows.line[i - 1]),
                       "make t strictly increasing down the table");
  if (rows.t.front() > 0.0)
    throw InputError(
        where,
        "the table must start at t ≤ 0: " + file + " line " + std::to_string(rows.line.front()) + " starts at t = " + num(rows.t.front()),
        "add a first row at t = 0 (or earlier), the body's pose at release");
  const double clock_end = time_end - start;  // the run's end on the laws' clock
  if (rows.t.back() < clock_end)
    throw InputError(where,
                     "the motion table " + file + " ends at t = " + num(rows.t.back()) + " s, before the run does: time.end − start = " +
                         num(time_end) + " − " + num(start) + " = " + num(clock_end) + " s",
                     "extend the table to t ≥ " + num(clock_end) + " s or shorten time.end");
}

// A displacement (x, y) and angle θ interpolated from a table by a natural cubic spline per
// column; velocity and acceleration are the spline's own derivatives (continuous: the spline is C²).
class Table final : public MotionLaw {
 public:
  Table(const TableRows& rows, json description)
      : x_(rows.t, rows.x), y_(rows.t, rows.y), theta_(rows.t, degrees_to_radians(rows.theta_deg)), description_(std::move(description)) {}

  MotionTerm at(double t) const override {
    if (t < 0.0) return at_rest_from(at(0.0));
    const Shape x = x_.at(t), y = y_.at(t), th = theta_.at(t);
    MotionTerm m;
    m.x = x.f, m.vx = x.df, m.ax = x.d2f;
    m.y = y.f, m.vy = y.df, m.ay = y.d2f;
    m.theta = th.f, m.omega = th.df, m.alpha = th.d2f;
    return m;
  }
  json describe() const override { return description_; }

 private:
  static std::vector<double> degrees_to_radians(std::vector<double> v) {
    for (double& d : v) d *= kRadPerDeg;
    return v;
  }
  NaturalSpline x_, y_, theta_;
  json description_;
};

// ---- the factories ----

// What a law needs to know of its surroundings.
struct LawContext {
  fs::path base_dir;      // the scenario file's folder
  double time_end = 0.0;  // the run's time.end (s after release)
  double start = 0.0;     // when the laws' clocks start (s after release)
};

using LawPointer = std::shared_ptr<const MotionLaw>;
using Factory = LawPointer (*)(JsonReader&, const LawContext&);

// Unknown keys refused, then the law made with its keys as read, defaults filled in (run.json).
template <class Law, class... Args>
LawPointer finished(JsonReader& r, Args&&... args) {
  r.finish();
  return std::make_shared<Law>(std::forward<Args>(args)..., r.resolved());
}

// The pair `key` ([x, y]) and the rate `angular_key` about the pivot (rad/s or rad/s²): the pair is
// required unless the rate is given (a pure rotation), each defaults to 0 otherwise.
struct LinearAndAngular {
  std::pair<double, double> linear{0.0, 0.0};
  double angular = 0.0;
};
LinearAndAngular linear_and_angular(JsonReader& r, const std::string& key, const std::string& angular_key, double bound,
                                    double angular_bound, const std::string& unit, const std::string& angular_unit) {
  LinearAndAngular out;
  const bool has_angular = r.has(angular_key);
  out.angular = r.in_range(angular_key, 0.0, -angular_bound, angular_bound, angular_unit,
                           "give the rate about the motion's pivot in " + angular_unit + " (counter-clockwise > 0)");
  if (has_angular && !r.has(key)) return out;
  out.linear = required_pair(r, key, bound, unit, "give [x, y] in " + unit);
  return out;
}

LawPointer make_constant_velocity(JsonReader& r, const LawContext&) {
  const auto u = linear_and_angular(r, "velocity", "angular_velocity", kMaxSpeed, kMaxAngularRate, "m/s", "rad/s");
  const Ramp ramp = read_ramp(r);
  return finished<RampedRate>(r, 1, u.linear.first, u.linear.second, u.angular, ramp);
}

LawPointer make_constant_acceleration(JsonReader& r, const LawContext&) {
  const auto a = linear_and_angular(r, "acceleration", "angular_acceleration", kMaxAcceleration, kMaxAngularRate, "m/s²", "rad/s²");
  const Ramp ramp = read_ramp(r);
  return finished<RampedRate>(r, 2, a.linear.first, a.linear.second, a.angular, ramp);
}

double read_period(JsonReader& r) { return required_duration(r, "period", "give the period in s (> 0)"); }

double read_phase_rad(JsonReader& r) {
  return r.in_range("phase_deg", 0.0, -kMaxAngleDeg, kMaxAngleDeg, "°", "give the phase φ in degrees (default 0)") * kRadPerDeg;
}

LawPointer make_sinusoidal_translation(JsonReader& r, const LawContext&) {
  const auto amp = required_pair(r, "amplitude", kMaxAmplitude, "m", "give the amplitude [Ax, Ay] in m");
  const double period = read_period(r), phase = read_phase_rad(r);
  const Ramp ramp = read_ramp(r);
  return finished<Sinusoid>(r, amp.first, amp.second, 0.0, period, phase, ramp);
}

LawPointer make_sinusoidal_rotation(JsonReader& r, const LawContext&) {
  const double amp = r.required_number("amplitude_deg");
  check_in(r.path("amplitude_deg"), amp, -kMaxAngleDeg, kMaxAngleDeg, "°", "give the angular amplitude in degrees");
  const double period = read_period(r), phase = read_phase_rad(r);
  const Ramp ramp = read_ramp(r);
  return finished<Sinusoid>(r, 0.0, 0.0, amp * kRadPerDeg, period, phase, ramp);
}

LawPointer make_polynomial(JsonReader& r, const LawContext&) {
  const std::string fix = "give the coefficients of τ, τ², τ³, ... as [c1, c2, c3] in m/s^k (at most 8)";
  const auto coefficients = [&](const char* key) {
    std::vector<double> c;
    const json& v = r.raw(key);
    if (v.is_null()) return c;
    if (!v.is_array() || v.empty() || v.size() > 8) throw InputError(r.path(key), "must be an array of 1 to 8 numbers", fix);
    for (std::size_t k = 0; k < v.size(); ++k) {
      if (!v[k].is_number() || !(std::abs(v[k].get<double>()) <= 1e6))
        throw InputError(r.path(key) + "/" + std::to_string(k), "must be a number within ±10^6, got " + v[k].dump(), fix);
      c.push_back(v[k].get<double>());
    }
    r.set_resolved(key, c);
    return c;
  };
  std::vector<double> cx = coefficients("x"), cy = coefficients("y");
  if (cx.empty() && cy.empty()) throw InputError(r.where(), "a polynomial law needs \"x\" or \"y\" coefficients", fix);
  const double until = required_duration(r, "until", "give the time in s (laws' clock) up to which the polynomial holds");
  return finished<Polynomial>(r, std::move(cx), std::move(cy), until);
}

LawPointer make_table(JsonReader& r, const LawContext& c) {
  if (r.has("ramp"))
    throw InputError(r.path("ramp"), "a table takes no ramp: its rows are the motion",
                     "remove \"ramp\" and write the start-up into the table's rows");
  if (!r.has("file")) {
    r.raw("file");
    throw InputError(r.path("file"), "is required but missing", "add \"file\": \"motion.csv\" (columns t, x, y, theta_deg)");
  }
  const std::string file = r.text("file", "");
  const fs::path path = fs::path(file).is_absolute() ? fs::path(file) : c.base_dir / file;
  const TableRows rows = read_table_file(path, r.path("file"));
  check_table(rows, path.string(), r.path("file"), c.time_end, c.start);
  r.finish();
  json description = r.resolved();
  description["rows"] = rows.t.size();
  description["time_range"] = {rows.t.front(), rows.t.back()};
  return std::make_shared<Table>(rows, std::move(description));
}

// The "type" string to its law: a table, not a chain of comparisons.
const std::map<std::string, Factory>& factories() {
  static const std::map<std::string, Factory> table = {
      {"constant_velocity", make_constant_velocity},
      {"constant_acceleration", make_constant_acceleration},
      {"sinusoidal_translation", make_sinusoidal_translation},
      {"sinusoidal_rotation", make_sinusoidal_rotation},
      {"table", make_table},
      {"polynomial", make_polynomial},
  };
  return table;
}

LawPointer read_law(const json& spec, const std::string& where, const LawContext& c) {
  JsonReader r(spec, where);
  std::vector<std::string> types;
  for (const auto& entry : factories()) types.push_back(entry.first);
  if (!r.has("type")) {
    std::string all;
    for (const auto& t : types) all += (all.empty() ? "" : ", ") + t;
    throw InputError(r.path("type"), "is required but missing", "add \"type\": one of " + all);
  }
  const std::string type = r.choice("type", "", types);
  return factories().at(type)(r, c);
}

MotionTerm sum_at(const std::vector<LawPointer>& laws, double t) {
  MotionTerm s;
  for (const auto& law : laws) {
    const MotionTerm m = law->at(t);
    s.x += m.x, s.y += m.y, s.theta += m.theta;
    s.vx += m.vx, s.vy += m.vy, s.omega += m.omega;
    s.ax += m.ax, s.ay += m.ay, s.alpha += m.alpha;
  }
  return s;
}

}  // namespace

RigidMotion RigidMotion::from_json(const json& spec, const std::string& where, const fs::path& base_dir, double time_end) {
  JsonReader r(spec, where);
  RigidMotion m;
  const auto pivot = r.numbers("pivot", 2, {0.0, 0.0});
  for (std::size_t k = 0; k < 2; ++k)
    check_in(r.path("pivot") + "/" + std::to_string(k), pivot[k], -kMaxCoordinate, kMaxCoordinate, "m",
             "give the rotation's pivot [x, y] in the body frame (m)");
  m.pivot_ = {pivot[0], pivot[1]};
  m.start_ = r.in_range("start", 0.0, 0.0, kMaxTime, "s", "give the delay after release at which the laws' clocks start (default 0)");
  const json& laws = r.raw("laws");
  r.finish();  // before the laws: a misspelt "laws" is named as the unknown key it is
  const std::string fix = "write \"laws\": [{\"type\": \"sinusoidal_translation\", \"amplitude\": [0.05, 0], \"period\": 1}]";
  if (laws.is_null()) throw InputError(r.path("laws"), "is required but missing", fix);
  if (!laws.is_array() || laws.empty()) throw InputError(r.path("laws"), "must be a non-empty array of motion laws", fix);
  const LawContext context{base_dir, time_end, m.start_};
  for (std::size_t i = 0; i < laws.size(); ++i) m.laws_.push_back(read_law(laws[i], r.path("laws") + "/" + std::to_string(i), context));
  m.at_zero_ = sum_at(m.laws_, 0.0);
  return m;
}

BodyKinematics RigidMotion::at(double t) const {
  BodyKinematics k = BodyKinematics::at_rest(pivot_);
  k.moving = moves();
  if (!moves() || t < start_) return k;  // at start itself the laws run (their rates at τ = 0)
  // Positions are counted from the laws' t = 0 (the file's geometry is the body at release);
  // rates are not: a law whose velocity at 0 is not zero starts impulsively (docs/motion.md).
  const MotionTerm s = sum_at(laws_, t - start_);
  k.displacement = {s.x - at_zero_.x, s.y - at_zero_.y};
  k.angle = s.theta - at_zero_.theta;
  k.cos_angle = std::cos(k.angle);
  k.sin_angle = std::sin(k.angle);
  k.velocity = {s.vx, s.vy};
  k.omega = s.omega;
  k.acceleration = {s.ax, s.ay};
  k.alpha = s.alpha;
  return k;
}

json RigidMotion::describe() const {
  json laws = json::array();
  for (const auto& law : laws_) laws.push_back(law->describe());
  return {{"pivot", {pivot_.x, pivot_.y}}, {"start", start_}, {"laws", laws}};
}

}  // namespace wallbench
