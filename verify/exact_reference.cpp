// verify/exact_reference.cpp — MPFR ops, rigorous double-interval ops, and the reference that tries the
// interval first and falls back to MPFR (doubling its precision until two precisions round alike).
#include "verify/exact_reference.h"

#include <algorithm>
#include <bit>
#include <cfloat>
#include <cmath>
#include <limits>

#include "verify/ulp.h"

namespace brdf::verify {

// ---- Directed double rounding ----

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kDenorm = std::numeric_limits<double>::denorm_min();
constexpr Interval kNan{kNaN, kNaN};      // certainly NaN
constexpr Interval kMaybeNan{kNaN, 0.0};  // NaN or some value: left to MPFR
// Inside [kTiny, kHuge] the FMA residuals and TwoSum errors are exact (no underflow, no overflow).
constexpr double kTiny = 0x1p-900, kHuge = 0x1p1000;

inline bool same_bits(double a, double b) { return std::bit_cast<uint64_t>(a) == std::bit_cast<uint64_t>(b); }
inline bool is_nan(Interval a) { return !(a.lo <= a.hi); }  // certainly or maybe NaN
inline bool certain_nan(Interval a) { return std::isnan(a.lo) && std::isnan(a.hi); }
// The result of an op with a NaN operand: certainly NaN when an operand certainly is.
inline Interval nan_of(Interval a, Interval b = {}) { return certain_nan(a) || certain_nan(b) ? kNan : kMaybeNan; }
// A result whose ends are NaN: both ends (a point computation) certainly, one end maybe.
inline Interval nan_result(Interval r) { return std::isnan(r.lo) && std::isnan(r.hi) ? kNan : kMaybeNan; }
inline bool is_point(Interval a) { return same_bits(a.lo, a.hi); }
// Whether the exact value is certainly not zero (see Interval for the encoding).
inline bool nonzero(Interval a) {
  return a.lo > 0 || a.hi < 0 ||
         (!is_point(a) && ((a.lo == 0 && !std::signbit(a.lo)) || (a.hi == 0 && std::signbit(a.hi))));
}
// A new interval in the zero-end encoding; |nz()| (called only when an end is zero) says whether the
// exact value is certainly not zero.
template <class F>
inline Interval make(double lo, double hi, F nz) {
  if ((lo != 0 && hi != 0) || same_bits(lo, hi)) return {lo, hi};
  if (lo == 0 && hi == 0) return {-0.0, 0.0};
  const bool known = nz();
  if (lo == 0) lo = known ? 0.0 : -0.0;
  if (hi == 0) hi = known ? -0.0 : 0.0;
  return {lo, hi};
}
inline bool no() { return false; }
inline bool bounded(Interval a) { return a.lo > -kInf && a.hi < kInf; }
inline bool may_be_zero(Interval a) { return a.lo <= 0 && a.hi >= 0 && !nonzero(a); }
// The hull of two outcomes: a zero point there has an unknown sign.
inline Interval hull(double lo, double hi, bool nz) {
  if (lo == 0 && hi == 0) return {-0.0, 0.0};
  return make(lo, hi, [&] { return nz; });
}

inline double down2(double x) { return next_double_down(next_double_down(x)); }  // around libm results: 2 ulps
inline double up2(double x) { return next_double_up(next_double_up(x)); }

// The roundings down and up of an exact value whose nearest double is |r|.
struct Dir {
  double dn, up;
};
// |e| has the sign of (exact − r).
inline Dir directed(double r, double e) { return {e < 0 ? next_double_down(r) : r, e > 0 ? next_double_up(r) : r}; }
// Outside the safe range: |r| itself when the operation is known exact (zeros, infinite operands); an
// overflow of finite operands lies beyond ±DBL_MAX; an underflow to ±0 keeps its sign; otherwise one ulp
// outward bounds a rounding to nearest.
inline Dir widen(double r, bool exact) {
  if (exact || r != r) return {r, r};
  if (r == kInf) return {DBL_MAX, kInf};
  if (r == -kInf) return {-kInf, -DBL_MAX};
  if (r == 0) return std::signbit(r) ? Dir{-kDenorm, -0.0} : Dir{0.0, kDenorm};
  return {next_double_down(r), next_double_up(r)};
}

inline Dir add_dir(double a, double b) {
  const double s = a + b;
  if (!(std::fabs(s) <= kHuge)) return widen(s, std::isinf(a) || std::isinf(b));
  const double bb = s - a;
  return directed(s, (a - (s - bb)) + (b - bb));  // TwoSum: exact, subnormals included
}
inline Dir mul_dir(double a, double b) {
  const double p = a * b, ap = std::fabs(p);
  if (ap >= kTiny && ap <= kHuge) return directed(p, std::fma(a, b, -p));
  return widen(p, a == 0 || b == 0 || std::isinf(a) || std::isinf(b));
}
inline Dir div_dir(double a, double b) {  // b != 0
  const double q = a / b, aq = std::fabs(q), aa = std::fabs(a), ab = std::fabs(b);
  if (aq >= kTiny && aq <= kHuge && aa >= kTiny && aa <= kHuge && ab >= kTiny && ab <= kHuge)
    return directed(q, b > 0 ? std::fma(-q, b, a) : -std::fma(-q, b, a));  // a − q·b, exact
  return widen(q, a == 0 || std::isinf(a) || std::isinf(b));
}
inline Dir sqrt_dir(double a) {  // a >= 0
  const double s = std::sqrt(a);
  if (a >= kTiny && a <= kHuge) return directed(s, std::fma(-s, s, a));
  return widen(s, a == 0 || std::isinf(a));
}

// Whether every value of |a| has one known sign (a zero point with equal bits counts).
inline bool sign_known(Interval a) { return is_point(a) || (nonzero(a) && (a.lo >= 0 || a.hi <= 0)); }
// A product or quotient that is a zero point keeps its sign only when both operands' signs are known.
inline Interval fix_zero(Interval r, Interval a, Interval b) {
  if (r.lo == 0 && r.hi == 0 && !(sign_known(a) && sign_known(b))) return {-0.0, 0.0};
  return r;
}
}  // namespace

