// tests/support/precision_kernel.h — a compute shader around one emitted function of any precision, for
// compile tests: float buffers in and out, each argument converted to the precision's type and the
// result back to float (GLSL has no implicit float -> float16_t conversion). The verifier's own kernels
// (verify/backends/kernel_source.h) are fp32.
#pragma once
#include <fmt/format.h>

#include <string>

#include "gen/ir/module.h"
#include "spec/term.h"

namespace brdf::test {

enum class Language { Glsl, Hlsl };

// The scalar and vector constructor spellings of |p| in |lang| ("float16_t", "f16vec"), and the name an
// emitted function has there (relaxed GLSL and HLSL: NAME_relaxed; the emitter's naming, written here
// again on purpose: a test of it).
inline std::string scalar_type(Language lang, spec::Precision p) {
  if (p == spec::Precision::Fp16) return lang == Language::Glsl ? "float16_t" : "half";
  if (p == spec::Precision::Relaxed) return lang == Language::Glsl ? "float" : "min16float";
  return "float";
}
inline std::string vector_type(Language lang, spec::Precision p) {
  if (p == spec::Precision::Fp16) return lang == Language::Glsl ? "f16vec" : "half";
  if (p == spec::Precision::Relaxed) return lang == Language::Glsl ? "vec" : "min16float";
  return lang == Language::Glsl ? "vec" : "float";
}
// (A function without parameters cannot overload: NAME_fp16 too.)
inline std::string emitted_name(const ir::Function& f, spec::Precision p) {
  if (p == spec::Precision::Relaxed || (p == spec::Precision::Fp16 && f.params.empty()))
    return f.name + "_" + std::string(spec::to_string(p));
  return f.name;
}

inline std::string precision_kernel(Language lang, const std::string& library, const ir::Function& f,
                                    spec::Precision p) {
  const bool glsl = lang == Language::Glsl;
  std::string s = glsl ? "#version 450\n" : "";
  if (glsl && (p == spec::Precision::Fp16 || library.find("float16_t") != std::string::npos))
    s += "#extension GL_EXT_shader_explicit_arithmetic_types_float16 : require\n";
  s += library + "\n";
  uint32_t in = 0;
  for (const ir::Parameter& q : f.params) in += q.type.width;
  const uint32_t out = f.result_type.width;
  for (uint32_t k = 0; k < in + out; ++k) {
    const bool input = k < in;
    const std::string name = input ? fmt::format("in{}", k) : fmt::format("out{}", k - in);
    if (glsl)
      s += fmt::format("layout(set = 0, binding = {}, std430) buffer B{} {{ float {}[]; }};\n", k, k, name);
    else
      s += fmt::format("[[vk::binding({}, 0)]] RWStructuredBuffer<float> {};\n", k, name);
  }
  std::string args;
  uint32_t stream = 0;
  for (size_t k = 0; k < f.params.size(); ++k) {
    const int w = f.params[k].type.width;
    std::string a = (w == 1 ? scalar_type(lang, p) : vector_type(lang, p) + std::to_string(w)) + "(";
    for (int c = 0; c < w; ++c) a += fmt::format("{}in{}[i]", c ? ", " : "", stream++);
    args += (k ? ", " : "") + a + ")";
  }
  const std::string result = out == 1 ? scalar_type(lang, p) : vector_type(lang, p) + std::to_string(out);
  s += glsl ? "layout(local_size_x = 64) in;\nvoid main()\n{\n\tuint i = gl_GlobalInvocationID.x;\n"
            : "[numthreads(64, 1, 1)]\nvoid main(uint3 id : SV_DispatchThreadID)\n{\n\tuint i = id.x;\n";
  s += fmt::format("\t{} r = {}({});\n", result, emitted_name(f, p), args);
  for (uint32_t c = 0; c < out; ++c)
    s += fmt::format("\tout{}[i] = float(r{});\n", c, out == 1 ? "" : std::string(".") + "xyzw"[c]);
  return s + "}\n";
}

}  // namespace brdf::test
