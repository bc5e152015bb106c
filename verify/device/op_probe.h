// verify/device/op_probe.h — whether a device's + - * / and sqrt (and the comparisons exact-op mode's select
// chains rely on) give the C++ float results bit for bit: measured once per run, at its start, on a
// fixed set of hard inputs. Exact-op mode (gen/passes/exact_op_pass.h) holds a device to the C++ bit for
// bit only where they do; elsewhere its backends are skipped, and the report says why.
#pragma once
#include <cstddef>
#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "verify/device/vulkan_context.h"

namespace brdf::verify {

struct OpProbe {
  bool correctly_rounded = false;
  size_t inputs = 0;      // input pairs dispatched
  size_t mismatches = 0;  // results that differ from C++ float (any NaN matches any NaN)
  std::string summary;    // one line for people: what was checked, or the first difference
};

// The hard inputs: every pair of a set of special values (signed zeros, subnormals, FLT_MIN, FLT_MAX,
// infinities, NaN, values one ULP from 1), products and sums that are exact ties, subnormal results,
// and random bit patterns (a fixed seed). As pairs (a, b), in a fixed order.
std::vector<std::pair<float, float>> op_probe_inputs();

// Dispatches pinned (precise) GLSL computing a + b, a - b, a * b, a / b, sqrt(a), a < b, a <= b and
// a == b on op_probe_inputs() and compares each with C++ float. Throws CompileError if the probe does
// not compile (a defect of brdfgen, not of the device).
// |mutate| rewrites the probe's GLSL before it is compiled (fault injection in tests).
OpProbe probe_basic_ops(VulkanContext& ctx, const std::function<std::string(std::string)>& mutate = {});

}  // namespace brdf::verify