// ---- DoubleIntervalOps ----

// An infinite end means the value may be infinite: inf − inf, 0·inf and inf/inf may then be NaN.
Interval DoubleIntervalOps::add(Interval a, Interval b) {
  if (is_nan(a) || is_nan(b)) return nan_of(a, b);
  if (!(is_point(a) && is_point(b)) && ((a.lo == -kInf && b.hi == kInf) || (a.hi == kInf && b.lo == -kInf)))
    return kMaybeNan;
  const Interval r = make(add_dir(a.lo, b.lo).dn, add_dir(a.hi, b.hi).up, [&] {
    return (nonzero(a) || nonzero(b)) && ((a.lo >= 0 && b.lo >= 0) || (a.hi <= 0 && b.hi <= 0));
  });
  return is_nan(r) ? nan_result(r) : r;
}

// Sign-case products and quotients: for a point operand both ends come from the same pair, so exact
// results stay points with IEEE signs.
Interval DoubleIntervalOps::mul(Interval x, Interval y) {
  if (is_nan(x) || is_nan(y)) return nan_of(x, y);
  if (!(is_point(x) && is_point(y)) && ((may_be_zero(x) && !bounded(y)) || (may_be_zero(y) && !bounded(x))))
    return kMaybeNan;
  const double a = x.lo, b = x.hi, c = y.lo, d = y.hi;
  Interval r;
  if (a >= 0) {
    r = c >= 0   ? Interval{mul_dir(a, c).dn, mul_dir(b, d).up}
        : d <= 0 ? Interval{mul_dir(b, c).dn, mul_dir(a, d).up}
                 : Interval{mul_dir(b, c).dn, mul_dir(b, d).up};
  } else if (b <= 0) {
    r = c >= 0   ? Interval{mul_dir(a, d).dn, mul_dir(b, c).up}
        : d <= 0 ? Interval{mul_dir(b, d).dn, mul_dir(a, c).up}
                 : Interval{mul_dir(a, d).dn, mul_dir(a, c).up};
  } else {
    r = c >= 0   ? Interval{mul_dir(a, d).dn, mul_dir(b, d).up}
        : d <= 0 ? Interval{mul_dir(b, c).dn, mul_dir(a, c).up}
                 : Interval{std::min(mul_dir(a, d).dn, mul_dir(b, c).dn), std::max(mul_dir(a, c).up, mul_dir(b, d).up)};
  }
  if (is_nan(r)) return nan_result(r);
  return fix_zero(make(r.lo, r.hi, [&] { return nonzero(x) && nonzero(y); }), x, y);
}

