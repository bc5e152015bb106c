// verify/numbers/double_double.h — the exact reference's third tier: double-double values with a radius, for the
// samples that both double tiers leave undecided. Nearly all of those are bit-pattern inputs where
// 1 − x with a tiny x is not a double (1 − 2^-110 rounds to 1, so 1 − Pow5(1 − x) becomes 0): in
// double-double it is exact, and MPFR is left with far fewer samples.
//
// A value is (hi, lo, r): the exact value lies in [hi + lo − r, hi + lo + r], with |lo| <= ulp(hi)/2.
// + − × ÷ and sqrt use the double-double algorithms of Joldes, Muller and Popescu (2017), whose relative
// errors are below 32 u² (u = 2^-53). ÷ and sqrt add kRelative·|result| = 2^-98·|result| (eight times that
// and more) to the radius propagated as in the midpoint-radius tier; + and × add a bound of their own
// rounding errors instead (TwoSum's exact errors; the dropped lo·lo and u of each rounded intermediate),
// which is far smaller where the lo parts are (1 − 2^-193 is exact, 1 + (−2^-138 + 2^-254) off by 2^-191). exp, log and
// pow are only as accurate as double (glibc within 1 ulp; 2 ulps allowed), which is enough once their arguments are
// exact: log of (hi, lo) is log(hi) + log1p(lo/hi), so log(1 − 2^-110) is not 0. A result of + − × ÷ or sqrt
// below 2^-800 in magnitude becomes (0, 0, 2^-800 + its radius): an enclosure of it, not of its sign, so it
// decides only where it is negligible (Gotanda's 39·a2·a2 + 1 at a bit-pattern roughness of 2^-120;
// before, such samples all went to MPFR). Whatever this tier cannot bound (NaN, inf, magnitudes above
// 2^900, a divisor or root that may be 0, the log or the sign of such an enclosure, an undecided
// comparison, a negative base) sets |bad| and goes on to MPFR. Exact zeros keep the IEEE sign of the
// operation.
#pragma once
#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>

#include "verify/numbers/midpoint_radius.h"

namespace brdf::verify {

struct DoubleDouble {
  double hi = 0, lo = 0, r = 0;
};

struct DoubleDoubleOps {
  using T = DoubleDouble;
  using B = double;
  static constexpr double kFalse = 0, kTrue = 1, kUnknown = 2;
  bool bad = false;

  static constexpr double kU = 0x1p-53;
  static constexpr double kRelative = 0x1p-98;  // one double-double op's rounding, relative
  static constexpr double kSlack = 1 + 0x1p-48;
  // Inside this range every error term above (down to |hi|·2^-159) stays normal and no product overflows.
  static constexpr double kTiny = 0x1p-800, kHuge = 0x1p900;
  static constexpr double kMaxExponentError = 0x1p-20;
  static constexpr double kExpSlope = 1.000002;  // (e^r - 1) / r for r <= 2^-20, rounded up
  static constexpr double kInvLn2 = 1.4426951;   // 1 / ln 2, rounded up
  static constexpr double kLn2 = 0.6931472;      // ln 2, rounded up

  // Error-free transformations (round to nearest, no contraction: see the top-level CMakeLists.txt).
  static void two_sum(double a, double b, double& s, double& e) {
    s = a + b;
    const double bb = s - a;
    e = (a - (s - bb)) + (b - bb);
  }
  static void fast_two_sum(double a, double b, double& s, double& e) {  // |a| >= |b| or a == 0
    s = a + b;
    e = b - (s - a);
  }
  static void two_prod(double a, double b, double& p, double& e) {
    p = a * b;
    e = std::fma(a, b, -p);
  }

  static bool exact_zero(const T& a) { return a.hi == 0 && a.lo == 0 && a.r == 0; }
  void check(const T& v) {
    const double m = std::fabs(v.hi);
    if (!(m <= kHuge) || (m != 0 && m < kTiny) || !(v.r <= kHuge) || (v.r != 0 && v.r < kTiny * 0x1p-106) ||
        v.lo != v.lo)
      bad = true;
  }
  // |result| with its rounding bound and the propagated radius |spread| added; below kTiny, 0 with a radius
  // that holds it (|hi + lo| < kTiny·(1 + 2^-52); kSlack covers the sum's rounding), so that no error term
  // below needs to stay normal. A radius that underflowed on the way is caught by check().
  T finish(double hi, double lo, double spread, bool exact) {
    T v{hi, lo, ((exact ? 0.0 : kRelative * std::fabs(hi)) + spread) * kSlack};
    if (hi != 0 && std::fabs(hi) < kTiny) v = {0, 0, (kTiny + v.r) * kSlack};
    check(v);
    return v;
  }

