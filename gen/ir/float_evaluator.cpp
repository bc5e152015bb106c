// gen/ir/float_evaluator.cpp — FloatOps routed to the C++ target's prelude (one definition of its semantics).
#include "gen/ir/float_evaluator.h"

#include "gen/ir/float_semantics.h"
#include "gen/ir/lanes.h"

namespace brdf::ir {

float FloatOps::min(float a, float b) { return brdf::min(a, b); }
float FloatOps::max(float a, float b) { return brdf::max(a, b); }
float FloatOps::clamp(float x, float lo, float hi) { return brdf::clamp(x, lo, hi); }
float FloatOps::saturate(float a) { return brdf::saturate(a); }
float FloatOps::abs(float a) { return brdf::abs(a); }
float FloatOps::sqrt(float a) { return brdf::sqrt(a); }
float FloatOps::rsqrt(float a) { return brdf::rsqrt(a); }
float FloatOps::rcp(float a) { return brdf::rcp(a); }
float FloatOps::pow(float a, float b) { return brdf::pow(a, b); }
float FloatOps::exp(float a) { return brdf::exp(a); }
float FloatOps::exp2(float a) { return brdf::exp2(a); }
float FloatOps::log(float a) { return brdf::log(a); }
float FloatOps::log2(float a) { return brdf::log2(a); }
float FloatOps::lerp(float a, float b, float t) { return brdf::lerp(a, b, t); }

std::vector<float> evaluate_float(FloatEvaluator& e, uint32_t fn, std::span<const float> args) {
  const Function& f = e.module().at(fn);
  std::vector<FloatValue> vals(f.params.size());
  size_t k = 0;
  for (const Parameter& p : f.params) k += p.type.width;
  internal_check(k == args.size()) << f.name << ": " << args.size() << " argument floats, " << k << " expected";
  k = 0;
  for (size_t i = 0; i < f.params.size(); ++i)
    for (int c = 0; c < f.params[i].type.width; ++c) vals[i].c[c] = args[k++];
  FloatValue r = e.run(fn, vals);
  return {r.c.begin(), r.c.begin() + f.result_type.width};
}

std::vector<std::vector<float>> evaluate_float_streams(FloatEvaluator& e, uint32_t fn,
                                                       const std::vector<std::vector<float>>& inputs, size_t n) {
  std::vector<std::vector<float>> out(e.module().at(fn).result_type.width, std::vector<float>(n));
  evaluate_float_range(e.module(), fn, inputs, 0, n, out);
  return out;
}

void evaluate_float_range(const Module& m, uint32_t fn, const std::vector<std::vector<float>>& inputs, size_t begin,
                          size_t end, std::vector<std::vector<float>>& out) {
  const int width = m.at(fn).result_type.width;
  Evaluator<Lanes<FloatOps, 64>> lanes(m);
  run_streams(
      lanes, fn, inputs, begin, end, [](FloatOps&, float x) { return x; },
      [&](size_t i, size_t l, const auto& r) {
        for (int c = 0; c < width; ++c) out[c][i] = r.c[c][l];
      });
}

}  // namespace brdf::ir
