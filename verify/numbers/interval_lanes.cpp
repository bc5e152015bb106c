// verify/numbers/interval_lanes.cpp — VulkanIntervalOps over lanes (see the header). Each loop below restates its
// scalar op (verify/numbers/vulkan_interval.cpp) without branches: the same double arithmetic, the same directed
// rounding to float and the same denormal widening, so the results are the scalar op's bit for bit.
#include "verify/numbers/interval_lanes.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <limits>
#include <type_traits>

#include "gen/ir/diagnostics.h"
#include "gen/ir/evaluator.h"
#include "gen/ir/op.h"

namespace brdf::verify {
namespace {
using T = IntervalLanes::T;
using B = IntervalLanes::B;
constexpr size_t N = IntervalLanes::kLanes;
constexpr float kInf = std::numeric_limits<float>::infinity();
constexpr float kMinNormal = 0x1p-126f;

// The float below r (r not NaN): -denorm_min below a zero, -inf stays, +inf gives the largest float.
inline float below(float r) {
  const uint32_t b = std::bit_cast<uint32_t>(r);
  uint32_t d = r > 0 ? b - 1 : b + 1;
  d = r == 0 ? 0x80000001u : d;
  d = r == -kInf ? b : d;
  return std::bit_cast<float>(d);
}
inline float above(float r) { return -below(-r); }

// The largest float <= x and the smallest float >= x, for a double x that is not NaN (infinities stay).
inline float down(double x) {
  const float r = static_cast<float>(x);
  return static_cast<double>(r) > x ? below(r) : r;
}
inline float up(double x) {
  const float r = static_cast<float>(x);
  return static_cast<double>(r) < x ? above(r) : r;
}

// x + y rounded down / up to float, exactly: when the double sum is a float, TwoSum's error says on
// which side of it the real sum lies (an infinite sum has a NaN error, which moves nothing).
inline float sum_down(float x, float y) {
  const double s = double(x) + y, bb = s - x, err = (x - (s - bb)) + (y - bb);
  const float r = static_cast<float>(s);
  return static_cast<double>(r) > s || (static_cast<double>(r) == s && err < 0) ? below(r) : r;
}
inline float sum_up(float x, float y) {
  const double s = double(x) + y, bb = s - x, err = (x - (s - bb)) + (y - bb);
  const float r = static_cast<float>(s);
  return static_cast<double>(r) < s || (static_cast<double>(r) == s && err > 0) ? above(r) : r;
}

// Lane i of |r| becomes [lo, hi] widened to 0 where it touches subnormals (when flushing is allowed), or
// the scalar anything() ({0, 0, any}) where |any|.
inline void finish(T& r, size_t i, float lo, float hi, bool any, bool flush) {
  const bool widen = flush && lo < kMinNormal && hi > -kMinNormal;
  lo = widen ? std::min(lo, 0.0f) : lo;
  hi = widen ? std::max(hi, 0.0f) : hi;
  r.lo[i] = any ? 0.0f : lo;
  r.hi[i] = any ? 0.0f : hi;
  r.any[i] = any;
}
// The same without the widening (min, max, clamp: their ends are operand ends).
inline void store(T& r, size_t i, float lo, float hi, bool any) {
  r.lo[i] = any ? 0.0f : lo;
  r.hi[i] = any ? 0.0f : hi;
  r.any[i] = any;
}

inline bool is_inf(float x) { return std::fabs(x) == kInf; }

// |f| (a scalar op) lane by lane.
template <class F>
T each(const T& a, const T& b, F f) {
  T r;
  for (size_t i = 0; i < N; ++i) IntervalLanes::set(r, i, f(IntervalLanes::get(a, i), IntervalLanes::get(b, i)));
  return r;
}

// Lane i of an operand, and of a result.
inline FloatInterval lane(const T& a, size_t i) { return IntervalLanes::get(a, i); }
inline IntervalBool lane(const B& c, size_t i) { return c[i]; }
inline void put(T& r, size_t i, const FloatInterval& v) { IntervalLanes::set(r, i, v); }
inline void put(B& r, size_t i, const IntervalBool& v) { r[i] = v; }

// over_lanes(Tag<op>{}, lanes, operands...) is op |op| over the lanes: a straight-line loop below where
// there is one, else (the template) VulkanIntervalOps' op lane by lane.
template <ir::Op>
struct Tag {};

// VulkanIntervalOps' member for op |op| (its ops.def |member|).
#define BRDF_SCALAR_OP(name, member)                                             \
  template <class... A>                                                          \
  auto scalar_op(Tag<ir::Op::name>, const VulkanIntervalOps& s, const A&... a) { \
    return s.member(a...);                                                       \
  }
#define BRDF_SCALAR_map(name, member) BRDF_SCALAR_OP(name, member)
#define BRDF_SCALAR_compare(name, member) BRDF_SCALAR_OP(name, member)
#define BRDF_SCALAR_swapped(name, member)
#define BRDF_SCALAR_select(name, member) BRDF_SCALAR_OP(name, member)
#define BRDF_SCALAR_constant(name, member)
#define BRDF_SCALAR_own(name, member)
#define BRDF_OP(name, token, prec, arity, flags, eval, member) BRDF_SCALAR_##eval(name, member)
#include "gen/ir/ops.def"
#undef BRDF_OP
#undef BRDF_SCALAR_own
#undef BRDF_SCALAR_constant
#undef BRDF_SCALAR_select
#undef BRDF_SCALAR_swapped
#undef BRDF_SCALAR_compare
#undef BRDF_SCALAR_map
#undef BRDF_SCALAR_OP

// The lane value of a scalar result: T for an interval, B for a Bool.
template <class S>
using LanesOf = std::conditional_t<std::is_same_v<S, IntervalBool>, B, T>;

template <ir::Op op, class... A>
auto over_lanes(Tag<op> tag, const IntervalLanes& o, const A&... a)
    -> LanesOf<decltype(scalar_op(tag, o.scalar, lane(a, 0)...))> {
  LanesOf<decltype(scalar_op(tag, o.scalar, lane(a, 0)...))> r;
  for (size_t i = 0; i < N; ++i) put(r, i, scalar_op(tag, o.scalar, lane(a, i)...));
  return r;
}

// The straight-line loops: literals, and the correctly rounded fp32 ops.
T over_lanes(Tag<ir::Op::Const>, const IntervalLanes& o, float v) {
  const FloatInterval c = o.scalar.constant(v);
  T r;
  r.lo.fill(c.lo), r.hi.fill(c.hi), r.any.fill(c.any);
  return r;
}
B over_lanes(Tag<ir::Op::Const>, const IntervalLanes& o, bool v) {
  B r;
  r.fill(o.scalar.bool_constant(v));
  return r;
}

T over_lanes(Tag<ir::Op::Neg>, const IntervalLanes&, const T& a) {
  T r;
  for (size_t i = 0; i < N; ++i) {
    r.lo[i] = a.any[i] ? a.lo[i] : -a.hi[i];
    r.hi[i] = a.any[i] ? a.hi[i] : -a.lo[i];
    r.any[i] = a.any[i];
  }
  return r;
}

T over_lanes(Tag<ir::Op::Add>, const IntervalLanes& o, const T& a, const T& b) {
  const VulkanIntervalOps& scalar = o.scalar;
  if (scalar.fp16 || scalar.relaxed)
    return each(a, b, [&](const FloatInterval& x, const FloatInterval& y) { return scalar.add(x, y); });
  T r;
  const bool flush = scalar.allow_denorm_flush;
  for (size_t i = 0; i < N; ++i) {
    const bool any = a.any[i] | b.any[i] | ((a.lo[i] == -kInf) & (b.hi[i] == kInf)) |
                     ((a.hi[i] == kInf) & (b.lo[i] == -kInf));  // inf - inf
    finish(r, i, sum_down(a.lo[i], b.lo[i]), sum_up(a.hi[i], b.hi[i]), any, flush);
  }
  return r;
}

T over_lanes(Tag<ir::Op::Sub>, const IntervalLanes& o, const T& a, const T& b) { return o.add(a, o.neg(b)); }

T over_lanes(Tag<ir::Op::Mul>, const IntervalLanes& o, const T& a, const T& b) {
  const VulkanIntervalOps& scalar = o.scalar;
  if (scalar.fp16 || scalar.relaxed)
    return each(a, b, [&](const FloatInterval& x, const FloatInterval& y) { return scalar.mul(x, y); });
  T r;
  const bool flush = scalar.allow_denorm_flush;
  for (size_t i = 0; i < N; ++i) {
    const float al = a.lo[i], ah = a.hi[i], bl = b.lo[i], bh = b.hi[i];
    const bool a_zero = (al <= 0) & (ah >= 0), b_zero = (bl <= 0) & (bh >= 0);
    const bool any = a.any[i] | b.any[i] | (a_zero & (is_inf(bl) | is_inf(bh))) | (b_zero & (is_inf(al) | is_inf(ah)));
    // The corners, exact in double; min and max keep the first of equal values, as the scalar op does.
    const double p0 = double(al) * bl, p1 = double(al) * bh, p2 = double(ah) * bl, p3 = double(ah) * bh;
    const double lo = std::min(std::min(std::min(p0, p1), p2), p3), hi = std::max(std::max(std::max(p0, p1), p2), p3);
    finish(r, i, down(lo), up(hi), any, flush);
  }
  return r;
}

T over_lanes(Tag<ir::Op::Min>, const IntervalLanes&, const T& a, const T& b) {
  T r;
  for (size_t i = 0; i < N; ++i)
    store(r, i, std::min(a.lo[i], b.lo[i]), std::min(a.hi[i], b.hi[i]), a.any[i] | b.any[i]);
  return r;
}
T over_lanes(Tag<ir::Op::Max>, const IntervalLanes&, const T& a, const T& b) {
  T r;
  for (size_t i = 0; i < N; ++i)
    store(r, i, std::max(a.lo[i], b.lo[i]), std::max(a.hi[i], b.hi[i]), a.any[i] | b.any[i]);
  return r;
}
T over_lanes(Tag<ir::Op::Clamp>, const IntervalLanes&, const T& x, const T& lo, const T& hi) {
  T r;
  for (size_t i = 0; i < N; ++i) {
    const bool any = x.any[i] | lo.any[i] | hi.any[i] | (lo.hi[i] > hi.lo[i]);  // undefined when lo > hi
    store(r, i, std::min(std::max(x.lo[i], lo.lo[i]), hi.lo[i]), std::min(std::max(x.hi[i], lo.hi[i]), hi.hi[i]), any);
  }
  return r;
}
T over_lanes(Tag<ir::Op::Saturate>, const IntervalLanes&, const T& a) {
  T r;
  for (size_t i = 0; i < N; ++i)
    store(r, i, std::min(std::max(a.lo[i], 0.0f), 1.0f), std::min(std::max(a.hi[i], 0.0f), 1.0f), a.any[i]);
  return r;
}
T over_lanes(Tag<ir::Op::Abs>, const IntervalLanes&, const T& a) {
  T r;
  for (size_t i = 0; i < N; ++i) {
    const float lo = a.lo[i], hi = a.hi[i];
    const bool keep = a.any[i] | (lo >= 0), flip = hi <= 0;
    r.lo[i] = keep ? lo : flip ? -hi : 0.0f;
    r.hi[i] = keep ? hi : flip ? -lo : std::max(-lo, hi);
    r.any[i] = a.any[i];
  }
  return r;
}

}  // namespace

// The members the header declares from ops.def, each over_lanes of its op.
#define BRDF_DEFINE_map(name, member, arity) BRDF_DEFINE_OP##arity(name, member)
#define BRDF_DEFINE_OP1(name, member) \
  T IntervalLanes::member(const T& a) const { return over_lanes(Tag<ir::Op::name>{}, *this, a); }
#define BRDF_DEFINE_OP2(name, member) \
  T IntervalLanes::member(const T& a, const T& b) const { return over_lanes(Tag<ir::Op::name>{}, *this, a, b); }
#define BRDF_DEFINE_OP3(name, member)                                 \
  T IntervalLanes::member(const T& a, const T& b, const T& c) const { \
    return over_lanes(Tag<ir::Op::name>{}, *this, a, b, c);           \
  }
#define BRDF_DEFINE_compare(name, member, arity) \
  B IntervalLanes::member(const T& a, const T& b) const { return over_lanes(Tag<ir::Op::name>{}, *this, a, b); }
#define BRDF_DEFINE_swapped(name, member, arity)
#define BRDF_DEFINE_select(name, member, arity)                       \
  T IntervalLanes::member(const B& c, const T& a, const T& b) const { \
    return over_lanes(Tag<ir::Op::name>{}, *this, c, a, b);           \
  }
#define BRDF_DEFINE_constant(name, member, arity)                                              \
  T IntervalLanes::member(float v) const { return over_lanes(Tag<ir::Op::name>{}, *this, v); } \
  B IntervalLanes::bool_##member(bool v) const { return over_lanes(Tag<ir::Op::name>{}, *this, v); }
#define BRDF_DEFINE_own(name, member, arity)
#define BRDF_OP(name, token, prec, arity, flags, eval, member) BRDF_DEFINE_##eval(name, member, arity)
#include "gen/ir/ops.def"
#undef BRDF_OP
#undef BRDF_DEFINE_own
#undef BRDF_DEFINE_constant
#undef BRDF_DEFINE_select
#undef BRDF_DEFINE_swapped
#undef BRDF_DEFINE_compare
#undef BRDF_DEFINE_OP3
#undef BRDF_DEFINE_OP2
#undef BRDF_DEFINE_OP1
#undef BRDF_DEFINE_map

T IntervalLanes::normalize_component(const T& x, const T& dot) const {
  T r;
  for (size_t i = 0; i < N; ++i) set(r, i, scalar.normalize_component(get(x, i), get(dot, i)));
  return r;
}

void evaluate_intervals(const ir::Module& m, uint32_t fn, const VulkanIntervalOps& ops,
                        const std::vector<std::vector<float>>& inputs, size_t begin, size_t end,
                        std::vector<std::vector<FloatInterval>>& out) {
  const ir::Function& f = m.at(fn);
  const int w = f.result_type.width;
  for (int c = 0; c < w; ++c)
    if (out.size() != static_cast<size_t>(w) || out[c].size() < end)
      internal_check(false) << "evaluate_intervals: an output stream is shorter than " << end;
  for (const auto& s : inputs)
    if (s.size() < end) internal_check(false) << "evaluate_intervals: an input stream is shorter than " << end;
  using Ev = ir::Evaluator<IntervalLanes>;
  Ev ev(m, IntervalLanes{ops});
  std::vector<Ev::V> args(f.params.size());
  for (size_t base = begin; base < end; base += N) {
    const size_t count = std::min(N, end - base);
    size_t stream = 0;
    for (size_t p = 0; p < f.params.size(); ++p)
      for (int c = 0; c < f.params[p].type.width; ++c, ++stream)
        for (size_t l = 0; l < N; ++l)  // a last partial group repeats element |begin| in its unused lanes
          IntervalLanes::set(args[p].c[c], l, input_interval(inputs[stream][l < count ? base + l : begin], ops));
    const Ev::V r = ev.run(fn, args);
    for (int c = 0; c < w; ++c)
      for (size_t l = 0; l < count; ++l) out[c][base + l] = IntervalLanes::get(r.c[c], l);
  }
}

}  // namespace brdf::verify
