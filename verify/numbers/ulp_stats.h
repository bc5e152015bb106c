// verify/numbers/ulp_stats.h — a distribution of ULP distances: max, 99.9th percentile, mean, and bits of error.
// Kept as a histogram (exact below 4096 ULPs, 1/64-octave buckets above), so millions of samples cost
// a few kilobytes; a percentile above 4096 is the upper edge of its bucket (at most 1.6 % high).
#pragma once
#include <array>
#include <cstddef>
#include <cstdint>

namespace brdf::verify {

// The two classes every statistic is split by: the random samples inside each parameter's declared
// domain (what a renderer passes), and the rest (the extreme set: domain ends, denormals, signed zeros,
// NaN, inf, and any random sample outside the domain).
enum class InputClass : uint8_t { InDomain, Extreme };
inline constexpr size_t kInputClasses = 2;
inline constexpr const char* kInputClassNames[kInputClasses] = {"in_domain", "extreme"};
template <class T>
using ByClass = std::array<T, kInputClasses>;  // indexed by InputClass
template <class T>
T& of(ByClass<T>& a, InputClass c) {
  return a[static_cast<size_t>(c)];
}
template <class T>
const T& of(const ByClass<T>& a, InputClass c) {
  return a[static_cast<size_t>(c)];
}

struct UlpSummary {
  size_t count = 0;
  uint64_t max = 0;
  uint64_t p999 = 0;  // the 99.9th percentile (nearest rank)
  double mean = 0;    // over distances, each capped at 2^32 (a NaN against a number counts as 2^32)
  double max_bits = 0;
};

class UlpStats {
 public:
  // Inline: a conformance run adds two distances per result of every backend.
  void add(uint64_t ulps) {
    ++counts_[ulps < kExact ? static_cast<size_t>(ulps) : bucket(ulps)];
    ++count_;
    max_ = ulps > max_ ? ulps : max_;
    sum_ += ulps < (uint64_t{1} << 32) ? ulps : uint64_t{1} << 32;
  }
  // |n| distances of 0 (a batch equal to its reference).
  void add_zeros(size_t n) {
    counts_[0] += static_cast<uint32_t>(n);
    count_ += n;
  }
  // Adds |other|'s distances (the statistics of a run streamed in chunks). Throws std::overflow_error
  // when a bucket would pass 2^32 - 1 samples.
  void merge(const UlpStats& other);
  UlpSummary summary() const;

 private:
  static constexpr uint64_t kExact = 4096;
  static constexpr int kSub = 64;  // buckets per octave above kExact
  static size_t bucket(uint64_t u);
  static uint64_t bucket_top(size_t b);

  // 32-bit counts (a batch is far below 2^32 samples): a type the 64-bit totals cannot alias, so the
  // compiler keeps those in registers across the histogram's increments.
  std::array<uint32_t, kExact + 64 * kSub> counts_{};
  size_t count_ = 0;
  uint64_t max_ = 0;
  uint64_t sum_ = 0;  // of capped distances: exact below 2^32 additions (an integer, not a float, so the
                      // additions form no floating-point dependency chain)
};

}  // namespace brdf::verify
