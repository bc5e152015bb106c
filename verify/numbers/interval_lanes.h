// verify/numbers/interval_lanes.h — the Vulkan acceptance intervals (verify/numbers/vulkan_interval.h) over many
// samples at once. IntervalLanes is an Ops policy of ir::Evaluator whose value holds kLanes intervals as structure of
// arrays; it gives, lane for lane and bit for bit, what VulkanIntervalOps gives (tested by
// tests/verify/numbers/interval_lanes_test.cpp and batch_evaluation_test.cpp). The correctly rounded fp32 ops
// (+ - *, neg, abs, min, max, clamp, saturate), which are most of every term, are straight-line loops
// over the lanes, so the compiler vectorizes them; every other op, and every op of the fp16 table, calls
// the scalar op lane by lane.
#pragma once
#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "gen/ir/module.h"
#include "verify/numbers/vulkan_interval.h"

namespace brdf::verify {

struct IntervalLanes {
  static constexpr size_t kLanes = 32;
  struct T {
    std::array<float, kLanes> lo, hi;
    std::array<int32_t, kLanes> any;  // nonzero: FloatInterval::any (then lo and hi are as the scalar op left them)
  };
  using B = std::array<IntervalBool, kLanes>;

  VulkanIntervalOps scalar;  // the table (fp16) and denormal flushing; the ops of the lanes that are not loops

  static FloatInterval get(const T& a, size_t i) { return {a.lo[i], a.hi[i], a.any[i] != 0}; }
  static void set(T& r, size_t i, const FloatInterval& v) { r.lo[i] = v.lo, r.hi[i] = v.hi, r.any[i] = v.any; }

  T constant(float v) const;
  B bool_constant(bool v) const;

  T neg(const T& a) const;
  T add(const T& a, const T& b) const;
  T sub(const T& a, const T& b) const;
  T mul(const T& a, const T& b) const;
  T div(const T& a, const T& b) const;

  B lt(const T& a, const T& b) const;
  B le(const T& a, const T& b) const;
  B eq(const T& a, const T& b) const;
  B ne(const T& a, const T& b) const;
  T select(const B& c, const T& a, const T& b) const;

  T min(const T& a, const T& b) const;
  T max(const T& a, const T& b) const;
  T clamp(const T& x, const T& lo, const T& hi) const;
  T saturate(const T& a) const;
  T abs(const T& a) const;

  T sqrt(const T& a) const;
  T rsqrt(const T& a) const;
  T rcp(const T& a) const;
  T pow(const T& a, const T& b) const;
  T exp(const T& a) const;
  T exp2(const T& a) const;
  T log(const T& a) const;
  T log2(const T& a) const;
  T lerp(const T& a, const T& b, const T& t) const;
  T normalize_component(const T& x, const T& dot) const;
};

// The acceptance interval of every result component of function |fn| for elements [begin, end) of
// structure-of-arrays float inputs (one stream per parameter component), written into |out|, which
// already holds one stream per result component of at least |end| elements (disjoint ranges may be
// filled concurrently). The graph is interpreted once per IntervalLanes::kLanes samples.
void evaluate_intervals(const ir::Module& m, uint32_t fn, const VulkanIntervalOps& ops,
                        const std::vector<std::vector<float>>& inputs, size_t begin, size_t end,
                        std::vector<std::vector<FloatInterval>>& out);

}  // namespace brdf::verify
