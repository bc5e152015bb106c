// verify/ulp_stats.cpp — nearest-rank percentile and capped mean.
#include "verify/ulp_stats.h"

#include <algorithm>

#include "verify/ulp.h"

namespace brdf::verify {

UlpSummary UlpStats::summary() const {
  UlpSummary s;
  s.count = values_.size();
  if (values_.empty()) return s;
  std::vector<uint64_t> v = values_;
  size_t rank = (v.size() * 999 + 999) / 1000;  // ceil(0.999 n), 1-based
  std::nth_element(v.begin(), v.begin() + static_cast<long>(rank - 1), v.end());
  s.p999 = v[rank - 1];
  constexpr uint64_t cap = uint64_t{1} << 32;
  double sum = 0;
  for (uint64_t x : values_) {
    s.max = std::max(s.max, x);
    sum += static_cast<double>(std::min(x, cap));
  }
  s.mean = sum / static_cast<double>(values_.size());
  s.max_bits = bits_of_error(s.max);
  return s;
}

}  // namespace brdf::verify
