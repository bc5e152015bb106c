// tests/support/test_support.h — shared test helpers: source paths, file reading, deterministic random
// inputs inside each parameter's domain, and bit comparison.
#pragma once
#include <stdlib.h>

#include <bit>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "spec/term.h"

namespace brdf::test {

// A fresh directory under the system temp dir, removed with everything in it at scope exit.
struct TempDir {
  std::filesystem::path path;
  TempDir() {
    std::string t = (std::filesystem::temp_directory_path() / "brdfgen-test-XXXXXX").string();
    path = mkdtemp(t.data());
  }
  ~TempDir() { std::filesystem::remove_all(path); }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
};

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
