// verify/numbers/midpoint_radius.h — the exact reference's first tier: rigorous midpoint-radius arithmetic in
// double over N samples at once. A value is (m, r): the exact value lies in [m - r, m + r]. Every op is
// straight-line code over the lanes (no per-sample branches, so the compiler vectorizes the lane loops);
// whatever this tier cannot bound — a NaN or ±inf, a value outside [2^-900, 2^1000], a divisor or a
// square root whose interval reaches 0, an undecided comparison — marks the lane |bad|, and the lane falls
// back to the endpoint intervals (DoubleIntervalOps) and then MPFR. A lane that stays good gives the same
// correctly rounded float as the other tiers: its enclosure is rigorous, not merely likely.
//
// The error bounds, with u = 2^-53 and every bound computed in round-to-nearest and then scaled by
// kSlack = 1 + 2^-48 (which covers the handful of roundings inside each bound formula):
//   a ± b      TwoSum's exact rounding error, plus a.r + b.r (an exact sum stays a point, r = 0)
//   a · b      |a.m| b.r + |b.m| a.r + a.r b.r + u|c|, and no rounding term when both significands fit in
//              26 bits (a float times a float is exact in double)
//   a / b      (a.r + |c| b.r) / (|b.m| - b.r) + u|c|; exact when b.m is a power of two (or a.m is 0)
//   sqrt a     a.r / c + u c, needing a.m >= a.r; exact when c fits in 26 bits and c·c = a.m
//   exp, exp2  c (e^{a.r} - 1) + 4u c, with a.r <= 2^-20 (then e^{a.r} - 1 <= 1.000002 a.r); glibc's exp is
//              within 1 ulp, 2 ulps = 4u|c| are allowed, as the endpoint tier allows
//   log, log2  a.r / (a.m - a.r) (log2: / ln 2) + 4u|c|, needing a.m > a.r
//   pow        x^y = e^{y ln x}: with ρ = a.r / (a.m - a.r) >= |ln x - ln a.m| and L >= |ln a.m| from
//              a.m's exponent, Δ = |b.m| ρ + b.r (L + ρ) bounds the exponent's error; c Δ 1.000002 + 4u c
//              for Δ <= 2^-20; the exact cases of the endpoint tier (x^0, 1^y, x^1, x^2, +0^y) stay exact
// Comparisons decide when |b.m - a.m| exceeds a.r + b.r plus the subtraction's rounding (or both are the
// same point); min, max and clamp follow the C++ target (min(a, b) = b < a ? b : a).
#pragma once
#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>

namespace brdf::verify {

template <size_t N>
struct MidradLanes {
  struct T {
    std::array<double, N> m, r;
  };
  // Lane booleans and flags are doubles too, so that every lane loop is of one width and vectorizes
  // (with -fno-trapping-math, see verify/CMakeLists.txt; the results do not depend on it).
  static constexpr double kFalse = 0, kTrue = 1, kUnknown = 2;
  using B = std::array<double, N>;
  static constexpr size_t kLanes = N;

  std::array<double, N> bad{};  // per lane, nonzero: this tier cannot decide the sample

  static constexpr double kU = 0x1p-53;
  static constexpr double kSlack = 1 + 0x1p-48;
  static constexpr double kTiny = 0x1p-900, kHuge = 0x1p1000;
  static constexpr double kMaxExponentError = 0x1p-20;
  static constexpr double kExpSlope = 1.000002;    // (e^r - 1) / r for r <= 2^-20, rounded up
  static constexpr double kExp2Slope = 0.6931486;  // ln 2 · 1.000002, rounded up
  static constexpr double kInvLn2 = 1.4426951;     // 1 / ln 2, rounded up

