// verify/backend_scan.cpp — the checks and one pass over a batch collecting their statistics.
#include "verify/backend_scan.h"

#include <algorithm>
#include <bit>
#include <cmath>

#include "verify/ulp.h"

namespace brdf::verify {

std::string_view to_string(Check c) {
  switch (c) {
    case Check::Interval: return "interval";
    case Check::Budget: return "budget";
    case Check::Ieee: return "ieee";
  }
  return "?";
}

uint64_t derived_bound(const FloatInterval& iv, float cpp) {
  return iv.any ? 0 : std::max(ulp_distance(cpp, iv.lo), ulp_distance(cpp, iv.hi));
}

namespace {
bool component_fails(Check check, uint32_t budget, float got, float cpp, const FloatInterval& allowed, uint64_t bound) {
  if (allowed.any) return false;
  switch (check) {
    case Check::Interval: return !allowed.contains(got);
    case Check::Budget: return ulp_distance(got, cpp) > budget + bound;
    case Check::Ieee: return std::bit_cast<uint32_t>(got) != std::bit_cast<uint32_t>(cpp);
  }
  return true;
}
}  // namespace

bool sample_fails(Check check, uint32_t budget, std::span<const float> got, std::span<const float> cpp,
                  std::span<const FloatInterval> allowed) {
  for (size_t c = 0; c < got.size(); ++c)
    if (component_fails(check, budget, got[c], cpp[c], allowed[c], derived_bound(allowed[c], cpp[c]))) return true;
  return false;
}

void derive_bounds(const std::vector<std::vector<FloatInterval>>& allowed, const std::vector<std::vector<float>>& cpp,
                   size_t n, std::vector<std::vector<uint64_t>>& bound, std::vector<char>& defined,
                   const std::vector<char>* computed, const std::vector<std::vector<float>>* exact) {
  bound.assign(cpp.size(), std::vector<uint64_t>(n));
  defined.assign(n, 1);
  for (size_t c = 0; c < cpp.size(); ++c)
    for (size_t i = 0; i < n; ++i) {
      if (computed && !(*computed)[i]) {
        if (std::isnan(cpp[c][i]) || std::isnan((*exact)[c][i])) defined[i] = 0;
        continue;
      }
      bound[c][i] = derived_bound(allowed[c][i], cpp[c][i]);
      if (allowed[c][i].any) defined[i] = 0;
    }
}

ScanResult scan_backend(Check check, uint32_t budget, const std::vector<std::vector<float>>& got,
                        const ScanReference& ref, size_t max_failures) {
  ScanResult r;
  UlpStats to_cpp, to_exact;
  const size_t width = got.size();
  const auto& cpp = *ref.cpp;
  const auto& exact = *ref.exact;
  const auto& allowed = *ref.allowed;
  const auto& bound = *ref.bound;
  for (size_t i = 0; i < ref.n; ++i) {
    bool fails = false;
    const bool defined = (*ref.defined)[i] != 0;
    const bool computed = !ref.computed || (*ref.computed)[i];
    if (defined) ++r.defined;
    for (size_t c = 0; c < width; ++c) {
      const float g = got[c][i];
      fails = fails || (computed && component_fails(check, budget, g, cpp[c][i], allowed[c][i], bound[c][i]));
      if (!defined) continue;
      const uint64_t d_cpp = ulp_distance(g, cpp[c][i]), d_exact = ulp_distance(g, exact[c][i]);
      to_cpp.add(d_cpp);
      to_exact.add(d_exact);
      if (d_exact > r.worst_to_exact || r.worst_index == SIZE_MAX) r.worst_to_exact = d_exact, r.worst_index = i;
      r.bound_ulp = std::max(r.bound_ulp, bound[c][i]);
      if (check == Check::Budget && computed && d_cpp > bound[c][i])
        r.beyond_bound = std::max(r.beyond_bound, d_cpp - bound[c][i]);
    }
    if (fails) {
      ++r.failures;
      if (r.failing.size() < max_failures) r.failing.push_back(i);
    }
  }
  r.to_cpp = to_cpp.summary();
  r.to_exact = to_exact.summary();
  return r;
}

}  // namespace brdf::verify
