// verify/numbers/double_interval.cpp — DoubleIntervalOps: directed rounding without touching the rounding
// mode, and the libm-based transcendental ops widened to enclose the exact value.
#include "verify/numbers/double_interval.h"

#include <algorithm>
#include <bit>
#include <cfloat>
#include <cmath>
#include <limits>

#include "verify/numbers/ulp.h"

namespace brdf::verify {

// ---- Directed double rounding ----

using interval::certain_nan;
using interval::is_nan;
using interval::is_point;
using interval::nonzero;
using interval::same_bits;

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kDenorm = std::numeric_limits<double>::denorm_min();
constexpr Interval kNan{kNaN, kNaN};      // certainly NaN
constexpr Interval kMaybeNan{kNaN, 0.0};  // NaN or some value: left to MPFR
// Inside [kTiny, kHuge] the FMA residuals and TwoSum errors are exact (no underflow, no overflow).
constexpr double kTiny = 0x1p-900, kHuge = 0x1p1000;

// The result of an op with a NaN operand: certainly NaN when an operand certainly is.
inline Interval nan_of(Interval a, Interval b = {}) { return certain_nan(a) || certain_nan(b) ? kNan : kMaybeNan; }
// A result whose ends are NaN: both ends (a point computation) certainly, one end maybe.
inline Interval nan_result(Interval r) { return std::isnan(r.lo) && std::isnan(r.hi) ? kNan : kMaybeNan; }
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

}  // namespace brdf::verify