  // Whether x's significand fits in |bits| bits, in double arithmetic: Veltkamp's split rounds x to that
  // many bits (x itself when it fits). Beyond 2^(1023 - 53 + bits) the split overflows and says no.
  template <int Bits>
  static bool fits(double x) {
    constexpr double c = static_cast<double>((uint64_t{1} << (53 - Bits)) + 1);
    const double p = x * c, hi = p - (p - x);
    return hi == x;
  }
  static bool short_significand(double x) { return fits<26>(x); }  // a product of two such is exact
  static bool power_of_two(double x) { return fits<1>(x); }        // (or zero)
  // A bound on what this tier may carry: finite and inside [kTiny, kHuge] unless exactly zero.
  static bool out_of_range(double x) {
    const double a = std::fabs(x);
    return !(a <= kHuge) || (a != 0 && a < kTiny);
  }
  static bool radius_out_of_range(double r) { return !(r <= kHuge) || (r != 0 && r < kTiny); }
  // Whether every value of (m, r) has the sign of m (an exact point: its bits).
  static bool sign_known(double m, double r) { return r == 0 || std::fabs(m) > r; }
  // bad[i] set where |cond| holds (a select, not an or of converted booleans: that vectorizes).
  void flag(size_t i, bool cond) { bad[i] = cond ? 1.0 : bad[i]; }

  T constant(float v) {
    T o;
    o.m.fill(v);
    o.r.fill(0);
    return o;
  }
  B bool_constant(bool v) {
    B o;
    o.fill(v ? kTrue : kFalse);
    return o;
  }

  T neg(const T& a) {
    T o;
    for (size_t i = 0; i < N; ++i) o.m[i] = -a.m[i], o.r[i] = a.r[i];
    return o;
  }
  T add(const T& a, const T& b) {
    T o;
    for (size_t i = 0; i < N; ++i) {
      const double s = a.m[i] + b.m[i], bb = s - a.m[i];
      const double err = (a.m[i] - (s - bb)) + (b.m[i] - bb);  // TwoSum: exact
      const double r = (a.r[i] + b.r[i] + std::fabs(err)) * kSlack;
      o.m[i] = s, o.r[i] = r;
      flag(i, out_of_range(s));
      flag(i, radius_out_of_range(r));
    }
    return o;
  }
  T sub(const T& a, const T& b) { return add(a, neg(b)); }
  T mul(const T& a, const T& b) {
    T o;
    for (size_t i = 0; i < N; ++i) {
      const double x = a.m[i], y = b.m[i], c = x * y;
      const double round = short_significand(x) && short_significand(y) ? 0.0 : kU * std::fabs(c);
      const double r = (std::fabs(x) * b.r[i] + std::fabs(y) * a.r[i] + a.r[i] * b.r[i] + round) * kSlack;
      o.m[i] = c, o.r[i] = r;
      flag(i, out_of_range(c));
      flag(i, radius_out_of_range(r));
      flag(i, c == 0 && x != 0 && y != 0);
      // An exact zero product takes its sign from both operands: unknown if either may have either sign
      // (0 · x for x in [-r, r] is -0 or +0).
      flag(i, c == 0 && r == 0 && !(sign_known(x, a.r[i]) && sign_known(y, b.r[i])));
    }
    return o;
  }
  T div(const T& a, const T& b) {
    T o;
    for (size_t i = 0; i < N; ++i) {
      const double x = a.m[i], y = b.m[i], c = x / y, g = std::fabs(y) - b.r[i];
      const double round = power_of_two(y) || x == 0 ? 0.0 : kU * std::fabs(c);
      const double spread = a.r[i] + std::fabs(c) * b.r[i], q = spread / g;  // (g <= 0: a bad lane)
      const double r = ((spread == 0 ? 0.0 : q) + round) * kSlack;
      o.m[i] = c, o.r[i] = r;
      flag(i, !(g > 0));
      flag(i, out_of_range(c) || out_of_range(y));
      flag(i, radius_out_of_range(r));
      flag(i, c == 0 && x != 0);
    }
    return o;
  }
  T sqrt(const T& a) {
    T o;
    for (size_t i = 0; i < N; ++i) {
      const double x = a.m[i], c = std::sqrt(x), q = a.r[i] / c;
      const double round = short_significand(c) && c * c == x ? 0.0 : kU * c;
      const double r = ((a.r[i] == 0 ? 0.0 : q) + round) * kSlack;
      o.m[i] = c, o.r[i] = r;
      flag(i, !(x > a.r[i] || (a.r[i] == 0 && x >= 0)));
      flag(i, out_of_range(x));
      flag(i, radius_out_of_range(r));
    }
    return o;
  }
  T rcp(const T& a) { return div(constant(1.0f), a); }
  T rsqrt(const T& a) { return div(constant(1.0f), sqrt(a)); }
  T abs(const T& a) {
    T o;
    for (size_t i = 0; i < N; ++i) {
      o.m[i] = std::fabs(a.m[i]), o.r[i] = a.r[i];
      flag(i, !(std::fabs(a.m[i]) >= a.r[i]));  // the interval must not straddle 0
    }
    return o;
  }

