// verify/run/reproducer.cpp — reproducer formatting and greedy shrinking.
#include "verify/run/reproducer.h"

#include <fmt/format.h>
#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>

namespace brdf::verify {

std::string hex_and_decimal(float x) { return fmt::format("0x{:08x} ({})", std::bit_cast<uint32_t>(x), x); }

namespace {
int bits_of(float x) {
  if (x == 0) return 0;
  if (!std::isfinite(x)) return 1;
  uint32_t m = std::bit_cast<uint32_t>(x) & 0x7fffffu;
  int trailing = m == 0 ? 23 : std::countr_zero(m);
  return 1 + (23 - trailing);
}
float round_to_bits(float x, int bits) {
  if (x == 0 || !std::isfinite(x)) return x;
  int e;
  double m = std::frexp(static_cast<double>(x), &e);  // x = m * 2^e, 0.5 <= |m| < 1
  double scale = std::ldexp(1.0, bits);
  return static_cast<float>(std::ldexp(std::round(m * scale) / scale, e));
}
}  // namespace

int complexity(const std::vector<float>& sample) {
  int c = 0;
  for (float x : sample) c += bits_of(x);
  return c;
}

std::vector<float> shrink(std::vector<float> failing, const std::vector<float>& lo, const std::vector<float>& hi,
                          const BatchPredicate& still_fails, int max_rounds) {
  for (int round = 0; round < max_rounds; ++round) {
    std::vector<std::vector<float>> candidates;
    int current = complexity(failing);
    for (size_t k = 0; k < failing.size(); ++k) {
      std::vector<float> values{0.0f, 1.0f, 0.5f, lo[k], hi[k]};
      for (int b = 1; b <= 12; ++b) values.push_back(round_to_bits(failing[k], b));
      for (float v : values) {
        if (std::bit_cast<uint32_t>(v) == std::bit_cast<uint32_t>(failing[k])) continue;
        std::vector<float> c = failing;
        c[k] = v;
        if (complexity(c) < current) candidates.push_back(std::move(c));
      }
    }
    if (candidates.empty()) break;
    std::stable_sort(candidates.begin(), candidates.end(),
                     [](const auto& a, const auto& b) { return complexity(a) < complexity(b); });
    int hit = still_fails(candidates);
    if (hit < 0) break;
    failing = candidates[static_cast<size_t>(hit)];
  }
  return failing;
}

}  // namespace brdf::verify
