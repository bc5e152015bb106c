// verify/run/backend_scan.h — one backend's outputs for one term held against the C++, the exact values and
// the acceptance intervals: the pass/fail rule of each check, and the statistics of a whole batch.
#pragma once
#include <cstddef>
#include <cstdint>
#include <memory>
#include <span>
#include <string_view>
#include <vector>

#include "verify/numbers/ulp_stats.h"
#include "verify/numbers/vulkan_interval.h"

namespace brdf::verify {

// interval (pinned GPU): inside the Vulkan interval. budget (as shipped GPU): no farther from the C++
// than the derived bound plus the term's budget (legal rewriting is not covered by the interval). ieee
// (the C++): bit for bit with the IEEE semantics of its own operations. exact (exact-op mode): bit for
// bit with the C++ of the same exact-op emission on every sample, any NaN matching any NaN.
enum class Check : uint8_t { Interval, Budget, Ieee, Exact };
std::string_view to_string(Check c);

// How far from the C++ value the Vulkan rules let a result lie: the farther end of the interval, in ULPs
// (0 when any result is allowed); half ULPs when |half| (fp16 and relaxed runs).
uint64_t derived_bound(const FloatInterval& iv, float cpp, bool half = false);

// Whether one sample fails: |got|, |cpp| and |allowed| hold one entry per result component; a component
// where any result is allowed never fails.
bool sample_fails(Check check, uint32_t budget, std::span<const float> got, std::span<const float> cpp,
                  std::span<const FloatInterval> allowed, bool half = false);

// Everything a batch is checked against, one stream per result component. A run evaluates intervals only
// where they can matter (see interval_selection.h): |computed| marks those samples; elsewhere every pinned
// GPU result equals the C++ value bit for bit, every as-shipped one is within the budget of it, and the
// C++ equals the IEEE semantics of its own operations, each within its Vulkan per-operation bound, so
// every check passes there without the interval.
struct ScanReference {
  size_t n = 0;
  const std::vector<std::vector<float>>* cpp = nullptr;    // the reference of the check (C++ or IEEE own)
  const std::vector<std::vector<float>>* exact = nullptr;  // correctly rounded exact values
  const std::vector<std::vector<FloatInterval>>* allowed = nullptr;
  const std::vector<std::vector<uint64_t>>* bound = nullptr;  // derived_bound per sample, from the C++
  const std::vector<char>* defined = nullptr;                 // per sample (see derive_bounds)
  const std::vector<char>* computed = nullptr;                // per sample: the interval exists (null: all)
  const std::vector<InputClass>* classes = nullptr;           // per sample (null: all in-domain)
  bool keep_histograms = false;  // scan_statistics keeps its histograms (a run streamed in chunks merges them)
  // Per sample: some input lies outside its parameter's declared domain (null: none does). The budget
  // check is not held there: legal rewriting (real-arithmetic identities a compiler may use without
  // `precise`) is bounded by nothing, and a term promises its results only over its domain. A sample that
  // fails the budget there is counted in ScanResult::outside_domain, not as a failure.
  const std::vector<char>* outside_domain = nullptr;
  // ULPs are counted on the half grid (fp16 and relaxed runs: ulp.h's half_ulp_distance), budgets too.
  bool half_ulps = false;
};

// The statistics are split by input class (ulp_stats.h); the checks count every sample.
struct ScanResult {
  size_t failures = 0;
  ByClass<size_t> failures_by_class{};
  ByClass<size_t> defined{};
  ByClass<UlpSummary> to_cpp, to_exact;                             // over defined samples
  ByClass<std::shared_ptr<const UlpStats>> cpp_stats, exact_stats;  // their histograms (keep_histograms)
  std::vector<size_t> failing;                                      // the first max_failures failing samples
  ByClass<uint64_t> worst_to_exact{};                               // the defined sample farthest from the exact value
  ByClass<size_t> worst_index{SIZE_MAX, SIZE_MAX};                  //   (SIZE_MAX: no defined sample)
  uint64_t bound_ulp = 0;               // the largest derived bound over defined samples with an interval
  uint64_t beyond_bound = 0;            // budget: the most ULPs a result went past the derived bound (with an
                                        //   interval; without one it was within the budget of the C++)
  size_t outside_domain = 0;            // budget: samples outside the domain that would fail it (ScanReference)
  std::vector<size_t> outside_failing;  //   the first max_failures of them
};

// The per-sample derived bounds and definedness of a batch, for ScanReference. A sample with an interval
// is defined when no component is "any". Without one (|computed| says which; null: all have one) it is
// defined when no component's exact or C++ value is NaN, and its bound is 0 (not known).
void derive_bounds(const std::vector<std::vector<FloatInterval>>& allowed, const std::vector<std::vector<float>>& cpp,
                   size_t n, std::vector<std::vector<uint64_t>>& bound, std::vector<char>& defined,
                   const std::vector<char>* computed = nullptr, const std::vector<std::vector<float>>* exact = nullptr,
                   bool half = false);

// The exact check: sets failures and failing, over all |n| samples (no interval is needed).
void scan_exact(const std::vector<std::vector<float>>& got, const std::vector<std::vector<float>>& want, size_t n,
                size_t max_failures, ScanResult& r, const std::vector<InputClass>* classes = nullptr);
// Whether two results are the same bits, or both NaN.
bool same_or_both_nan(float a, float b);

ScanResult scan_backend(Check check, uint32_t budget, const std::vector<std::vector<float>>& got,
                        const ScanReference& ref, size_t max_failures);

// The two halves of scan_backend, for a batch that is judged under more than one check or whose
// statistics are known otherwise (a batch equal to the C++ bit for bit has the C++'s distances to the
// exact value and none to the C++). scan_checks sets failures, failing, bound_ulp and beyond_bound;
// scan_statistics sets defined, to_cpp, to_exact, worst_to_exact and worst_index.
void scan_checks(Check check, uint32_t budget, const std::vector<std::vector<float>>& got, const ScanReference& ref,
                 size_t max_failures, ScanResult& r);
void scan_statistics(const std::vector<std::vector<float>>& got, const ScanReference& ref, ScanResult& r);

}  // namespace brdf::verify
