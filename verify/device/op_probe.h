// verify/device/op_probe.h — whether a device's + - * / and sqrt (and the comparisons exact-op mode's select
// chains rely on) give the C++ results bit for bit, in float or in half (fp16: float16_t against the C++
// target's brdf::half): measured once per run, at its start, on a fixed set of hard inputs. Exact-op mode
// (gen/passes/exact_op_pass.h) holds a device to the C++ bit for bit only where they do; elsewhere its backends are
// skipped, and the report says why.
#pragma once
#include <cstddef>
#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "spec/term.h"
#include "verify/device/vulkan_context.h"

namespace brdf::verify {

struct OpProbe {
  bool correctly_rounded = false;
  size_t inputs = 0;      // input pairs dispatched
  size_t mismatches = 0;  // results that differ from the C++ (any NaN matches any NaN)
  std::string summary;    // one line for people: what was checked, or the first difference
};

// The hard inputs: every pair of a set of special values (signed zeros, subnormals, FLT_MIN, FLT_MAX,
// infinities, NaN, values one ULP from 1), products and sums that are exact ties, subnormal results,
// and random bit patterns (a fixed seed). As pairs (a, b), in a fixed order.
std::vector<std::pair<float, float>> op_probe_inputs();
// The same for halves (each a half value, as a float): signed zeros, the least subnormal 2^-24 and the
// greatest, 2^-14, 65504, infinities, NaN, values one half ULP from 1; products that are exact ties at
// half's 11 bits, sums that tie (a ± half an ULP of a), subnormal products and quotients, sums of
// subnormals, and random half bit patterns.
std::vector<std::pair<float, float>> op_probe_half_inputs();

// Dispatches pinned (precise) GLSL computing a + b, a - b, a * b, a / b, sqrt(a), a < b, a <= b and
// a == b in |precision| (fp32: float on op_probe_inputs(), against IEEE float; fp16: float16_t on
// op_probe_half_inputs(), against brdf::half, ir::evaluate_half_streams) and compares each result bit for
// bit. Throws CompileError if the probe does not compile (a defect of brdfgen, not of the device), and
// std::invalid_argument for relaxed (no bits to agree on).
// |mutate| rewrites the probe's GLSL before it is compiled (fault injection in tests).
OpProbe probe_basic_ops(VulkanContext& ctx, spec::Precision precision = spec::Precision::Fp32,
                        const std::function<std::string(std::string)>& mutate = {});

}  // namespace brdf::verify
