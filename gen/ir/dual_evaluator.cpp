// gen/ir/dual_evaluator.cpp — the dual-number ops: value and derivative by the chain rule.
#include "gen/ir/dual_evaluator.h"

#include <cmath>
#include <numbers>

namespace brdf::ir {
namespace {

// f(a) with derivative f'(a) = |slope|: every partial of |a| scaled by it. A zero partial stays zero
// (an input the operand does not depend on), even where the slope is infinite.
Dual chain(const Dual& a, double value, double slope) {
  Dual r{value, {}};
  for (int i = 0; i < kMaxDualInputs; ++i) r.d[i] = a.d[i] == 0 ? 0 : a.d[i] * slope;
  return r;
}

// Two operands: partials sa·a' + sb·b', skipping the side whose partial is zero.
Dual chain2(const Dual& a, double sa, const Dual& b, double sb, double value) {
  Dual r{value, {}};
  for (int i = 0; i < kMaxDualInputs; ++i) r.d[i] = (a.d[i] == 0 ? 0 : a.d[i] * sa) + (b.d[i] == 0 ? 0 : b.d[i] * sb);
  return r;
}

}  // namespace

Dual DualOps::neg(const Dual& a) { return chain(a, -a.v, -1); }
Dual DualOps::add(const Dual& a, const Dual& b) { return chain2(a, 1, b, 1, a.v + b.v); }
Dual DualOps::sub(const Dual& a, const Dual& b) { return chain2(a, 1, b, -1, a.v - b.v); }
Dual DualOps::mul(const Dual& a, const Dual& b) { return chain2(a, b.v, b, a.v, a.v * b.v); }
Dual DualOps::div(const Dual& a, const Dual& b) { return chain2(a, 1 / b.v, b, -a.v / (b.v * b.v), a.v / b.v); }
Dual DualOps::saturate(const Dual& a) { return clamp(a, constant(0), constant(1)); }
Dual DualOps::sqrt(const Dual& a) {
  const double s = std::sqrt(a.v);
  return chain(a, s, 0.5 / s);
}
Dual DualOps::rsqrt(const Dual& a) {
  const double r = 1 / std::sqrt(a.v);
  return chain(a, r, -0.5 * r / a.v);
}
Dual DualOps::rcp(const Dual& a) { return chain(a, 1 / a.v, -1 / (a.v * a.v)); }
Dual DualOps::pow(const Dual& a, const Dual& b) {
  const double p = std::pow(a.v, b.v);
  return chain2(a, b.v * std::pow(a.v, b.v - 1), b, p * std::log(a.v), p);
}
Dual DualOps::exp(const Dual& a) {
  const double e = std::exp(a.v);
  return chain(a, e, e);
}
Dual DualOps::exp2(const Dual& a) {
  const double e = std::exp2(a.v);
  return chain(a, e, e * std::numbers::ln2);
}
Dual DualOps::log(const Dual& a) { return chain(a, std::log(a.v), 1 / a.v); }
Dual DualOps::log2(const Dual& a) { return chain(a, std::log2(a.v), 1 / (a.v * std::numbers::ln2)); }
Dual DualOps::lerp(const Dual& a, const Dual& b, const Dual& t) { return add(a, mul(sub(b, a), t)); }

std::vector<Dual> evaluate_dual(DualEvaluator& e, uint32_t fn, std::span<const float> args) {
  const Function& f = e.module().at(fn);
  std::vector<Value<Dual, bool>> vals(f.params.size());
  size_t k = 0;
  for (size_t i = 0; i < f.params.size(); ++i)
    for (int c = 0; c < f.params[i].type.width; ++c, ++k) {
      internal_check(k < args.size()) << f.name << ": too few argument floats";
      internal_check(k < kMaxDualInputs) << f.name << ": more than " << kMaxDualInputs << " scalar inputs";
      vals[i].c[c].v = args[k];
      vals[i].c[c].d[k] = 1;
    }
  internal_check(k == args.size()) << f.name << ": " << args.size() << " argument floats, " << k << " expected";
  const Value<Dual, bool> r = e.run(fn, vals);
  return {r.c.begin(), r.c.begin() + f.result_type.width};
}

}  // namespace brdf::ir
