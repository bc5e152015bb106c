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

namespace {
using namespace brdf::ir;

// One node's range from its operands' (|at|), as ir::Evaluator computes it: one case per op of ops.def.
class Walk {
 public:
  Walk(const Module& m, const Function& f, std::vector<RangeValue>& vals) : m_(m), f_(f), vals_(vals) {}

  void node(NodeId id, std::span<const RangeValue> params) {
    const Node& n = f_.graph.node(id);
    RangeValue& r = vals_[id];
    const int w = std::min<int>(n.type.width, 4);
    auto arg = [&](int k) -> const RangeValue& { return vals_[n.args[k]]; };
    auto comp = [&](int k, int i) -> const ValueRange& {
      return arg(k).c[f_.graph.node(n.args[k]).type.width == 1 ? 0 : i];
    };
    auto map = [&]<int... k>(std::integer_sequence<int, k...>, auto fn) {
      for (int i = 0; i < w; ++i) r.c[i] = fn(comp(k, i)...);
    };
    RangeOps o;
#define BRDF_EVAL_map(member, arity) \
  map(std::make_integer_sequence<int, arity>{}, [&](const auto&... x) { return o.member(x...); })
#define BRDF_EVAL_compare(member, arity) r.b = o.member(arg(0).c[0], arg(1).c[0])
#define BRDF_EVAL_swapped(member, arity) r.b = o.member(arg(1).c[0], arg(0).c[0])
#define BRDF_EVAL_select(member, arity) \
  for (int i = 0; i < w; ++i) r.c[i] = o.member(arg(0).b, arg(1).c[i], arg(2).c[i])
#define BRDF_EVAL_constant(member, arity) \
  if (!n.type.is_float())                 \
    r.b = o.bool_##member(n.value != 0);  \
  else if (n.aux == 1)                    \
    r.c[0] = symbol(n.value);             \
  else                                    \
    r.c[0] = o.member(n.value)
#define BRDF_EVAL_own(member, arity) own_##member(n, r, params)
#define BRDF_OP(name, token, prec, arity, flags, eval, member) \
  case Op::name: BRDF_EVAL_##eval(member, arity); return;
    switch (n.op) {
#include "gen/ir/ops.def"
    }
#undef BRDF_OP
#undef BRDF_EVAL_own
#undef BRDF_EVAL_constant
#undef BRDF_EVAL_select
#undef BRDF_EVAL_swapped
#undef BRDF_EVAL_compare
#undef BRDF_EVAL_map
  }

 private:
  ValueRange dot(const RangeValue& a, const RangeValue& b, int w) {
    ValueRange s = RangeOps::mul(a.c[0], b.c[0]);
    for (int i = 1; i < w; ++i) s = RangeOps::add(s, RangeOps::mul(a.c[i], b.c[i]));
    return s;
  }
  // A named symbol (PI): a target may spell it in more digits than the float holds (Unreal's PI), so it is
  // taken as the floats either side of its value, never as one value to fold with.
  static ValueRange symbol(float v) {
    return ValueRange::of(std::nextafter(v, -INFINITY), std::nextafter(v, INFINITY));
  }
  int width(const Node& n, int k) const { return f_.graph.node(n.args[k]).type.width; }
  void own_param(const Node& n, RangeValue& r, std::span<const RangeValue> params) { r = params[n.aux]; }
  void own_dot(const Node& n, RangeValue& r, std::span<const RangeValue>) {
    r.c[0] = dot(vals_[n.args[0]], vals_[n.args[1]], width(n, 0));
  }
  void own_length(const Node& n, RangeValue& r, std::span<const RangeValue>) {
    r.c[0] = RangeOps::sqrt(dot(vals_[n.args[0]], vals_[n.args[0]], width(n, 0)));
  }
  void own_normalize(const Node& n, RangeValue& r, std::span<const RangeValue>) {
    const RangeValue& a = vals_[n.args[0]];
    const ValueRange d = dot(a, a, n.type.width);
    for (int i = 0; i < n.type.width; ++i) r.c[i] = RangeOps::normalize_component(a.c[i], d);
  }
  void own_swizzle(const Node& n, RangeValue& r, std::span<const RangeValue>) {
    for (int i = 0; i < n.type.width; ++i) r.c[i] = vals_[n.args[0]].c[swizzle_component(n.aux, i)];
  }
  void own_construct(const Node& n, RangeValue& r, std::span<const RangeValue>) {
    for (int i = 0; i < n.type.width; ++i) r.c[i] = vals_[n.args[i]].c[0];
  }
  // The callee analysed with the argument ranges (its own nodes are not kept).
  void own_call(const Node& n, RangeValue& r, std::span<const RangeValue>) {
    std::vector<RangeValue> args;
    for (int k = 0; k < n.nargs; ++k) args.push_back(vals_[n.args[k]]);
    Evaluator<RangeOps> callee(m_);
    r = callee.run(n.aux, args);
  }

  const Module& m_;
  const Function& f_;
  std::vector<RangeValue>& vals_;
};

}  // namespace

std::vector<RangeValue> analyse_ranges(const ir::Module& m, uint32_t fn, std::span<const ValueRange> params) {
  const Function& f = m.at(fn);
  std::vector<RangeValue> per_param(f.params.size());
  size_t k = 0;
  for (size_t i = 0; i < f.params.size(); ++i)
    for (int c = 0; c < f.params[i].type.width; ++c) {
      internal_check(k < params.size()) << f.name << ": " << params.size() << " parameter component ranges, too few";
      per_param[i].c[c] = params[k++];
    }
  internal_check(k == params.size()) << f.name << ": " << params.size() << " parameter component ranges, " << k
                                     << " expected";
  std::vector<RangeValue> vals(f.graph.size());
  Walk walk(m, f, vals);
  for (NodeId id = 0; id < f.graph.size(); ++id) walk.node(id, per_param);
  return vals;
}

}  // namespace brdf::passes
