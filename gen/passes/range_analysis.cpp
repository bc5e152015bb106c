// gen/passes/range_analysis.cpp — the range ops (outward-rounded interval arithmetic with NaN and zero flags)
// and the per-node walk of a function, calls analysed through ir::Evaluator<RangeOps>.
#include "gen/passes/range_analysis.h"

#include <fmt/format.h>
#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <limits>

#include "gen/ir/float_bounds.h"
#include "gen/ir/float_semantics.h"

namespace brdf::passes {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kMinNormal = std::numeric_limits<float>::min();

bool contains_zero(const ValueRange& r) { return r.lo <= 0 && 0 <= r.hi; }
// May a value of |r| carry a minus sign (a negative number or -0), or a plus sign.
bool neg_signed(const ValueRange& r) { return r.has_values() && (r.lo < 0 || r.neg_zero); }
bool pos_signed(const ValueRange& r) { return r.has_values() && (r.hi > 0 || r.pos_zero); }

// [lo, hi] (exact or correctly rounded in double) rounded outward to floats, with the zeros |nz|, |pz| that
// the op can give where 0 lies inside; a bound of a magnitude below the smallest normal also reaches 0, and
// a range with values either side of 0 may hold either zero (a GPU may flush denormals).
ValueRange finish(double lo, double hi, bool nan, bool nz, bool pz) {
  ValueRange r;
  r.nan = nan;
  if (!(lo <= hi)) return r;
  r.lo = float_below(lo), r.hi = float_above(hi);
  if (r.lo > 0 && r.lo < kMinNormal) r.lo = 0, pz = true;
  if (r.hi < 0 && r.hi > -kMinNormal) r.hi = 0, nz = true;
  // A range across 0 holds denormals of either sign that a GPU may flush to a zero of that sign.
  if (r.lo < 0 && r.hi >= 0) nz = true;
  if (r.hi > 0 && r.lo <= 0) pz = true;
  r.neg_zero = nz && contains_zero(r);
  r.pos_zero = pz && contains_zero(r);
  return r;
}

// |r| widened by |rel| of each bound's magnitude and by |abs_margin|, its sign kept (a GPU result of an op
// not correctly rounded there).
ValueRange widen(ValueRange r, double rel, double abs_margin = 0) {
  if (!r.has_values()) return r;
  auto out = [&](double b, double dir) {
    if (std::isinf(b)) return b;
    const double w = b + dir * (std::abs(b) * rel + abs_margin);
    return (b > 0 && w < 0) || (b < 0 && w > 0) ? 0.0 : w;
  };
  return finish(out(r.lo, -1), out(r.hi, 1), r.nan, r.neg_zero || (r.lo < 0 && abs_margin > 0), r.pos_zero);
}

// The operands' single floats, when every one is a single float.
template <class... R>
bool points(float* out, const R&... r) {
  std::array<std::optional<float>, sizeof...(R)> s{r.single()...};
  for (size_t i = 0; i < s.size(); ++i) {
    if (!s[i]) return false;
    out[i] = *s[i];
  }
  return true;
}

// min/max over corner candidates, skipping NaN ones (reported through |nan|).
struct Corners {
  double lo = kInf, hi = -kInf;
  bool nan = false;
  void add(double v) {
    if (std::isnan(v)) {
      nan = true;
      return;
    }
    lo = std::min(lo, v), hi = std::max(hi, v);
  }
};

// The sign-of-zero flags of a product or quotient: the sign is the operands' signs' xor.
std::pair<bool, bool> product_zeros(const ValueRange& a, const ValueRange& b) {
  const bool nz = (neg_signed(a) && pos_signed(b)) || (pos_signed(a) && neg_signed(b));
  const bool pz = (pos_signed(a) && pos_signed(b)) || (neg_signed(a) && neg_signed(b));
  return {nz, pz};
}

// max(a, b) = a < b ? b : a, its C++ form; |pick_b| is a < b. With a NaN operand a GPU may give either.
ValueRange max_like(const ValueRange& a, const ValueRange& b, const BoolRange& pick_b, bool is_max) {
  if (a.nan || b.nan) return a.join(b);
  if (!pick_b.can_true || !pick_b.can_false) {
    ValueRange r = pick_b.can_true ? b : a;
    const ValueRange& other = pick_b.can_true ? a : b;
    // Where the two are equal in value but not in bits (-0 and +0) a GPU may give the other one.
    if (contains_zero(r) && contains_zero(other)) r.neg_zero |= other.neg_zero, r.pos_zero |= other.pos_zero;
    return r;
  }
  ValueRange r = a.join(b);
  if (is_max)
    r.lo = std::max(a.lo, b.lo);
  else
    r.hi = std::min(a.hi, b.hi);
  r.neg_zero &= contains_zero(r), r.pos_zero &= contains_zero(r);
  return r;
}

}  // namespace