  // e^x (base 2: 2^x) with its exact points: e^0 = 1, 2^k for an integer k.
  template <bool Base2>
  T exp_lanes(const T& a) {
    T o;
    for (size_t i = 0; i < N; ++i) {
      const double x = a.m[i];
      const bool exact = a.r[i] == 0 && (Base2 ? x == std::nearbyint(x) && std::fabs(x) <= 1000 : x == 0);
      const double c = exact ? std::ldexp(1.0, static_cast<int>(x)) : Base2 ? std::exp2(x) : std::exp(x);
      const double r = exact ? 0.0 : (c * a.r[i] * (Base2 ? kExp2Slope : kExpSlope) + 4 * kU * c) * kSlack;
      o.m[i] = c, o.r[i] = r;
      flag(i, !(a.r[i] <= kMaxExponentError) || out_of_range(c) || c == 0 || radius_out_of_range(r));
    }
    return o;
  }
  T exp(const T& a) { return exp_lanes<false>(a); }
  T exp2(const T& a) { return exp_lanes<true>(a); }
  // ln x (base 2: log2 x) with its exact points: ln 1 = 0, log2 2^k = k.
  template <bool Base2>
  T log_lanes(const T& a) {
    T o;
    for (size_t i = 0; i < N; ++i) {
      const double x = a.m[i];
      const bool exact = a.r[i] == 0 && (Base2 ? power_of_two(x) : x == 1);
      const int e = static_cast<int>((std::bit_cast<uint64_t>(x) >> 52) & 0x7ff) - 1023;  // x = 2^e when exact
      const double c = exact ? (Base2 ? e : 0.0) : Base2 ? std::log2(x) : std::log(x);
      const double spread = a.r[i] == 0 ? 0.0 : a.r[i] / (x - a.r[i]) * (Base2 ? kInvLn2 : 1.0);
      const double r = exact ? 0.0 : (spread + 4 * kU * std::fabs(c)) * kSlack;
      o.m[i] = c, o.r[i] = r;
      flag(i, !(x > a.r[i]) || !(x >= kTiny && x <= kHuge) || radius_out_of_range(r));
    }
    return o;
  }
  T log(const T& a) { return log_lanes<false>(a); }
  T log2(const T& a) { return log_lanes<true>(a); }

  T pow(const T& a, const T& b) {
    // The exact cases first, as whole-group ops (a lane takes them only where they apply).
    const std::array<double, N> before = bad;
    const T square = mul(a, a);
    T o;
    for (size_t i = 0; i < N; ++i) {
      const double x = a.m[i], y = b.m[i], ar = a.r[i], br = b.r[i];
      const bool one = (br == 0 && y == 0) || (ar == 0 && x == 1);
      const bool zero = ar == 0 && std::bit_cast<uint64_t>(x) == 0 && y > br;  // +0 to a positive power
      const bool ident = br == 0 && y == 1, sq = br == 0 && y == 2;
      const bool exact = one || zero || ident || sq;
      const double c = one ? 1.0 : zero ? 0.0 : ident ? x : sq ? square.m[i] : std::pow(x, y);
      const double rho = ar == 0 ? 0.0 : ar / (x - ar);
      const int e = static_cast<int>((std::bit_cast<uint64_t>(x) >> 52) & 0x7ff) - 1022;  // x = f·2^e, f in [0.5, 1)
      const double lnx = (std::fabs(static_cast<double>(e)) + 1) * 0.6931472;             // >= |ln x|
      const double delta = (std::fabs(y) * rho + br * (lnx + rho)) * kSlack;
      const double r = one || zero ? 0.0
                       : ident     ? ar
                       : sq        ? square.r[i]
                                   : (c * delta * kExpSlope + 4 * kU * c) * kSlack;
      o.m[i] = c, o.r[i] = r;
      const bool general_bad =
          !(x > ar) || out_of_range(x) || !(delta <= kMaxExponentError) || out_of_range(c) || c == 0;
      bad[i] = sq ? bad[i] : before[i];  // the square's flags count only where it was taken
      flag(i, (!exact && general_bad) || radius_out_of_range(r));
    }
    return o;
  }

