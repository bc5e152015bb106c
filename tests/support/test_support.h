// tests/support/test_support.h — shared test helpers: source paths, file reading, deterministic random
// inputs inside each parameter's domain, and bit comparison.
#pragma once
#include <bit>
#include <cstdint>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "spec/term.h"

namespace brdf::test {

// Exact-op mode's one known defect on the branch that added the mode (h/exactop): the as-shipped
// Diffuse_Gotanda prints `21.0 / 20.0 * 0.96`, which glslang folds in double (1.00800002; the C++ computes
// 1.05f * 0.96f = 1.0079999), so its exact-op GLSL and HLSL differ from the C++ by up to 4 ULP. The
// literal-folding fix in the emitters removes it; then remove this exception (tests/verify/
// exact_op_test.cpp's "un-mutated" case and conformance_test.cpp use it).
inline bool known_exact_op_defect(const std::string& term_key, const std::string& backend) {
  return term_key.rfind("Diffuse_Gotanda(", 0) == 0 && (backend == "glsl/exact-op" || backend == "hlsl/exact-op");
}

inline std::string source_path(const std::string& rel) { return std::string(BRDFGEN_SOURCE_DIR) + "/" + rel; }

inline std::string read_file(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}

// |n| samples of every parameter component, as streams (a float3 parameter gives three): uniform over
// the domain, with a share of values just outside it, signed zeros and ones, so the comparison also
// covers edge behaviour.
inline std::vector<std::vector<float>> random_streams(const spec::TermInfo& t, size_t n, uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::vector<std::vector<float>> streams;
  for (const spec::ParamInfo& p : t.params) {
    for (int c = 0; c < p.type.width; ++c) {
      std::uniform_real_distribution<float> in_domain(p.domain.lo, p.domain.hi);
      std::uniform_real_distribution<float> wide(p.domain.lo - 1, p.domain.hi + 1);
      std::vector<float> s(n);
      const float specials[] = {0.0f, -0.0f, 1.0f, p.domain.lo, p.domain.hi, 1e-30f};
      for (size_t i = 0; i < n; ++i) {
        uint64_t pick = rng() % 16;
        s[i] = pick == 0 ? specials[rng() % 6] : pick == 1 ? wide(rng) : in_domain(rng);
      }
      streams.push_back(std::move(s));
    }
  }
  return streams;
}

inline bool same_bits(float a, float b) { return std::bit_cast<uint32_t>(a) == std::bit_cast<uint32_t>(b); }
// Bit for bit, except that any two NaNs agree: neither C++ nor IEEE 754 fixes which operand's NaN (or
// which sign of the default NaN) a result carries, and a compiler may commute or vectorize an operation.
inline bool same_value_bits(float a, float b) { return same_bits(a, b) || (a != a && b != b); }

}  // namespace brdf::test