Interval DoubleIntervalOps::div(Interval x, Interval y) {
  if (is_nan(x) || is_nan(y)) return nan_of(x, y);
  if (!(is_point(x) && is_point(y)) && !bounded(x) && !bounded(y)) return kMaybeNan;
  const double a = x.lo, b = x.hi, c = y.lo, d = y.hi;
  Interval r;
  if (c > 0) {
    r = a >= 0   ? Interval{div_dir(a, d).dn, div_dir(b, c).up}
        : b <= 0 ? Interval{div_dir(a, c).dn, div_dir(b, d).up}
                 : Interval{div_dir(a, c).dn, div_dir(b, c).up};
  } else if (d < 0) {
    r = a >= 0   ? Interval{div_dir(b, d).dn, div_dir(a, c).up}
        : b <= 0 ? Interval{div_dir(b, c).dn, div_dir(a, d).up}
                 : Interval{div_dir(b, d).dn, div_dir(a, d).up};
  } else if (is_point(y) && (a > 0 || b < 0)) {  // a nonzero value over a signed zero: ±inf
    const double s = std::signbit(c) != (b < 0) ? -kInf : kInf;
    return {s, s};
  } else {
    return is_point(x) && is_point(y) && x.lo == 0 ? kNan : kMaybeNan;  // 0/0; a divisor that may be 0
  }
  if (is_nan(r)) return nan_result(r);
  return fix_zero(make(r.lo, r.hi, [&] { return nonzero(x) && bounded(y); }), x, y);
}

// min(a, b) = b < a ? b : a; an undecided comparison gives the hull of both outcomes.
Interval DoubleIntervalOps::min(Interval a, Interval b) {
  const Tri c = lt(b, a);
  if (c != Tri::Unknown) return c == Tri::True ? b : a;
  if (is_nan(a) || is_nan(b)) return kMaybeNan;
  return hull(std::min(a.lo, b.lo), std::min(a.hi, b.hi), nonzero(a) && nonzero(b));
}
Interval DoubleIntervalOps::max(Interval a, Interval b) {
  const Tri c = lt(a, b);
  if (c != Tri::Unknown) return c == Tri::True ? b : a;
  if (is_nan(a) || is_nan(b)) return kMaybeNan;
  return hull(std::max(a.lo, b.lo), std::max(a.hi, b.hi), nonzero(a) && nonzero(b));
}
Interval DoubleIntervalOps::abs(Interval a) {
  if (is_nan(a)) return nan_of(a);
  auto nz = [&] { return nonzero(a); };
  if (a.lo >= 0) return make(std::fabs(a.lo), std::fabs(a.hi), nz);
  if (a.hi <= 0) return make(std::fabs(a.hi), std::fabs(a.lo), nz);
  return make(0.0, std::max(-a.lo, a.hi), no);
}
Interval DoubleIntervalOps::sqrt(Interval a) {
  if (is_nan(a) || a.lo < 0) return a.hi < 0 ? kNan : nan_of(a);
  return make(sqrt_dir(a.lo).dn, sqrt_dir(a.hi).up, [&] { return nonzero(a); });
}

namespace {
// e^x and 2^x: increasing, > 0 for x > -inf; exact at ±inf, 0 (and 2^k), else libm widened.
Interval exp_interval(Interval a, bool base2) {
  auto f = [base2](double x) { return base2 ? std::exp2(x) : std::exp(x); };
  if (is_nan(a)) return nan_of(a);
  if (is_point(a) && std::isinf(a.lo)) return a.lo > 0 ? a : Interval{0.0, 0.0};
  if (a.lo == a.hi && std::fabs(a.lo) <= 1000 && a.lo == static_cast<double>(static_cast<int>(a.lo)) &&
      (base2 || a.lo == 0)) {
    const double v = std::ldexp(1.0, static_cast<int>(a.lo));
    return {v, v};
  }
  return make(std::max(down2(f(a.lo)), 0.0), up2(f(a.hi)), [&] { return a.lo > -kInf; });
}
// log and log2 over x >= 0: -inf at zero, exact at +inf and 1 (log2: 2^k), else libm widened.
Interval log_interval(Interval a, bool base2) {
  auto f = [base2](double x) { return base2 ? std::log2(x) : std::log(x); };
  if (is_nan(a) || a.lo < 0) return a.hi < 0 ? kNan : nan_of(a);
  if (a.hi == 0) return {-kInf, -kInf};
  if (a.lo == kInf) return a;
  if (a.lo == a.hi) {
    const uint64_t bits = std::bit_cast<uint64_t>(a.lo);
    const int e = static_cast<int>(bits >> 52);  // the sign bit is 0 here
    if ((bits & ((uint64_t{1} << 52) - 1)) == 0 && e != 0 && e != 0x7ff && (base2 || e == 1023)) {
      const double v = base2 ? e - 1023 : 0.0;
      return {v, v};
    }
  }
  return make(a.lo == 0 ? -kInf : down2(f(a.lo)), up2(f(a.hi)), no);
}
}  // namespace

