// verify/device/op_probe.cpp — the probe kernels, their inputs and the comparison with the C++ (float or half).
#include "verify/device/op_probe.h"

#include <fmt/format.h>
#include <bit>
#include <cfloat>
#include <cmath>
#include <random>
#include <stdexcept>

#include "emit/emit.h"
#include "gen/ir/float_evaluator.h"
#include "gen/ir/half.h"
#include "gen/ir/half_evaluator.h"
#include "spec/dsl.h"
#include "verify/backends/kernel_source.h"
#include "verify/device/compute_harness.h"
#include "verify/device/shader_compiler.h"
#include "verify/run/reproducer.h"

namespace brdf::verify {
namespace {
using namespace brdf::dsl;

Float4 arithmetic(Float a, Float b) { return Float4(a + b, a - b, a * b, a / b); }
Float4 root_and_compares(Float a, Float b) {
  return Float4(sqrt(a), select(a < b, Float(1.0f), Float(0.0f)), select(a <= b, Float(1.0f), Float(0.0f)),
                select(a == b, Float(1.0f), Float(0.0f)));
}
constexpr const char* kOpNames[2][4] = {{"+", "-", "*", "/"}, {"sqrt", "<", "<=", "=="}};

bool same(float x, float y) {
  return std::bit_cast<uint32_t>(x) == std::bit_cast<uint32_t>(y) || (std::isnan(x) && std::isnan(y));
}

}  // namespace

std::vector<std::pair<float, float>> op_probe_inputs() {
  const float inf = INFINITY;
  const std::vector<float> specials{0.0f,
                                    -0.0f,
                                    1.0f,
                                    -1.0f,
                                    FLT_MIN,
                                    -FLT_MIN,
                                    0x1p-149f,
                                    -0x1p-149f,
                                    std::bit_cast<float>(0x00000c00u),
                                    std::bit_cast<float>(0x007fffffu),
                                    FLT_MAX,
                                    -FLT_MAX,
                                    inf,
                                    -inf,
                                    NAN,
                                    2.0f,
                                    3.0f,
                                    0.1f,
                                    1.0f / 3.0f,
                                    0x1.000002p0f,
                                    0x1.fffffep-1f,
                                    16777216.0f,
                                    0x1p-63f,
                                    0x1.8p64f};
  std::vector<std::pair<float, float>> out;
  for (float a : specials)
    for (float b : specials) out.emplace_back(a, b);
  // Exact ties: (1 + k 2^-12)(1 + j 2^-12) = 1 + (k + j) 2^-12 + kj 2^-24; 1 + 2^-24 and its neighbours.
  for (int k = 1; k <= 32; ++k)
    for (int j = 1; j <= 32; ++j) out.emplace_back(1.0f + k * 0x1p-12f, 1.0f + j * 0x1p-12f);
  std::mt19937 rng(20261218);
  std::uniform_int_distribution<uint32_t> bits;
  for (int i = 0; i < 1024; ++i) {
    const float a =
        std::ldexp(1.0f + static_cast<float>(bits(rng) >> 9) * 0x1p-23f, static_cast<int>(bits(rng) % 40) - 20);
    const float half_ulp = std::ldexp(1.0f, std::ilogb(a) - 24);
    out.emplace_back(a, half_ulp), out.emplace_back(a, -half_ulp), out.emplace_back(a, half_ulp * 1.5f);
  }
  // Subnormal results: products and quotients of small values, sums of subnormals.
  for (int i = 0; i < 1024; ++i) {
    // a, b in [2^-72, 2^-70): a·b and a / (b·2^140) are subnormal.
    const float a = std::bit_cast<float>(0x1b800000u + bits(rng) % 0x01000000u),
                b = std::bit_cast<float>(0x1b800000u + bits(rng) % 0x01000000u);
    out.emplace_back(a, b), out.emplace_back(a, std::ldexp(b, 140));
    out.emplace_back(std::bit_cast<float>(bits(rng) % 0x00800000u), std::bit_cast<float>(bits(rng) % 0x00800000u));
  }
  for (int i = 0; i < 4096; ++i) out.emplace_back(std::bit_cast<float>(bits(rng)), std::bit_cast<float>(bits(rng)));
  return out;
}

std::vector<std::pair<float, float>> op_probe_half_inputs() {
  const float inf = INFINITY;
  auto h = [](uint16_t bits) { return half_to_float(bits); };
  const std::vector<float> specials{0.0f,
                                    -0.0f,
                                    1.0f,
                                    -1.0f,
                                    0x1p-14f,
                                    -0x1p-14f,
                                    0x1p-24f,
                                    -0x1p-24f,
                                    h(0x0300),
                                    h(0x03ff),
                                    65504.0f,
                                    -65504.0f,
                                    inf,
                                    -inf,
                                    NAN,
                                    2.0f,
                                    3.0f,
                                    round_to_half(0.1f),
                                    round_to_half(1.0f / 3.0f),
                                    1.0f + 0x1p-10f,
                                    1.0f - 0x1p-11f,
                                    2048.0f,
                                    0x1p-8f,
                                    0x1.8p8f};
  std::vector<std::pair<float, float>> out;
  for (float a : specials)
    for (float b : specials) out.emplace_back(a, b);
  // Exact ties: (1 + k 2^-6)(1 + j 2^-6) = 1 + (k + j) 2^-6 + kj 2^-12, where half keeps 2^-10.
  for (int k = 1; k <= 32; ++k)
    for (int j = 1; j <= 32; ++j) out.emplace_back(1.0f + k * 0x1p-6f, 1.0f + j * 0x1p-6f);
  std::mt19937 rng(20261223);
  std::uniform_int_distribution<uint32_t> bits;
  for (int i = 0; i < 1024; ++i) {
    const float a =
        std::ldexp(1.0f + static_cast<float>(bits(rng) % 1024) * 0x1p-10f, static_cast<int>(bits(rng) % 20) - 10);
    const float half_ulp = std::ldexp(1.0f, std::ilogb(a) - 11);
    out.emplace_back(a, half_ulp), out.emplace_back(a, -half_ulp), out.emplace_back(a, half_ulp * 1.5f);
  }
  // Subnormal results: products and quotients of small values, sums of subnormals.
  for (int i = 0; i < 1024; ++i) {
    // a, b in [2^-12, 2^-11): a·b and a / (b·2^12) are subnormal (below 2^-14).
    const float a = h(static_cast<uint16_t>(0x0c00u + bits(rng) % 0x400u)),
                b = h(static_cast<uint16_t>(0x0c00u + bits(rng) % 0x400u));
    out.emplace_back(a, b), out.emplace_back(a, std::ldexp(b, 12));
    out.emplace_back(h(static_cast<uint16_t>(bits(rng) % 0x400u)), h(static_cast<uint16_t>(bits(rng) % 0x400u)));
  }
  for (int i = 0; i < 4096; ++i)
    out.emplace_back(h(static_cast<uint16_t>(bits(rng))), h(static_cast<uint16_t>(bits(rng))));
  return out;
}

OpProbe probe_basic_ops(VulkanContext& ctx, spec::Precision precision,
                        const std::function<std::string(std::string)>& mutate) {
  if (precision == spec::Precision::Relaxed)
    throw std::invalid_argument("the op probe has no relaxed form: relaxed operations have no one rounding");
  const bool half = precision == spec::Precision::Fp16;
  const char* type = half ? "half" : "float";
  ir::Module m;
  const uint32_t fns[2] = {
      dsl::trace_function(m, "ProbeArithmetic", {"a", "b"}, &arithmetic, ir::Origin::Term),
      dsl::trace_function(m, "ProbeRootAndCompares", {"a", "b"}, &root_and_compares, ir::Origin::Term)};
  const std::vector<std::pair<float, float>> pairs = half ? op_probe_half_inputs() : op_probe_inputs();
  std::vector<std::vector<float>> in(2);
  for (auto [a, b] : pairs) in[0].push_back(a), in[1].push_back(b);
  const size_t n = pairs.size();
  OpProbe probe;
  probe.inputs = n;
  ir::FloatEvaluator cpu(m);
  std::string first;
  std::vector<size_t> per_op(8, 0);
  for (int k = 0; k < 2; ++k) {
    const ir::Function& f = m.at(fns[k]);
    emit::EmitOptions o{emit::Target::Glsl, spec::Profile::Ue4, emit::Frame::Standalone, true};
    o.precision = precision;
    std::string library = emit::make_emitter(emit::Target::Glsl)->emit_file({&m, {fns[k]}, {nullptr}}, o);
    if (mutate) library = mutate(std::move(library));
    ComputeKernel kernel(ctx, compile_to_spirv(glsl_kernel(library, f, precision), ShaderLanguage::Glsl, f.name), 2, 4);
    const std::vector<std::vector<float>> gpu = kernel.run(in, n);
    const std::vector<std::vector<float>> want =
        half ? ir::evaluate_half_streams(m, fns[k], in, n) : ir::evaluate_float_streams(cpu, fns[k], in, n);
    for (int c = 0; c < 4; ++c)
      for (size_t i = 0; i < n; ++i) {
        if (same(gpu[c][i], want[c][i])) continue;
        ++probe.mismatches, ++per_op[k * 4 + c];
        if (first.empty())
          first = fmt::format("{}({}, {}) = {}, C++ {} {}", kOpNames[k][c], hex_and_decimal(in[0][i]),
                              hex_and_decimal(in[1][i]), hex_and_decimal(gpu[c][i]), type, hex_and_decimal(want[c][i]));
      }
  }
  probe.correctly_rounded = probe.mismatches == 0;
  if (probe.correctly_rounded) {
    probe.summary = fmt::format("+ - * / sqrt < <= == give the C++ {} results bit for bit on {} hard inputs", type, n);
  } else {
    std::string ops;
    for (size_t q = 0; q < per_op.size(); ++q)
      if (per_op[q])
        ops += fmt::format("{}{} ({} of {})", ops.empty() ? "" : ", ", kOpNames[q / 4][q % 4], per_op[q], n);
    probe.summary = fmt::format("not correctly rounded: {} differ from C++ {}; first: {}", ops, type, first);
  }
  return probe;
}

}  // namespace brdf::verify
