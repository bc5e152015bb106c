// verify/run/backend_scan.cpp — the checks and one pass over a batch collecting their statistics.
#include "verify/run/backend_scan.h"

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <stdexcept>

#include "verify/numbers/ulp.h"

namespace brdf::verify {

std::string_view to_string(Check c) {
  switch (c) {
    case Check::Interval: return "interval";
    case Check::Budget: return "budget";
    case Check::Ieee: return "ieee";
    case Check::Exact: return "exact";
  }
  return "?";
}

uint64_t derived_bound(const FloatInterval& iv, float cpp, bool half) {
  return iv.any ? 0 : std::max(ulp_distance(cpp, iv.lo, half), ulp_distance(cpp, iv.hi, half));
}

namespace {
bool component_fails(Check check, uint32_t budget, float got, float cpp, const FloatInterval& allowed, uint64_t bound,
                     bool half) {
  if (allowed.any) return false;
  switch (check) {
    case Check::Interval: return !allowed.contains(got);
    case Check::Budget: return ulp_distance(got, cpp, half) > budget + bound;
    case Check::Ieee: return std::bit_cast<uint32_t>(got) != std::bit_cast<uint32_t>(cpp);
    case Check::Exact: return !same_or_both_nan(got, cpp);
  }
  return true;
}
}  // namespace

bool same_or_both_nan(float a, float b) {
  return std::bit_cast<uint32_t>(a) == std::bit_cast<uint32_t>(b) || (std::isnan(a) && std::isnan(b));
}

void scan_exact(const std::vector<std::vector<float>>& got, const std::vector<std::vector<float>>& want, size_t n,
                size_t max_failures, ScanResult& r, const std::vector<InputClass>* classes) {
  r.failures = 0, r.failing.clear(), r.bound_ulp = 0, r.beyond_bound = 0, r.failures_by_class = {};
  for (size_t i = 0; i < n; ++i) {
    bool fails = false;
    for (size_t c = 0; c < got.size(); ++c) fails = fails || !same_or_both_nan(got[c][i], want[c][i]);
    if (!fails) continue;
    ++r.failures;
    ++of(r.failures_by_class, classes ? (*classes)[i] : InputClass::InDomain);
    if (r.failing.size() < max_failures) r.failing.push_back(i);
  }
}

bool sample_fails(Check check, uint32_t budget, std::span<const float> got, std::span<const float> cpp,
                  std::span<const FloatInterval> allowed, bool half) {
  for (size_t c = 0; c < got.size(); ++c)
    if (component_fails(check, budget, got[c], cpp[c], allowed[c], derived_bound(allowed[c], cpp[c], half), half))
      return true;
  return false;
}

void derive_bounds(const std::vector<std::vector<FloatInterval>>& allowed, const std::vector<std::vector<float>>& cpp,
                   size_t n, std::vector<std::vector<uint64_t>>& bound, std::vector<char>& defined,
                   const std::vector<char>* computed, const std::vector<std::vector<float>>* exact, bool half) {
  bound.resize(cpp.size());
  for (std::vector<uint64_t>& b : bound) b.assign(n, 0);  // (in place, not copies of one zeroed vector)
  defined.assign(n, 1);
  for (size_t c = 0; c < cpp.size(); ++c)
    for (size_t i = 0; i < n; ++i) {
      if (computed && !(*computed)[i]) {
        if (std::isnan(cpp[c][i]) || std::isnan((*exact)[c][i])) defined[i] = 0;
        continue;
      }
      bound[c][i] = derived_bound(allowed[c][i], cpp[c][i], half);
      if (allowed[c][i].any) defined[i] = 0;
    }
}

namespace {
// The checks of scan_backend for one check (a template parameter: the switch leaves the loop), over the
// samples with an interval (the others pass: backend_scan.h).
template <Check kCheck, bool kHalf>
void checks_with(uint32_t budget, const std::vector<std::vector<float>>& got, const ScanReference& ref,
                 size_t max_failures, ScanResult& r) {
  const size_t width = got.size();
  // Raw pointers per component, read once: the loops below run for every result of every backend.
  std::array<const float*, 4> g{}, cpp{};
  std::array<const FloatInterval*, 4> allowed{};
  std::array<const uint64_t*, 4> bound{};
  for (size_t c = 0; c < width; ++c) {
    g[c] = got[c].data(), cpp[c] = (*ref.cpp)[c].data();
    allowed[c] = (*ref.allowed)[c].data(), bound[c] = (*ref.bound)[c].data();
  }
  const char* defined_of = ref.defined->data();
  const char* computed_of = ref.computed ? ref.computed->data() : nullptr;
  const InputClass* class_of = ref.classes ? ref.classes->data() : nullptr;
  const char* outside_of = kCheck == Check::Budget && ref.outside_domain ? ref.outside_domain->data() : nullptr;
  uint64_t bound_ulp = 0, beyond = 0;
  for (size_t i = 0; i < ref.n; ++i) {
    if (computed_of && !computed_of[i]) continue;
    bool fails = false;
    const bool defined = defined_of[i] != 0;
    for (size_t c = 0; c < width; ++c) {
      const float x = g[c][i], y = cpp[c][i];
      const uint64_t b = bound[c][i];
      fails = fails || component_fails(kCheck, budget, x, y, allowed[c][i], b, kHalf);
      if (defined) {
        bound_ulp = std::max(bound_ulp, b);
        const uint64_t d = ulp_distance(x, y, kHalf);
        if (kCheck == Check::Budget && d > b) beyond = std::max(beyond, d - b);
      }
    }
    if (fails && outside_of && outside_of[i]) {
      ++r.outside_domain;
      if (r.outside_failing.size() < max_failures) r.outside_failing.push_back(i);
    } else if (fails) {
      ++r.failures;
      ++of(r.failures_by_class, class_of ? class_of[i] : InputClass::InDomain);
      if (r.failing.size() < max_failures) r.failing.push_back(i);
    }
  }
  r.bound_ulp = bound_ulp, r.beyond_bound = beyond;
}
}  // namespace

void scan_checks(Check check, uint32_t budget, const std::vector<std::vector<float>>& got, const ScanReference& ref,
                 size_t max_failures, ScanResult& r) {
  if (got.size() > 4) throw std::invalid_argument("scan_backend: more than 4 result components");
  r.failures = 0, r.failing.clear(), r.failures_by_class = {};
  r.outside_domain = 0, r.outside_failing.clear();
  switch (check) {
    case Check::Interval:
      return ref.half_ulps ? checks_with<Check::Interval, true>(budget, got, ref, max_failures, r)
                           : checks_with<Check::Interval, false>(budget, got, ref, max_failures, r);
    case Check::Budget:
      return ref.half_ulps ? checks_with<Check::Budget, true>(budget, got, ref, max_failures, r)
                           : checks_with<Check::Budget, false>(budget, got, ref, max_failures, r);
    case Check::Ieee:
      return ref.half_ulps ? checks_with<Check::Ieee, true>(budget, got, ref, max_failures, r)
                           : checks_with<Check::Ieee, false>(budget, got, ref, max_failures, r);
    case Check::Exact: return scan_exact(got, *ref.cpp, ref.n, max_failures, r, ref.classes);
  }
  throw std::invalid_argument("scan_backend: unknown check");
}

namespace {
template <bool kHalf>
void statistics_with(const std::vector<std::vector<float>>& got, const ScanReference& ref, ScanResult& r) {
  if (got.size() > 4) throw std::invalid_argument("scan_backend: more than 4 result components");
  ByClass<UlpStats> to_cpp, to_exact;
  const size_t width = got.size();
  std::array<const float*, 4> g{}, cpp{}, exact{};
  for (size_t c = 0; c < width; ++c)
    g[c] = got[c].data(), cpp[c] = (*ref.cpp)[c].data(), exact[c] = (*ref.exact)[c].data();
  const char* defined_of = ref.defined->data();
  const InputClass* class_of = ref.classes ? ref.classes->data() : nullptr;
  ByClass<uint64_t> worst{}, defined_count{};
  ByClass<size_t> worst_index{SIZE_MAX, SIZE_MAX};
  for (size_t i = 0; i < ref.n; ++i) {
    if (!defined_of[i]) continue;
    const size_t k = class_of ? static_cast<size_t>(class_of[i]) : 0;
    ++defined_count[k];
    for (size_t c = 0; c < width; ++c) {
      const float x = g[c][i];
      const uint64_t d_cpp = ulp_distance(x, cpp[c][i], kHalf), d_exact = ulp_distance(x, exact[c][i], kHalf);
      to_cpp[k].add(d_cpp);
      to_exact[k].add(d_exact);
      if (d_exact > worst[k] || worst_index[k] == SIZE_MAX) worst[k] = d_exact, worst_index[k] = i;
    }
  }
  for (size_t k = 0; k < kInputClasses; ++k) {
    r.defined[k] = defined_count[k];
    r.worst_to_exact[k] = worst[k], r.worst_index[k] = worst_index[k];
    r.to_cpp[k] = to_cpp[k].summary();
    r.to_exact[k] = to_exact[k].summary();
    if (!ref.keep_histograms) continue;
    r.cpp_stats[k] = std::make_shared<const UlpStats>(to_cpp[k]);
    r.exact_stats[k] = std::make_shared<const UlpStats>(to_exact[k]);
  }
}

}  // namespace

void scan_statistics(const std::vector<std::vector<float>>& got, const ScanReference& ref, ScanResult& r) {
  return ref.half_ulps ? statistics_with<true>(got, ref, r) : statistics_with<false>(got, ref, r);
}

ScanResult scan_backend(Check check, uint32_t budget, const std::vector<std::vector<float>>& got,
                        const ScanReference& ref, size_t max_failures) {
  ScanResult r;
  scan_checks(check, budget, got, ref, max_failures, r);
  scan_statistics(got, ref, r);
  return r;
}

}  // namespace brdf::verify