  T constant(float v) const { return {v, 0, 0}; }
  static double bool_constant(bool v) { return v ? kTrue : kFalse; }

  static T neg(const T& a) { return {-a.hi, -a.lo, a.r}; }
  // JMP's accurate sum with TwoSum in place of its two Fast2Sums (the same values where those are exact,
  // as JMP's conditions make them). Every step but the two plain additions is then error-free, so the
  // result's error is exactly e1 + e2, their rounding errors: its bound is |e1| + |e2|, not 2^-98·|sum|
  // (1 + (−2^-138 + 2^-254) is off by 2^-307, not 2^-98, and 1 − that is not lost).
  T add(const T& x, const T& y) {
    double sh, sl, th, tl, s1, e1, vh, vl, s2, e2, zh, zl;
    two_sum(x.hi, y.hi, sh, sl);
    two_sum(x.lo, y.lo, th, tl);
    two_sum(sl, th, s1, e1);
    two_sum(sh, s1, vh, vl);
    two_sum(tl, vl, s2, e2);
    two_sum(vh, s2, zh, zl);
    if (zh == 0 && zl == 0) zh = x.hi + y.hi, zl = 0;  // an exact zero: IEEE's sign (x − x = +0)
    if (!std::isfinite(zh)) bad = true;
    double err = std::fabs(e1) + std::fabs(e2);
    if (err != 0 && err < kTiny * 0x1p-106) err = kTiny * 0x1p-106;  // a radius check() accepts, and larger
    return finish(zh, zl, x.r + y.r + err, true);
  }
  T sub(const T& a, const T& b) { return add(a, neg(b)); }
  // JMP's DWTimesDW1 with TwoSum for its Fast2Sum. Its error, bounded a posteriori: the dropped
  // x.lo·y.lo, and the roundings of x.hi·y.lo, x.lo·y.hi, their sum and cl1 + that sum (each at most u of
  // its result, plus 2^-1074 where a result is subnormal); (1, −2^-124)² is off by 2^-248, not 2^-98.
  T mul(const T& x, const T& y) {
    double ch, cl1, zh, zl;
    two_prod(x.hi, y.hi, ch, cl1);
    const double p1 = x.hi * y.lo, p2 = x.lo * y.hi, s = p1 + p2, cl3 = cl1 + s;
    two_sum(ch, cl3, zh, zl);
    if (zh == 0) zh = ch, zl = 0;  // a zero operand: IEEE's sign
    const double ax = std::fabs(x.hi) * (1 + 0x1p-50), ay = std::fabs(y.hi) * (1 + 0x1p-50);
    double err = 0;
    if (x.lo != 0 || y.lo != 0) {  // (two doubles: TwoProd's (ch, cl1) is their exact product)
      err = std::fabs(x.lo) * std::fabs(y.lo) * (1 + 4 * kU) +
            kU * (std::fabs(p1) + std::fabs(p2) + std::fabs(s) + std::fabs(cl3)) + 0x1p-1070;
      err = std::max(err, kTiny * 0x1p-106);  // a radius check() accepts, and larger
    }
    // A product below kTiny (TwoProd's error may be inexact there): 0 with a radius of twice that, which
    // holds |ch| and every rounding of it and of the radius terms.
    if (ch != 0 && std::fabs(ch) < kTiny) return finish(0, 0, 2 * kTiny + ax * y.r + ay * x.r + x.r * y.r, true);
    const T out = finish(zh, zl, ax * y.r + ay * x.r + x.r * y.r + err, true);
    // An exact zero product takes its sign from both operands: unknown if either may have either sign.
    if (out.hi == 0 && out.r == 0 && !(sign_known(x) && sign_known(y))) bad = true;
    return out;
  }
  T div(const T& x, const T& y) {
    const double g = std::fabs(y.hi) * (1 - 0x1p-50) - y.r;  // below |y| everywhere in its interval
    if (!(g > 0) || std::fabs(y.hi) < kTiny) {
      bad = true;
      return {0, 0, 0};
    }
    const double q1 = x.hi / y.hi;
    double ph, pl, zh, zl;
    two_prod(q1, y.hi, ph, pl);
    const double s = (((x.hi - ph) - pl) + x.lo) - q1 * y.lo;  // x − q1·y, to about u²|x|
    const double q2 = s / y.hi;
    fast_two_sum(q1, q2, zh, zl);
    if (zh == 0) zh = q1, zl = 0;  // 0/y: IEEE's sign
    const double spread = x.r + std::fabs(zh) * (1 + 0x1p-50) * y.r;
    return finish(zh, zl, spread == 0 ? 0.0 : spread / g,
                  exact_zero(x) || (x.r == 0 && s == 0 && pl == 0 && y.lo == 0));
  }
  T rcp(const T& a) { return div(constant(1.0f), a); }
  T sqrt(const T& x) {
    if (!positive(x) && !exact_zero(x)) {  // may be negative (or 0 with a radius): NaN possible
      bad = true;
      return {0, 0, 0};
    }
    if (exact_zero(x)) return x;  // sqrt(±0) = ±0
    const double s = std::sqrt(x.hi);
    double p, pe, zh, zl;
    two_prod(s, s, p, pe);
    const double d = ((x.hi - p) - pe) + x.lo;  // x − s², to about u²|x|
    const double t = d / (2 * s);
    fast_two_sum(s, t, zh, zl);
    return finish(zh, zl, x.r == 0 ? 0.0 : x.r / s, d == 0 && pe == 0);
  }
  T rsqrt(const T& a) { return div(constant(1.0f), sqrt(a)); }
  T abs(const T& a) {
    if (!(std::fabs(a.hi) > a.r) && !exact_zero(a)) bad = true;  // must not straddle 0
    return a.hi < 0 || (a.hi == 0 && std::signbit(a.hi)) ? neg(a) : a;
  }

