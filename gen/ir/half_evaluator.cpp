// gen/ir/half_evaluator.cpp — HalfOps over lanes (gen/ir/lanes.h).
#include "gen/ir/half_evaluator.h"

#include "gen/ir/lanes.h"

namespace brdf::ir {

std::vector<std::vector<float>> evaluate_half_streams(const Module& m, uint32_t fn,
                                                      const std::vector<std::vector<float>>& inputs, size_t n) {
  const int width = m.at(fn).result_type.width;
  std::vector<std::vector<float>> out(width, std::vector<float>(n));
  Evaluator<Lanes<HalfOps, 64>> lanes(m);
  run_streams(
      lanes, fn, inputs, 0, n, [](HalfOps&, float x) { return round_to_half(x); },
      [&](size_t i, size_t l, const auto& r) {
        for (int c = 0; c < width; ++c) out[c][i] = r.c[c][l];
      });
  return out;
}

}  // namespace brdf::ir
