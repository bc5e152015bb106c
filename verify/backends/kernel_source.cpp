// verify/backends/kernel_source.cpp — GLSL and HLSL compute wrappers for one function.
#include "verify/backends/kernel_source.h"

#include <fmt/format.h>

#include "emit/emit.h"

namespace brdf::verify {

namespace {

std::vector<emit::EmittedParam> own_params(const ir::Function& f) {
  std::vector<emit::EmittedParam> params;
  for (const ir::Parameter& p : f.params) params.push_back({emit::EmittedParam::Value, p.name, p.type, ""});
  return params;
}

KernelShape shape_of(const ir::Function& f, const std::vector<emit::EmittedParam>& params) {
  KernelShape s;
  for (const emit::EmittedParam& p : params)
    if (p.kind == emit::EmittedParam::Value) s.inputs += p.type.width;
  s.outputs = f.result_type.width;
  return s;
}

// How a kernel spells its arguments and result: |scalar| and |vec_prefix| name the argument types ("float",
// "vec"; fp16: "float16_t", "f16vec"); |to_float| converts the result for the float buffers ("" when it is
// float), |float_prefix| names float's vectors.
struct Spelling {
  std::string_view scalar, vec_prefix, to_float, float_prefix;
};

// "F(vec3(in0[i], in1[i], in2[i]), in3[i])" and the stores of each result component; a table parameter is
// passed the kernel's resource of its name.
std::string call_and_store(const ir::Function& f, const std::string& name,
                           const std::vector<emit::EmittedParam>& params, const Spelling& sp) {
  std::string args;
  uint32_t stream = 0;
  for (size_t k = 0; k < params.size(); ++k) {
    int w = params[k].type.width;
    std::string a;
    if (params[k].kind != emit::EmittedParam::Value) {
      a = params[k].name;
    } else if (w == 1) {
      a = sp.scalar == "float" ? fmt::format("in{}[i]", stream++) : fmt::format("{}(in{}[i])", sp.scalar, stream++);
    } else {
      a = fmt::format("{}{}(", sp.vec_prefix, w);
      for (int c = 0; c < w; ++c) a += fmt::format("{}in{}[i]", c ? ", " : "", stream++);
      a += ")";
    }
    args += (k ? ", " : "") + a;
  }
  int w = f.result_type.width;
  // The result converted to float's type (fp16: a constructor, which also takes a float result).
  const std::string call = fmt::format("{}({})", name, args);
  std::string s;
  if (sp.to_float.empty())
    s = fmt::format("\t{} r = {};\n", w == 1 ? "float" : fmt::format("{}{}", sp.float_prefix, w), call);
  else
    s = w == 1 ? fmt::format("\tfloat r = {}({});\n", sp.to_float, call)
               : fmt::format("\t{0}{1} r = {0}{1}({2});\n", sp.float_prefix, w, call);
  for (int c = 0; c < w; ++c) s += fmt::format("\tout{}[i] = r{};\n", c, w == 1 ? "" : std::string(".") + "xyzw"[c]);
  return s;
}

}  // namespace

KernelShape kernel_shape(const ir::Function& f) { return shape_of(f, own_params(f)); }

std::string glsl_kernel(std::string_view library, const ir::Function& f, spec::Precision precision) {
  return glsl_kernel(library, f, own_params(f), precision);
}
std::string hlsl_kernel(std::string_view library, const ir::Function& f, spec::Precision precision) {
  return hlsl_kernel(library, f, own_params(f), precision);
}

std::string glsl_kernel(std::string_view library, const ir::Function& f, const std::vector<emit::EmittedParam>& params,
                        spec::Precision precision) {
  KernelShape shape = shape_of(f, params);
  const bool half = precision == spec::Precision::Fp16;
  std::string s = "#version 450\n";
  if (half) s += "#extension GL_EXT_shader_explicit_arithmetic_types_float16 : require\n";
  s += library;
  s += "\nlayout(local_size_x_id = 0) in;\n";
  for (uint32_t k = 0; k < shape.inputs; ++k)
    s += fmt::format("layout(set = 0, binding = {}, std430) readonly buffer In{} {{ float in{}[]; }};\n", k, k, k);
  for (uint32_t k = 0; k < shape.outputs; ++k)
    s += fmt::format("layout(set = 0, binding = {}, std430) writeonly buffer Out{} {{ float out{}[]; }};\n",
                     shape.inputs + k, k, k);
  uint32_t binding = shape.inputs + shape.outputs;
  for (const emit::EmittedParam& p : params)
    if (p.kind != emit::EmittedParam::Value)
      s += fmt::format("layout(set = 0, binding = {}) uniform {} {};\n", binding++, p.type_name, p.name);
  s += "layout(push_constant, std430) uniform Params { uint count; uint offset; } params;\n";
  s += "void main()\n{\n\tuint i = gl_GlobalInvocationID.x;\n\tif (i >= params.count) return;\n";
  const std::string name = emit::make_emitter(emit::Target::Glsl)->function_name(f, precision);
  const Spelling sp = half ? Spelling{"float16_t", "f16vec", "float", "vec"} : Spelling{"float", "vec", "", "vec"};
  return s + call_and_store(f, name, params, sp) + "}\n";
}

std::string hlsl_kernel(std::string_view library, const ir::Function& f, const std::vector<emit::EmittedParam>& params,
                        spec::Precision precision) {
  KernelShape shape = shape_of(f, params);
  const bool half = precision == spec::Precision::Fp16;
  std::string s(library);
  s += "\n";
  for (uint32_t k = 0; k < shape.inputs; ++k)
    s += fmt::format("[[vk::binding({}, 0)]] StructuredBuffer<float> in{};\n", k, k);
  for (uint32_t k = 0; k < shape.outputs; ++k)
    s += fmt::format("[[vk::binding({}, 0)]] RWStructuredBuffer<float> out{};\n", shape.inputs + k, k);
  uint32_t binding = shape.inputs + shape.outputs;
  for (const emit::EmittedParam& p : params)
    if (p.kind != emit::EmittedParam::Value)
      s += fmt::format("[[vk::binding({}, 0)]] {} {};\n", binding++, p.type_name, p.name);
  s += "struct Params { uint count; uint offset; };\n[[vk::push_constant]] ConstantBuffer<Params> params;\n";
  s += "[numthreads(64, 1, 1)]\nvoid main(uint3 id : SV_DispatchThreadID)\n{\n\tuint i = id.x;\n\tif (i >= "
       "params.count) return;\n";
  const std::string name = emit::make_emitter(emit::Target::Hlsl)->function_name(f, precision);
  const Spelling sp = half ? Spelling{"half", "half", "float", "float"} : Spelling{"float", "float", "", "float"};
  return s + call_and_store(f, name, params, sp) + "}\n";
}

}  // namespace brdf::verify
