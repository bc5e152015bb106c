// tests/verify/numbers/interval_lanes_test.cpp — every op of IntervalLanes gives, lane for lane and bit for bit,
// what the scalar VulkanIntervalOps gives, on operands built to reach each branch of the scalar ops:
// infinite and zero ends (0 * inf, inf - inf), subnormal ends (denormal widening), signed zeros, ends a
// float apart, intervals spanning zero, and "any" operands; under the fp32 table with and without
// flushing, and the fp16 table. (Whole terms: batch_evaluation_test.cpp.)
#include <doctest/doctest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <string>

#include "verify/numbers/interval_lanes.h"

using namespace brdf::verify;

namespace {
using L = IntervalLanes;
constexpr size_t N = L::kLanes;
constexpr float kInf = std::numeric_limits<float>::infinity();

// A float end: a special value, a nearby float, a value of ordinary size or any bit pattern.
float random_end(std::mt19937& rng) {
  static const float special[] = {
      0.0f, -0.0f, std::numeric_limits<float>::denorm_min(), 0x1p-130f, 0x1p-126f, 1.0f, 0x1.fffffep127f, kInf, 0.5f,
      2.0f, 3.0f};
  switch (rng() % 4) {
    case 0: {
      const float v = special[rng() % std::size(special)];
      return rng() % 2 ? -v : v;
    }
    case 1: return std::uniform_real_distribution<float>(-4.0f, 4.0f)(rng);
    case 2: {
      float v = std::bit_cast<float>(static_cast<uint32_t>(rng()));
      return std::isnan(v) ? 1.5f : v;
    }
    default:
      return std::ldexp(std::uniform_real_distribution<float>(0.5f, 1.0f)(rng), static_cast<int>(rng() % 80) - 40);
  }
}
FloatInterval random_interval(std::mt19937& rng) {
  if (rng() % 12 == 0) return FloatInterval::anything();
  float a = random_end(rng);
  float b = rng() % 3 == 0 ? a : rng() % 3 == 0 ? std::nextafter(a, kInf) : random_end(rng);
  if (b < a) std::swap(a, b);
  return {a, b, false};
}
L::T random_lanes(std::mt19937& rng, std::vector<FloatInterval>& scalar) {
  L::T t;
  scalar.resize(N);
  for (size_t i = 0; i < N; ++i) L::set(t, i, scalar[i] = random_interval(rng));
  return t;
}
bool same(const FloatInterval& a, const FloatInterval& b) {
  return a.any == b.any && std::bit_cast<uint32_t>(a.lo) == std::bit_cast<uint32_t>(b.lo) &&
         std::bit_cast<uint32_t>(a.hi) == std::bit_cast<uint32_t>(b.hi);
}

struct Table {
  const char* name;
  VulkanIntervalOps ops;
};
std::vector<Table> tables() {
  VulkanIntervalOps strict, half;
  strict.allow_denorm_flush = false;
  half.fp16 = true;
  return {{"fp32", VulkanIntervalOps{}}, {"fp32 without flushing", strict}, {"fp16", half}};
}

// Runs |lanes_op| and |scalar_op| over |rounds| groups of random operands; returns the differing lanes.
template <int Arity, class LanesOp, class ScalarOp>
size_t differing(const VulkanIntervalOps& ops, LanesOp lanes_op, ScalarOp scalar_op, const std::string& what) {
  std::mt19937 rng(12345);
  const L lanes{ops};
  size_t differ = 0;
  for (int round = 0; round < 400; ++round) {
    std::vector<FloatInterval> a, b, c;
    const L::T ta = random_lanes(rng, a), tb = random_lanes(rng, b), tc = random_lanes(rng, c);
    L::T r;
    if constexpr (Arity == 1) r = lanes_op(lanes, ta);
    if constexpr (Arity == 2) r = lanes_op(lanes, ta, tb);
    if constexpr (Arity == 3) r = lanes_op(lanes, ta, tb, tc);
    for (size_t i = 0; i < N; ++i) {
      FloatInterval want;
      if constexpr (Arity == 1) want = scalar_op(ops, a[i]);
      if constexpr (Arity == 2) want = scalar_op(ops, a[i], b[i]);
      if constexpr (Arity == 3) want = scalar_op(ops, a[i], b[i], c[i]);
      const FloatInterval got = L::get(r, i);
      if (!same(got, want) && ++differ <= 3)
        MESSAGE(what << ": [" << a[i].lo << ", " << a[i].hi << "] [" << b[i].lo << ", " << b[i].hi << "] gives ["
                     << got.lo << ", " << got.hi << "] any " << got.any << ", scalar [" << want.lo << ", " << want.hi
                     << "] any " << want.any);
    }
  }
  return differ;
}
}  // namespace