ValueRange ValueRange::of(float lo, float hi) { return finish(lo, hi, false, true, true); }

ValueRange ValueRange::point(float v) {
  ValueRange r;
  if (std::isnan(v)) {
    r.nan = true;
    return r;
  }
  r.lo = r.hi = v;
  r.neg_zero = v == 0 && std::signbit(v);
  r.pos_zero = v == 0 && !std::signbit(v);
  return r;
}

ValueRange ValueRange::anything() { return {-kInf, kInf, true, true, true}; }

std::optional<float> ValueRange::single() const {
  if (nan || lo != hi) return std::nullopt;
  if (lo != 0) return static_cast<float>(lo);
  if (neg_zero == pos_zero) return std::nullopt;
  return neg_zero ? -0.0f : 0.0f;
}

ValueRange ValueRange::join(const ValueRange& o) const {
  ValueRange r{std::min(lo, o.lo), std::max(hi, o.hi), nan || o.nan, neg_zero || o.neg_zero, pos_zero || o.pos_zero};
  // A zero inside the join that neither side holds as a value is not a value of the join.
  if (contains_zero(r) && !contains_zero(*this) && !contains_zero(o)) r.neg_zero = r.pos_zero = false;
  return r;
}

std::string ValueRange::to_string() const {
  auto bound = [&](double b, bool is_lo) {
    if (b == 0) return std::string((is_lo ? neg_zero : !pos_zero) ? "-0" : "0");
    return fmt::format("{}", static_cast<float>(b));
  };
  std::string s = has_values() ? fmt::format("[{}, {}]", bound(lo, true), bound(hi, false)) : "[]";
  return nan ? s + "+NaN" : s;
}

ValueRange RangeOps::neg(const T& a) {
  ValueRange r{-a.hi, -a.lo, a.nan, a.pos_zero, a.neg_zero};
  if (!a.has_values()) r.lo = kInf, r.hi = -kInf;
  return r;
}

ValueRange RangeOps::add(const T& a, const T& b) {
  if (float p[2]; points(p, a, b)) return T::point(p[0] + p[1]);
  if (!a.has_values() || !b.has_values()) return finish(1, 0, true, false, false);
  const double lo = a.lo + b.lo, hi = a.hi + b.hi;  // inf - inf: NaN
  const bool nan = a.nan || b.nan || std::isnan(lo) || std::isnan(hi) || (a.hi == kInf && b.lo == -kInf) ||
                   (a.lo == -kInf && b.hi == kInf);
  // x + y is -0 only for -0 + -0 (round to nearest); an exact cancellation gives +0.
  return finish(std::isnan(lo) ? -kInf : lo, std::isnan(hi) ? kInf : hi, nan, a.neg_zero && b.neg_zero, true);
}

ValueRange RangeOps::sub(const T& a, const T& b) {
  if (float p[2]; points(p, a, b)) return T::point(p[0] - p[1]);
  return add(a, neg(b));
}

