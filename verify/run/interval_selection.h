// verify/run/interval_selection.h — which samples of a term need their Vulkan acceptance interval, and those
// intervals. A pinned result equal to the C++ bit for bit, or an as-shipped one within the budget of it,
// passes its check whatever the interval is, provided the C++ equals the IEEE evaluation of the term's
// operations: each of those is correctly rounded, or within 1 ULP for libm's exp2, log2 and pow, so inside
// every Vulkan per-operation bound, and the C++ value is itself an allowed result
// (tests/verify/interval_premise_test.cpp checks that for every term).
#pragma once
#include <cstddef>
#include <cstdint>
#include <vector>

#include "gen/ir/module.h"
#include "verify/numbers/vulkan_interval.h"

namespace brdf::verify {

// Every this many samples gets its interval whatever the backends gave, so the derived-bound column
// describes the whole input set and not only the samples where some backend disagreed with the C++.
inline constexpr size_t kIntervalStride = 64;

// Per sample, 1 where the interval can decide something: a GPU result (gpu[v]) farther than slack[v] ULPs
// from the C++ (the term's budget, for an as-shipped variant), a pinned one (slack 0) that is neither the
// C++ value nor between it and the correctly rounded exact value, a C++ value that is not |own| (its
// operations' IEEE value), and every kIntervalStride-th sample. Between the two passes: the interval
// holds the C++ value (above) and the exact value (interval arithmetic encloses it at every operation,
// and the interval's ends are floats, so they hold its rounding too), and it is every float between its
// ends (interval_premise_test checks both for every term). A batch that appears twice with the same slack
// (variants with the same results) is read once.
std::vector<char> samples_needing_intervals(const std::vector<const std::vector<std::vector<float>>*>& gpu,
                                            const std::vector<uint32_t>& slack,
                                            const std::vector<std::vector<float>>& cpp,
                                            const std::vector<std::vector<float>>& own,
                                            const std::vector<std::vector<float>>& exact, size_t n);

// The acceptance interval of every result component of the first |n| samples, on every core (verify/parallel.h).
// |ops|: the precision's table (precision_rules.h's interval_ops); fp32 by default.
std::vector<std::vector<FloatInterval>> intervals(const ir::Module& m, uint32_t fn,
                                                  const std::vector<std::vector<float>>& inputs, size_t n,
                                                  const VulkanIntervalOps& ops = {});

// The same for the samples |need| marks only; the others keep a default interval that nothing reads.
std::vector<std::vector<FloatInterval>> intervals_where(const ir::Module& m, uint32_t fn,
                                                        const std::vector<std::vector<float>>& inputs,
                                                        const std::vector<char>& need,
                                                        const VulkanIntervalOps& ops = {});

}  // namespace brdf::verify