#define OP1(op)                                                                                 \
  CHECK_MESSAGE(differing<1>(                                                                   \
                    t.ops, [](const L& l, const L::T& x) { return l.op(x); },                   \
                    [](const VulkanIntervalOps& o, const FloatInterval& x) { return o.op(x); }, \
                    std::string(t.name) + " " #op) == 0,                                        \
                t.name << " " #op)
#define OP2(op)                                                                                                  \
  CHECK_MESSAGE(                                                                                                 \
      differing<2>(                                                                                              \
          t.ops, [](const L& l, const L::T& x, const L::T& y) { return l.op(x, y); },                            \
          [](const VulkanIntervalOps& o, const FloatInterval& x, const FloatInterval& y) { return o.op(x, y); }, \
          std::string(t.name) + " " #op) == 0,                                                                   \
      t.name << " " #op)
#define OP3(op)                                                                                                   \
  CHECK_MESSAGE(differing<3>(                                                                                     \
                    t.ops, [](const L& l, const L::T& x, const L::T& y, const L::T& z) { return l.op(x, y, z); }, \
                    [](const VulkanIntervalOps& o, const FloatInterval& x, const FloatInterval& y,                \
                       const FloatInterval& z) { return o.op(x, y, z); },                                         \
                    std::string(t.name) + " " #op) == 0,                                                          \
                t.name << " " #op)

TEST_CASE("interval_lanes_test: every lane op is the scalar op bit for bit, for the fp32 and fp16 tables") {
  for (const Table& t : tables()) {
    OP1(neg);
    OP2(add);
    OP2(sub);
    OP2(mul);
    OP2(div);
    OP2(min);
    OP2(max);
    OP3(clamp);
    OP1(saturate);
    OP1(abs);
    OP1(sqrt);
    OP1(rsqrt);
    OP1(rcp);
    OP2(pow);
    OP1(exp);
    OP1(exp2);
    OP1(log);
    OP1(log2);
    OP3(lerp);
    OP2(normalize_component);
  }
}

TEST_CASE("interval_lanes_test: comparisons, select and constants are the scalar ones lane for lane") {
  std::mt19937 rng(99);
  const VulkanIntervalOps ops{};
  const L lanes{ops};
  std::vector<FloatInterval> a, b, c;
  for (int round = 0; round < 200; ++round) {
    const L::T ta = random_lanes(rng, a), tb = random_lanes(rng, b), tc = random_lanes(rng, c);
    const L::B lt = lanes.lt(ta, tb), le = lanes.le(ta, tb), eq = lanes.eq(ta, tb), ne = lanes.ne(ta, tb);
    const L::T sel = lanes.select(lt, tb, tc);
    for (size_t i = 0; i < N; ++i) {
      const IntervalBool want_lt = ops.lt(a[i], b[i]), want_le = ops.le(a[i], b[i]), want_eq = ops.eq(a[i], b[i]),
                         want_ne = ops.ne(a[i], b[i]);
      CHECK((lt[i].can_be_true == want_lt.can_be_true && lt[i].can_be_false == want_lt.can_be_false));
      CHECK((le[i].can_be_true == want_le.can_be_true && le[i].can_be_false == want_le.can_be_false));
      CHECK((eq[i].can_be_true == want_eq.can_be_true && eq[i].can_be_false == want_eq.can_be_false));
      CHECK((ne[i].can_be_true == want_ne.can_be_true && ne[i].can_be_false == want_ne.can_be_false));
      CHECK(same(L::get(sel, i), ops.select(want_lt, b[i], c[i])));
    }
  }
  for (float v : {0.1f, -0.0f, 0x1p-140f, kInf, std::nanf("")}) {
    const L::T k = lanes.constant(v);
    for (size_t i = 0; i < N; ++i) CHECK(same(L::get(k, i), ops.constant(v)));
  }
}