ValueRange RangeOps::mul(const T& a, const T& b) {
  if (float p[2]; points(p, a, b)) return T::point(p[0] * p[1]);
  if (!a.has_values() || !b.has_values()) return finish(1, 0, true, false, false);
  Corners c;
  for (double x : {a.lo, a.hi})
    for (double y : {b.lo, b.hi}) c.add(x * y);
  const auto [nz, pz] = product_zeros(a, b);
  return finish(c.lo, c.hi, a.nan || b.nan || c.nan, nz, pz);
}

ValueRange RangeOps::div(const T& a, const T& b) {
  if (!a.has_values() || !b.has_values()) return finish(1, 0, true, false, false);
  const bool nan = a.nan || b.nan;
  if (contains_zero(b)) {  // x / ±0 is ±inf, 0 / 0 NaN
    const bool inf_a = std::isinf(a.lo) || std::isinf(a.hi), inf_b = std::isinf(b.lo) || std::isinf(b.hi);
    return finish(-kInf, kInf, nan || contains_zero(a) || (inf_a && inf_b), true, true);
  }
  Corners c;
  for (double x : {a.lo, a.hi})
    for (double y : {b.lo, b.hi}) c.add(x / y);
  const auto [nz, pz] = product_zeros(a, b);
  return widen(finish(c.lo, c.hi, nan || c.nan, nz, pz), kGpuMargin);
}

BoolRange RangeOps::lt(const T& a, const T& b) {
  const bool vals = a.has_values() && b.has_values();
  return {a.nan || b.nan || (vals && a.hi >= b.lo), vals && a.lo < b.hi};
}
BoolRange RangeOps::le(const T& a, const T& b) {
  const bool vals = a.has_values() && b.has_values();
  return {a.nan || b.nan || (vals && a.hi > b.lo), vals && a.lo <= b.hi};
}
BoolRange RangeOps::eq(const T& a, const T& b) {
  const bool vals = a.has_values() && b.has_values();
  const bool one_value = vals && a.lo == a.hi && b.lo == b.hi && a.lo == b.lo;
  return {a.nan || b.nan || (vals && !one_value), vals && a.lo <= b.hi && b.lo <= a.hi};
}
BoolRange RangeOps::ne(const T& a, const T& b) {
  const BoolRange e = eq(a, b);
  return {e.can_true, e.can_false};
}

ValueRange RangeOps::select(const B& c, const T& a, const T& b) {
  if (c.can_true && !c.can_false) return a;
  if (c.can_false && !c.can_true) return b;
  return a.join(b);
}

ValueRange RangeOps::min(const T& a, const T& b) {
  if (float p[2]; points(p, a, b)) return T::point(brdf::min(p[0], p[1]));
  return max_like(a, b, lt(b, a), false);  // min(a, b) = b < a ? b : a
}
ValueRange RangeOps::max(const T& a, const T& b) {
  if (float p[2]; points(p, a, b)) return T::point(brdf::max(p[0], p[1]));
  return max_like(a, b, lt(a, b), true);
}
ValueRange RangeOps::clamp(const T& x, const T& lo, const T& hi) { return min(max(x, lo), hi); }
ValueRange RangeOps::saturate(const T& a) { return clamp(a, T::point(0), T::point(1)); }

ValueRange RangeOps::abs(const T& a) {
  if (!a.has_values()) return a;
  const double lo = contains_zero(a) ? 0 : std::min(std::abs(a.lo), std::abs(a.hi));
  return finish(lo, std::max(std::abs(a.lo), std::abs(a.hi)), a.nan, false, true);
}

ValueRange RangeOps::sqrt(const T& a) {
  const bool nan = a.nan || (a.has_values() && a.lo < 0);
  if (!a.has_values() || a.hi < 0) return finish(1, 0, nan, false, false);
  // sqrt(±0) = ±0: the result's zeros are the operand's.
  return widen(finish(std::sqrt(std::max(a.lo, 0.0)), std::sqrt(a.hi), nan, a.neg_zero, a.pos_zero), kGpuMargin);
}

