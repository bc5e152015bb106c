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

  // One member per op of ops.def that ir::Evaluator reaches through an Ops member (|eval| map, compare,
  // select, constant), defined in interval_lanes.cpp: a straight-line loop for the correctly rounded fp32
  // ops, the scalar op lane by lane for the others.
#define BRDF_INTERVAL_LANES_map(member, arity) BRDF_INTERVAL_LANES_OP##arity(member)
#define BRDF_INTERVAL_LANES_OP1(member) T member(const T& a) const;
#define BRDF_INTERVAL_LANES_OP2(member) T member(const T& a, const T& b) const;
#define BRDF_INTERVAL_LANES_OP3(member) T member(const T& a, const T& b, const T& c) const;
#define BRDF_INTERVAL_LANES_compare(member, arity) B member(const T& a, const T& b) const;
#define BRDF_INTERVAL_LANES_swapped(member, arity)
#define BRDF_INTERVAL_LANES_select(member, arity) T member(const B& c, const T& a, const T& b) const;
#define BRDF_INTERVAL_LANES_constant(member, arity) \
  T member(float v) const;                          \
  B bool_##member(bool v) const;
#define BRDF_INTERVAL_LANES_own(member, arity)
#define BRDF_OP(name, token, prec, arity, flags, eval, member) BRDF_INTERVAL_LANES_##eval(member, arity)
#include "gen/ir/ops.def"
#undef BRDF_OP
#undef BRDF_INTERVAL_LANES_own
#undef BRDF_INTERVAL_LANES_constant
#undef BRDF_INTERVAL_LANES_select
#undef BRDF_INTERVAL_LANES_swapped
#undef BRDF_INTERVAL_LANES_compare
#undef BRDF_INTERVAL_LANES_OP3
#undef BRDF_INTERVAL_LANES_OP2
#undef BRDF_INTERVAL_LANES_OP1
#undef BRDF_INTERVAL_LANES_map
  // Not an op: how Normalize forms a component from the squared length (see ir::Evaluator).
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
