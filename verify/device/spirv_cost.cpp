// verify/device/spirv_cost.cpp — the weighted float-operation count of spirv_cost.h.
#include "verify/device/spirv_cost.h"

#include <algorithm>
#include <string>
#include <string_view>
#include <unordered_map>
#include <unordered_set>

#include "verify/device/shader_compiler.h"

namespace brdf::verify {
namespace {

// SPIR-V opcodes (the unified spec's numbers) and GLSL.std.450 instruction numbers this walk reads.
enum : uint32_t {
  kOpExtInstImport = 11,
  kOpExtInst = 12,
  kOpTypeBool = 20,
  kOpTypeFloat = 22,
  kOpTypeVector = 23,
  kOpFNegate = 127,
  kOpFAdd = 129,
  kOpFSub = 131,
  kOpFMul = 133,
  kOpFDiv = 136,
  kOpVectorTimesScalar = 142,
  kOpDot = 148,
  kOpSelect = 169,
  kOpFOrdEqual = 180,
  kOpFUnordGreaterThanEqual = 191,
};

double ext_weight(uint32_t inst, uint32_t n) {
  switch (inst) {
    case 4:
    case 5:
    case 8:
    case 9:
    case 10:
    case 37:
    case 40:
    case 50:
    case 79:
    case 80: return 1;  // FAbs FSign Floor Ceil Fract FMin FMax Fma NMin NMax
    case 43:
    case 46:
    case 48:
    case 81: return 2;  // FClamp FMix Step NClamp
    case 29:
    case 30:
    case 31:
    case 32: return 4;  // Exp2 Log2 Sqrt InverseSqrt
    case 27:
    case 28: return 5;                          // Exp Log
    case 26: return 9;                          // Pow
    case 66: return (2.0 * n - 1 + 4) / n;      // Length (of an n-vector: counted once, n = operand width)
    case 69: return (2.0 * n - 1 + 4 + n) / n;  // Normalize (result width n)
    default: return 0;
  }
}

}  // namespace

SpirvCost spirv_cost(const std::vector<uint32_t>& words) {
  if (words.size() < 5) throw CompileError("SPIR-V: truncated header");
  std::unordered_map<uint32_t, uint32_t> float_width;  // type id → components, for float scalar and vector types
  std::unordered_set<uint32_t> bools, glsl_std;
  std::unordered_map<uint32_t, uint32_t> width_of;  // value id → components of its float type
  SpirvCost c;
  auto add = [&](double weight, uint32_t components) {
    c.weighted += weight * components;
    c.operations += components;
    if (weight >= 4) c.transcendental += components;
  };
  for (size_t at = 5; at < words.size();) {
    const uint32_t op = words[at] & 0xffff, count = words[at] >> 16;
    if (count == 0 || at + count > words.size()) throw CompileError("SPIR-V: malformed instruction stream");
    const uint32_t* w = &words[at];
    if (op == kOpTypeFloat) float_width[w[1]] = 1;
    if (op == kOpTypeBool) bools.insert(w[1]);
    if (op == kOpTypeVector && float_width.count(w[2])) float_width[w[1]] = w[3];
    if (op == kOpTypeVector && bools.count(w[2])) bools.insert(w[1]);
    if (op == kOpExtInstImport) {
      const char* name = reinterpret_cast<const char*>(w + 2);
      if (std::string_view(name, std::min<size_t>(std::char_traits<char>::length(name), (count - 2) * 4)) ==
          "GLSL.std.450")
        glsl_std.insert(w[1]);
    }
    // Instructions with a result type and id: remember float widths; count the float operations.
    const auto fw = count >= 3 ? float_width.find(w[1]) : float_width.end();
    if (fw != float_width.end()) width_of[w[2]] = fw->second;
    const uint32_t n = fw != float_width.end() ? fw->second : 0;
    switch (op) {
      case kOpFNegate:
      case kOpFAdd:
      case kOpFSub:
      case kOpFMul:
      case kOpVectorTimesScalar: add(1, n); break;
      case kOpFDiv: add(4, n); break;
      case kOpSelect:
        if (n) add(1, n);
        break;
      case kOpDot: {
        const uint32_t m = width_of.count(w[3]) ? width_of[w[3]] : 1;
        c.weighted += 2.0 * m - 1, c.operations += 2 * m - 1;
        break;
      }
      case kOpExtInst:
        if (glsl_std.count(w[3]) && n) {
          const uint32_t inst = w[4];
          const uint32_t m = inst == 66 && width_of.count(w[5]) ? width_of[w[5]] : n;  // Length: its operand's width
          add(ext_weight(inst, m), inst == 66 ? m : n);
        }
        break;
      default:
        if (op >= kOpFOrdEqual && op <= kOpFUnordGreaterThanEqual && width_of.count(w[3])) add(1, width_of[w[3]]);
    }
    at += count;
  }
  return c;
}

}  // namespace brdf::verify
