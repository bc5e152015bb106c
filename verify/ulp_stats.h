// verify/ulp_stats.h — a distribution of ULP distances: max, 99.9th percentile, mean, and bits of error.
#pragma once
#include <cstddef>
#include <cstdint>
#include <vector>

namespace brdf::verify {

struct UlpSummary {
  size_t count = 0;
  uint64_t max = 0;
  uint64_t p999 = 0;  // the 99.9th percentile (nearest rank)
  double mean = 0;    // over distances, each capped at 2^32 (a NaN against a number counts as 2^32)
  double max_bits = 0;
};

class UlpStats {
 public:
  void add(uint64_t ulps) { values_.push_back(ulps); }
  UlpSummary summary() const;

 private:
  std::vector<uint64_t> values_;
};

}  // namespace brdf::verify
