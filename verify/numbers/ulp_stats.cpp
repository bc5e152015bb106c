// verify/numbers/ulp_stats.cpp — histogram bucketing, nearest-rank percentile and capped mean.
#include "verify/numbers/ulp_stats.h"

#include <algorithm>
#include <bit>
#include <stdexcept>

#include "verify/numbers/ulp.h"

namespace brdf::verify {

size_t UlpStats::bucket(uint64_t u) {
  if (u < kExact) return static_cast<size_t>(u);
  int octave = 63 - std::countl_zero(u);  // >= 12
  uint64_t sub = (u >> (octave - 6)) & (kSub - 1);
  size_t b = kExact + static_cast<size_t>(octave - 12) * kSub + static_cast<size_t>(sub);
  return std::min(b, kExact + 64 * kSub - 1);
}

uint64_t UlpStats::bucket_top(size_t b) {
  if (b < kExact) return b;
  size_t octave = 12 + (b - kExact) / kSub, sub = (b - kExact) % kSub;
  if (octave >= 63) return UINT64_MAX;
  return ((uint64_t{kSub} + sub + 1) << (octave - 6)) - 1;
}

void UlpStats::merge(const UlpStats& other) {
  for (size_t b = 0; b < counts_.size(); ++b) {
    if (counts_[b] > UINT32_MAX - other.counts_[b])
      throw std::overflow_error("ULP histogram: more than 2^32 - 1 samples in one bucket");
    counts_[b] += other.counts_[b];
  }
  count_ += other.count_;
  max_ = std::max(max_, other.max_);
  sum_ += other.sum_;
}

UlpSummary UlpStats::summary() const {
  UlpSummary s;
  s.count = count_;
  if (count_ == 0) return s;
  size_t rank = (count_ * 999 + 999) / 1000;  // ceil(0.999 n), 1-based
  size_t seen = 0;
  for (size_t b = 0; b < counts_.size(); ++b) {
    seen += counts_[b];
    if (seen >= rank) {
      s.p999 = std::min(bucket_top(b), max_);
      break;
    }
  }
  s.max = max_;
  s.mean = static_cast<double>(sum_) / static_cast<double>(count_);
  s.max_bits = bits_of_error(s.max);
  return s;
}

}  // namespace brdf::verify