Interval DoubleIntervalOps::exp(Interval a) { return exp_interval(a, false); }
Interval DoubleIntervalOps::exp2(Interval a) { return exp_interval(a, true); }
Interval DoubleIntervalOps::log(Interval a) { return log_interval(a, false); }
Interval DoubleIntervalOps::log2(Interval a) { return log_interval(a, true); }

Interval DoubleIntervalOps::pow(Interval a, Interval b) {
  const bool b_point = b.lo == b.hi;
  if ((b_point && b.lo == 0) || (a.lo == 1 && a.hi == 1)) return {1.0, 1.0};  // even with a NaN
  if (is_nan(a) || is_nan(b)) {  // NaN, unless the other operand may make it 1
    const bool certain = (certain_nan(a) && !is_nan(b) && !may_be_zero(b)) ||
                         (certain_nan(b) && !is_nan(a) && !(a.lo <= 1 && a.hi >= 1));
    return certain ? kNan : kMaybeNan;
  }
  if (b_point && std::isinf(b.lo) && a.lo > 0 && (a.hi < 1 || a.lo > 1))  // x^±inf: 0 or inf
    return (a.hi < 1) == (b.lo > 0) ? Interval{0.0, 0.0} : Interval{kInf, kInf};
  if (b_point && b.lo == 1) return a;
  if (b_point && b.lo == 2) return mul(a, a);
  if (a.lo > 0) {
    // x^y = e^(y ln x) is bilinear in (y, ln x) at the exponent, so its extremes are at the corners.
    double lo = std::pow(a.lo, b.lo), hi = lo;
    auto corner = [&](double x, double y) {
      const double r = std::pow(x, y);
      lo = std::min(lo, r);
      hi = std::max(hi, r);
    };
    if (!b_point) corner(a.lo, b.hi);
    if (a.lo != a.hi) corner(a.hi, b.lo);
    if (a.lo != a.hi && !b_point) corner(a.hi, b.hi);
    return make(std::max(down2(lo), 0.0), up2(hi), [&] { return a.hi < kInf && bounded(b); });
  }
  if (is_point(a) && same_bits(a.lo, 0.0)) {  // +0
    if (b.lo > 0) return {0.0, 0.0};
    if (b.hi < 0) return {kInf, kInf};
  }
  // A finite negative base to a power with no integer in its interval: NaN. Other x <= 0: left to MPFR.
  const double k = std::floor(b.lo);
  if (a.hi < 0 && a.lo > -kInf && bounded(b) && k != b.lo && k == std::floor(b.hi)) return kNan;
  return kMaybeNan;
}

// ---- ExactReference ----

namespace {
// The float ulp at |f| (subnormals: 2^-149), as a double.
inline double float_ulp(float f) {
  const int e = std::max<int>(static_cast<int>((std::bit_cast<uint32_t>(f) >> 23) & 0xff), 1);
  return std::bit_cast<double>(static_cast<uint64_t>(e + 1023 - 150) << 52);
}
// The correctly rounded float of the exact value in |v|, if |v| decides it; with |need_double|, also a
// double within 2^-17 float ulp of the exact value (else |d| is only inside the interval).
inline bool decide(Interval v, float& f, double& d, bool need_double) {
  if (is_nan(v)) {
    f = std::numeric_limits<float>::quiet_NaN();
    d = kNaN;
    return certain_nan(v);
  }
  f = static_cast<float>(v.lo);
  if (f != static_cast<float>(v.hi)) return false;
  if (f == 0 && !is_point(v)) {  // a zero's sign: a point's bits, else the sign of a nonzero value
    if (!nonzero(v) || (v.lo < 0 && v.hi > 0)) return false;
    f = v.lo >= 0 ? 0.0f : -0.0f;
  }
  if (std::isinf(f)) {  // beyond float: the double is only for reporting
    d = std::isfinite(v.lo) && std::isfinite(v.hi) ? 0.5 * v.lo + 0.5 * v.hi : f;
    return true;
  }
  if (need_double && !(v.hi - v.lo <= float_ulp(f) * 0x1p-16)) return false;
  d = is_point(v) ? v.lo : 0.5 * v.lo + 0.5 * v.hi;
  return true;
}

size_t arg_floats(const ir::Function& f) {
  size_t k = 0;
  for (const ir::Parameter& p : f.params) k += p.type.width;
  return k;
}
}  // namespace