ValueRange RangeOps::rsqrt(const T& a) {
  const bool nan = a.nan || (a.has_values() && a.lo < 0);
  if (!a.has_values() || a.hi < 0) return finish(1, 0, nan, false, false);
  // 1/sqrt(+0) = +inf, 1/sqrt(-0) = -inf; 1/sqrt(inf) = +0.
  const double hi = 1 / std::sqrt(std::max(a.lo, 0.0));
  const double lo = a.neg_zero ? -kInf : 1 / std::sqrt(a.hi);
  return widen(finish(lo, hi, nan, false, true), kGpuMargin);
}

ValueRange RangeOps::rcp(const T& a) { return div(T::point(1), a); }

ValueRange RangeOps::pow(const T& a, const T& b) {
  if (!a.has_values() || !b.has_values()) return finish(1, 0, true, false, false);
  // The GPU leaves pow undefined for a negative base and pow(0, 0) unspecified: anything.
  if (a.nan || b.nan || a.lo < 0 || (contains_zero(a) && contains_zero(b))) return T::anything();
  Corners c;
  for (double x : {a.lo, a.hi})
    for (double y : {b.lo, b.hi}) c.add(std::pow(x, y));
  if (a.neg_zero && b.lo < 0) c.add(-kInf);  // pow(-0, negative odd integer)
  return widen(finish(c.lo, c.hi, c.nan, a.neg_zero, true), kGpuMargin);
}

ValueRange RangeOps::exp(const T& a) {
  if (!a.has_values()) return a;
  return widen(finish(std::exp(a.lo), std::exp(a.hi), a.nan, false, true), kGpuMargin);
}
ValueRange RangeOps::exp2(const T& a) {
  if (!a.has_values()) return a;
  return widen(finish(std::exp2(a.lo), std::exp2(a.hi), a.nan, false, true), kGpuMargin);
}

namespace {
template <class F>
ValueRange log_like(const ValueRange& a, F f) {
  const bool nan = a.nan || (a.has_values() && a.lo < 0);
  if (!a.has_values() || a.hi < 0) return finish(1, 0, nan, false, false);
  return widen(finish(f(std::max(a.lo, 0.0)), f(a.hi), nan, false, true), kGpuMargin, 1.0 / (1 << 18));
}
}  // namespace

ValueRange RangeOps::log(const T& a) {
  return log_like(a, [](double x) { return std::log(x); });
}
ValueRange RangeOps::log2(const T& a) {
  return log_like(a, [](double x) { return std::log2(x); });
}

ValueRange RangeOps::lerp(const T& a, const T& b, const T& t) { return add(a, mul(sub(b, a), t)); }

ValueRange RangeOps::normalize_component(const T& x, const T& dot) {
  ValueRange r = mul(x, rsqrt(dot));
  if (!r.has_values()) return r;
  // |x| <= sqrt(dot(v, v)) in exact arithmetic: the component lies in [-1, 1] up to rounding.
  const ValueRange unit = widen(T::of(-1, 1), kGpuMargin);
  r.lo = std::max(r.lo, unit.lo), r.hi = std::min(r.hi, unit.hi);
  return r;
}

std::vector<RangeValue> analyse_ranges(const ir::Module& m, uint32_t fn, std::span<const ValueRange> params) {
  const ir::Function& f = m.at(fn);
  std::vector<RangeValue> per_param(f.params.size());
  size_t k = 0;
  for (size_t i = 0; i < f.params.size(); ++i)
    for (int c = 0; c < f.params[i].type.width; ++c) {
      internal_check(k < params.size()) << f.name << ": " << params.size() << " parameter component ranges, too few";
      per_param[i].c[c] = params[k++];
    }
  internal_check(k == params.size()) << f.name << ": " << params.size() << " parameter component ranges, " << k
                                     << " expected";
  ir::Evaluator<RangeOps> walk(m);
  return walk.run_every_node(fn, per_param);
}

}  // namespace brdf::passes