  // log x as a double and its error bound, for x = (hi, lo) > 0 exactly: log(hi) + log1p(lo/hi).
  static void log_of(double hi, double lo, double& value, double& error) {
    const double a = std::log(hi), b = lo == 0 ? 0.0 : std::log1p(lo / hi);
    value = a + b;
    error = 4 * kU * (std::fabs(a) + 2 * std::fabs(b)) + kU * std::fabs(value);
  }
  static bool sign_known(const T& x) { return x.r == 0 || std::fabs(x.hi) * (1 - 0x1p-50) > x.r; }
  // Whether every value of |x|'s interval is positive (hi + lo >= hi·(1 − 2^-50)).
  static bool positive(const T& x) { return x.hi * (1 - 0x1p-50) > x.r; }
  T log_base(const T& x, bool base2) {
    if (!positive(x) || x.hi < kTiny) {
      bad = true;
      return {0, 0, 0};
    }
    double v, e;
    if (x.hi == 1 && x.lo == 0 && x.r == 0) {
      v = 0, e = 0;  // log 1 = 0 exactly
    } else {
      log_of(x.hi, x.lo, v, e);
      e += x.r == 0 ? 0.0 : x.r / (x.hi * (1 - 0x1p-50) - x.r);
    }
    if (base2) {  // v / ln 2: the constant is within 2^-54 relative, the product rounds once more
      v *= 1.4426950408889634;
      e = e * kInvLn2 + 2 * kU * std::fabs(v);
    }
    T out{v, 0, e * kSlack};
    check(out);
    return out;
  }
  T log(const T& x) { return log_base(x, false); }
  T log2(const T& x) { return log_base(x, true); }
  // e^z for z = (hi, lo) with error |zr|. Near 0 as 1 + expm1(z) in double-double, so that e^-tiny
  // keeps its distance from 1 (2^(-7·10^-20) is not 1): expm1(hi + lo) = expm1(hi) + e^hi (e^lo − 1).
  // Elsewhere e^hi (1 + lo) in double. libm's expm1 and exp within 2 ulps; e^lo − 1 = lo (1 + lo).
  T exp_of(double hi, double lo, double zr) {
    if (!(zr <= kMaxExponentError) || !(std::fabs(hi) <= 700)) {
      bad = true;
      return {0, 0, 0};
    }
    T out;
    if (std::fabs(hi) < 0.5) {
      const double em = std::expm1(hi), tail = lo * (1 + em), sum = em + tail;
      const double err = 4 * kU * std::fabs(em) + kU * (std::fabs(tail) + std::fabs(sum)) + 2 * lo * lo;
      double ch, cl;
      fast_two_sum(1.0, sum, ch, cl);
      out = {ch, cl, (err + (ch + std::fabs(cl)) * zr * kExpSlope) * kSlack};
    } else {
      const double c0 = std::exp(hi), c = c0 + c0 * lo;
      const double err = c * (4 * kU + 2 * kU + lo * lo) + c * zr * kExpSlope;
      out = {c, 0, err * kSlack};
    }
    check(out);
    return out;
  }
  T exp(const T& x) {
    if (x.hi == 0 && x.lo == 0 && x.r == 0) return {1, 0, 0};
    return exp_of(x.hi, x.lo, x.r);
  }
  T exp2(const T& x) {
    if (x.r == 0 && x.lo == 0 && x.hi == std::nearbyint(x.hi) && std::fabs(x.hi) <= 800)
      return {std::ldexp(1.0, static_cast<int>(x.hi)), 0, 0};
    // 2^x = e^(x ln 2): (hi, lo)·ln 2 in double-double, ln 2 itself to 2^-106.
    const T ln2{0.6931471805599453, 2.3190468138462996e-17, 0x1p-106};
    const T z = mul(x, ln2);
    return exp_of(z.hi, z.lo, z.r);
  }
  T pow(const T& x, const T& y) {
    if ((y.r == 0 && y.hi == 0 && y.lo == 0) || (x.r == 0 && x.hi == 1 && x.lo == 0)) return {1, 0, 0};
    if (y.r == 0 && y.lo == 0 && y.hi == 1) return x;
    if (y.r == 0 && y.lo == 0 && y.hi == 2) return mul(x, x);
    if (exact_zero(x) && !std::signbit(x.hi) && y.hi > y.r) return {0, 0, 0};  // +0 to a positive power
    if (!positive(x) || x.hi < kTiny) {
      bad = true;
      return {0, 0, 0};
    }
    double l, le;
    log_of(x.hi, x.lo, l, le);
    le += x.r == 0 ? 0.0 : x.r / (x.hi * (1 - 0x1p-50) - x.r);
    // z = y · ln x: value y.hi·l + y.lo·l, error |y|·le + |l|·y.r + le·y.r + rounding.
    const double zh = y.hi * l, zl = y.lo * l;
    const double ay = std::fabs(y.hi) * (1 + 0x1p-50);
    const double zr = (ay * le + (std::fabs(l) + le) * y.r + 2 * kU * std::fabs(zh)) * kSlack;
    return exp_of(zh, zl, zr);
  }