bool ExactReference::decide_result(int width, const std::array<Interval, 4>& r, ExactResult& out, bool need_double) {
  out.width = width;
  for (int c = 0; c < width; ++c)
    if (!decide(r[c], out.value[c], out.value_double[c], need_double)) return false;
  out.fast = true;
  return true;
}

bool ExactReference::try_fast(uint32_t fn, std::span<const float> args, ExactResult& out) {
  const ir::Function& f = module_.at(fn);
  fast_args_.resize(f.params.size());
  size_t k = 0;
  for (size_t p = 0; p < f.params.size(); ++p)
    for (int c = 0; c < f.params[p].type.width; ++c, ++k) fast_args_[p].c[c] = {args[k], args[k]};
  fast_.ops().undecided = false;
  const ir::Value<Interval, Tri> r = fast_.run(fn, fast_args_);
  if (fast_.ops().undecided) return false;
  return decide_result(f.result_type.width, r.c, out, true);
}

void ExactReference::evaluate_range(uint32_t fn, const std::vector<std::vector<float>>& inputs, size_t begin,
                                    size_t end, std::vector<std::vector<float>>& out,
                                    std::vector<std::vector<double>>* out_double) {
  check_args(fn, inputs.size());
  const int w = module_.at(fn).result_type.width;
  for (const auto& s : inputs)
    if (s.size() < end) internal_check(false) << "exact reference: an input stream is shorter than " << end;
  for (int c = 0; c < w; ++c)
    if (out.size() != static_cast<size_t>(w) || out[c].size() < end || (out_double && (*out_double)[c].size() < end))
      internal_check(false) << "exact reference: an output stream is shorter than " << end;
  pending_.clear();
  run_midrad(fn, inputs, begin, end, out, out_double);
  if (pending_.empty()) return;
  // The endpoint tier over the samples left, gathered into streams of their own.
  pending_inputs_.resize(inputs.size());
  for (size_t s = 0; s < inputs.size(); ++s) {
    pending_inputs_[s].resize(pending_.size());
    for (size_t k = 0; k < pending_.size(); ++k) pending_inputs_[s][k] = inputs[s][pending_[k]];
  }
  std::vector<float> args(inputs.size());
  auto lift = [](DoubleIntervalOps& o, float x) {
    o.undecided = false;
    return Interval{x, x};
  };
  auto store = [&](size_t k, size_t lane, const auto& r) {
    const size_t i = pending_[k];
    ExactResult e;
    std::array<Interval, 4> comps{};
    for (int c = 0; c < w; ++c) comps[c] = r.c[c][lane];
    if (!fast_lanes_.ops().lane[lane].undecided && decide_result(w, comps, e, out_double != nullptr)) {
      ++fast_count_;
    } else {
      for (size_t s = 0; s < inputs.size(); ++s) args[s] = pending_inputs_[s][k];
      if (!out_double && run_double_double(fn, args, e)) {
        ++fast_count_, ++dd_count_;
      } else {
        ++mpfr_count_;
        e = run_mpfr(fn, args);
      }
    }
    for (int c = 0; c < w; ++c) out[c][i] = e.value[c];
    if (out_double)
      for (int c = 0; c < w; ++c) (*out_double)[c][i] = e.value_double[c];
  };
  ir::run_streams(fast_lanes_, fn, pending_inputs_, 0, pending_.size(), lift, store);
}

