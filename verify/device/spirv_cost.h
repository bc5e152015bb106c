// verify/device/spirv_cost.h — a static cost of a SPIR-V module's floating-point work, for the report's
// error-against-cost charts (issue 13 item 2): every float operation weighted by what it costs a GPU, in
// full-rate ALU operations, per component. The table (a documented estimate, not a measurement):
//   1  OpFAdd, OpFSub, OpFMul, OpFNegate, OpVectorTimesScalar, the float compares (OpFOrd*, OpFUnord*),
//      OpSelect of a float, GLSL.std.450 FAbs, FSign, FMin, FMax, NMin, NMax, Fma, Floor, Ceil, Fract
//   2  FClamp, NClamp, FMix, Step (two ALU operations each)
//   4  OpFDiv (a reciprocal on the transcendental unit, quarter rate, and a product), Sqrt, InverseSqrt,
//      Exp2, Log2 (quarter-rate transcendental-unit operations on current GPUs)
//   5  Exp, Log (a product, then Exp2 / Log2)
//   9  Pow (Log2, a product, Exp2)
//   OpDot of n components: 2n − 1; Length: 2n − 1 + 4; Normalize: 2n − 1 + 4 + n
// Integer work (buffer indexing), loads, stores and control flow are not counted: every kernel of the same
// shape has the same, and they are not the term's.
#pragma once
#include <cstdint>
#include <vector>

namespace brdf::verify {

struct SpirvCost {
  double weighted = 0;          // Σ weight × components
  uint64_t operations = 0;      // float operations counted (per component), unweighted
  uint64_t transcendental = 0;  // of which on the transcendental unit (weight ≥ 4), per component
};

// Walks the word stream. Throws CompileError (shader_compiler.h) on a truncated or malformed stream.
SpirvCost spirv_cost(const std::vector<uint32_t>& words);

}  // namespace brdf::verify