  // b - a against the radii: kTrue when b > a for certain, kFalse when b < a, kUnknown otherwise; |equal|
  // receives whether a and b are the same point.
  static double order(double am, double ar, double bm, double br, bool& equal) {
    const double d = bm - am, slack = (ar + br + kU * std::fabs(d)) * kSlack;
    equal = d == 0 && slack == 0;
    return d > slack ? kTrue : d < -slack ? kFalse : kUnknown;
  }
  // Per lane, |decide(order, equal)| (see order()).
  template <class F>
  static B compare(const T& a, const T& b, F decide) {
    B o;
    for (size_t i = 0; i < N; ++i) {
      bool equal;
      const double k = order(a.m[i], a.r[i], b.m[i], b.r[i], equal);
      o[i] = decide(k, equal);
    }
    return o;
  }
  B lt(const T& a, const T& b) {
    return compare(a, b, [](double k, bool equal) { return equal ? kFalse : k; });
  }
  B le(const T& a, const T& b) {
    return compare(a, b, [](double k, bool equal) { return equal ? kTrue : k; });
  }
  B eq(const T& a, const T& b) {
    return compare(a, b, [](double k, bool equal) { return equal ? kTrue : k == kUnknown ? kUnknown : kFalse; });
  }
  B ne(const T& a, const T& b) {
    B o = eq(a, b);
    for (size_t i = 0; i < N; ++i) o[i] = o[i] == kUnknown ? kUnknown : o[i] == kTrue ? kFalse : kTrue;
    return o;
  }
  T select(const B& c, const T& a, const T& b) {
    T o;
    for (size_t i = 0; i < N; ++i) {
      const double am = a.m[i], ar = a.r[i], bm = b.m[i], br = b.r[i], k = c[i];
      o.m[i] = k == kFalse ? bm : am;
      o.r[i] = k == kFalse ? br : ar;
      flag(i, k == kUnknown);
    }
    return o;
  }
  T min(const T& a, const T& b) { return select(lt(b, a), b, a); }
  T max(const T& a, const T& b) { return select(lt(a, b), b, a); }
  T clamp(const T& x, const T& lo, const T& hi) { return min(max(x, lo), hi); }
  T saturate(const T& x) { return clamp(x, constant(0.0f), constant(1.0f)); }
  T lerp(const T& a, const T& b, const T& t) { return add(a, mul(sub(b, a), t)); }
};

// The correctly rounded float |f| of an exact value known to lie in [lo, hi] (doubles), if that decides
// it: both ends round to the same float, and a zero's sign is known. Shared by the tiers' verdicts.
inline bool round_between(double lo, double hi, float& f) {
  f = static_cast<float>(lo);
  if (f != static_cast<float>(hi)) return false;
  if (f == 0) {
    if (!(lo > 0 || hi < 0)) return false;
    f = lo > 0 ? 0.0f : -0.0f;
  }
  return true;
}

// The correctly rounded float |f| of the exact value of a good lane's (m, r), if the enclosure decides it:
// the doubles just outside the rounded ends of [m - r, m + r] round to the same float, and a zero's sign
// is known. |d| = m, within 2^-17 ulp of |f| when |need_double| (else it may be refused as too wide).
inline bool round_midrad(double m, double r, float& f, double& d, bool need_double) {
  d = m;
  if (r == 0) {  // the exact value itself: rounding it once is correct rounding
    f = static_cast<float>(m);
    return true;
  }
  // One double outward (bit steps; the values here are finite and inside the tier's range).
  const auto step = [](double x, int dir) {
    if (x == 0) return dir * std::numeric_limits<double>::denorm_min();
    const uint64_t b = std::bit_cast<uint64_t>(x);
    return std::bit_cast<double>((x > 0) == (dir > 0) ? b + 1 : b - 1);
  };
  if (!round_between(step(m - r, -1), step(m + r, 1), f)) return false;
  if (std::isinf(f) || !need_double) return true;
  const int e = std::max(std::ilogb(f), -126);  // the float ulp at |f|: 2^(e - 23), subnormals 2^-149
  return r <= std::ldexp(1.0, e - 23 - 17);
}

}  // namespace brdf::verify