void ExactReference::run_midrad(uint32_t fn, const std::vector<std::vector<float>>& inputs, size_t begin, size_t end,
                                std::vector<std::vector<float>>& out, std::vector<std::vector<double>>* out_double) {
  const ir::Function& f = module_.at(fn);
  const int w = f.result_type.width;
  midrad_args_.resize(f.params.size());
  MidradLanes<kLanes>& ops = midrad_.ops();
  for (size_t base = begin; base < end; base += kLanes) {
    const size_t count = std::min(kLanes, end - base);
    ops.bad.fill(0);
    size_t stream = 0;
    for (size_t p = 0; p < f.params.size(); ++p)
      for (int c = 0; c < f.params[p].type.width; ++c, ++stream) {
        MidradLanes<kLanes>::T& v = midrad_args_[p].c[c];
        for (size_t l = 0; l < kLanes; ++l) {
          const float x = inputs[stream][l < count ? base + l : begin];
          v.m[l] = x, v.r[l] = 0;
          ops.flag(l, !std::isfinite(x));
        }
      }
    const auto& r = midrad_.run(fn, midrad_args_);
    for (size_t l = 0; l < count; ++l) {
      const size_t i = base + l;
      bool ok = ops.bad[l] == 0;
      std::array<float, 4> v{};
      std::array<double, 4> d{};
      for (int c = 0; c < w && ok; ++c) ok = round_midrad(r.c[c].m[l], r.c[c].r[l], v[c], d[c], out_double != nullptr);
      if (!ok) {
        pending_.push_back(i);
        continue;
      }
      ++fast_count_, ++midrad_count_;
      for (int c = 0; c < w; ++c) out[c][i] = v[c];
      if (out_double)
        for (int c = 0; c < w; ++c) (*out_double)[c][i] = d[c];
    }
  }
}

bool ExactReference::run_double_double(uint32_t fn, std::span<const float> args, ExactResult& out) {
  const ir::Function& f = module_.at(fn);
  dd_args_.resize(f.params.size());
  size_t k = 0;
  for (size_t p = 0; p < f.params.size(); ++p)
    for (int c = 0; c < f.params[p].type.width; ++c, ++k) {
      if (!std::isfinite(args[k])) return false;
      dd_args_[p].c[c] = {args[k], 0, 0};
    }
  DoubleDoubleOps& o = dd_.ops();
  o.bad = false;
  const ir::Value<DoubleDouble, double> r = dd_.run(fn, dd_args_);
  if (o.bad) return false;
  out.width = f.result_type.width;
  for (int c = 0; c < out.width; ++c) {
    if (!round_double_double(r.c[c], out.value[c])) return false;
    out.value_double[c] = r.c[c].hi + r.c[c].lo;
  }
  out.fast = true;
  return true;
}

ExactResult ExactReference::run_mpfr(uint32_t fn, std::span<const float> args) {
  const ir::Function& f = module_.at(fn);
  exact_args_.resize(f.params.size());
  size_t k = 0;
  for (size_t p = 0; p < f.params.size(); ++p)
    for (int c = 0; c < f.params[p].type.width; ++c, ++k) {
      Mpfr& x = exact_args_[p].c[c];
      if (x.empty()) x = Mpfr(precision_);
      mpfr_set_flt(x.get(), args[k], MPFR_RNDN);
    }
  ExactResult out;
  out.width = f.result_type.width;
  MpfrOps& o = exact_.ops();
  // Ziv: an exact run is final; otherwise double the precision until two runs round to the same floats.
  ir::Value<Mpfr, bool> r;
  for (mpfr_prec_t p = precision_;; p *= 2) {
    o.precision = p;
    o.inexact = false;
    r = exact_.run(fn, exact_args_);
    bool same = p != precision_;
    for (int c = 0; c < out.width; ++c) {
      const float v = mpfr_nan_p(r.c[c].get()) ? std::numeric_limits<float>::quiet_NaN() : round_to_float(r.c[c]);
      // Two zeros of either sign agree: a value that rounds to zero at both precisions is exactly zero or
      // below half the smallest subnormal, where its sign may take ever more bits to settle.
      same = same &&
             (std::bit_cast<uint32_t>(v) == std::bit_cast<uint32_t>(out.value[c]) || (v == 0 && out.value[c] == 0));
      out.value[c] = v;
    }
    if (!o.inexact || same || p >= precision_ * kMaxPrecisionFactor) break;
    if (p == precision_) ++retry_count_;
  }
  for (int c = 0; c < out.width; ++c) out.value_double[c] = mpfr_nan_p(r.c[c].get()) ? kNaN : round_to_double(r.c[c]);
  return out;
}

// (internal_check builds its message stream even when it passes: kept off the per-sample path.)
void ExactReference::check_args(uint32_t fn, size_t floats) const {
  const ir::Function& f = module_.at(fn);
  if (floats != arg_floats(f))
    internal_check(false) << f.name << ": " << floats << " argument floats, " << arg_floats(f) << " expected";
}

}  // namespace brdf::verify