  // b − a against the radii (see MidradLanes::order).
  double order(const T& a, const T& b, bool& equal) {
    const T d = add(b, neg(a));
    const double slack = d.r, v = d.hi;
    equal = v == 0 && d.lo == 0 && slack == 0;
    return v > slack ? kTrue : v < -slack ? kFalse : kUnknown;
  }
  double lt(const T& a, const T& b) {
    bool equal;
    const double k = order(a, b, equal);
    return equal ? kFalse : k;
  }
  double le(const T& a, const T& b) {
    bool equal;
    const double k = order(a, b, equal);
    return equal ? kTrue : k;
  }
  double eq(const T& a, const T& b) {
    bool equal;
    const double k = order(a, b, equal);
    return equal ? kTrue : k == kUnknown ? kUnknown : kFalse;
  }
  double ne(const T& a, const T& b) {
    const double e = eq(a, b);
    return e == kUnknown ? kUnknown : e == kTrue ? kFalse : kTrue;
  }
  T select(double c, const T& a, const T& b) {
    if (c == kUnknown) bad = true;
    return c == kFalse ? b : a;
  }
  T min(const T& a, const T& b) { return select(lt(b, a), b, a); }
  T max(const T& a, const T& b) { return select(lt(a, b), b, a); }
  T clamp(const T& x, const T& lo, const T& hi) { return min(max(x, lo), hi); }
  T saturate(const T& x) { return clamp(x, constant(0.0f), constant(1.0f)); }
  T lerp(const T& a, const T& b, const T& t) { return add(a, mul(sub(b, a), t)); }
};

// The correctly rounded float of a good value's exact value, if its interval decides it (see
// round_midrad): the ends hi + lo ± r, each formed in double and pushed four doubles outward.
inline bool round_double_double(const DoubleDouble& v, float& f) {
  const auto step = [](double x, int dir, int times) {
    for (int i = 0; i < times; ++i) x = std::nextafter(x, dir * std::numeric_limits<double>::infinity());
    return x;
  };
  if (v.r == 0 && v.lo == 0) {
    f = static_cast<float>(v.hi);
    return true;
  }
  return round_between(step(v.hi + (v.lo - v.r), -1, 4), step(v.hi + (v.lo + v.r), 1, 4), f);
}

}  // namespace brdf::verify
