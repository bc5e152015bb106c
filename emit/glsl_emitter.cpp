// emit/glsl_emitter.cpp — GLSL spellings (vecN, mix, inversesqrt, clamp for saturate, 1.0 / x for rcp).
#include "emit/glsl_emitter.h"

#include <fmt/format.h>

#include "emit/banner.h"

namespace brdf::emit {

std::string GlslEmitter::type_name_impl(ir::Type t) const {
  if (t.kind == ir::ScalarKind::Bool) return "bool";
  return t.width == 1 ? "float" : "vec" + std::to_string(t.width);
}
std::string GlslEmitter::literal_impl(float v) const { return decimal(v); }

const CLikeEmitter::IntrinsicTable& GlslEmitter::intrinsics_impl() const {
  static const IntrinsicTable table = [] {
    IntrinsicTable t{};
    t[static_cast<int>(ir::Op::Saturate)] = "clamp($0, $k0, $k1)";
    t[static_cast<int>(ir::Op::Rcp)] = "($k1 / $u0)";
    t[static_cast<int>(ir::Op::Rsqrt)] = "inversesqrt";
    t[static_cast<int>(ir::Op::Lerp)] = "mix";
    return t;
  }();
  return table;
}

std::string GlslEmitter::file_begin_impl(const EmitOptions& o) const {
  return banner(o) + "// GLSL 450 core include file (no #version): include it after your #version line.\n" +
         fmt::format("\n#ifndef {0}\n#define {0}\n\n", include_guard(o, "GLSL"));
}

std::string GlslEmitter::file_end_impl(const EmitOptions& o) const {
  return fmt::format("#endif // {}\n", include_guard(o, "GLSL"));
}

// fp16 needs the extension enabled before any code, which a file included after other code cannot promise
// (GLSL ES requires it; glslang accepts it later): the includer enables it. mediump float is float, so
// relaxed functions are named F_relaxed.
const CLikeEmitter::PrecisionSpelling* GlslEmitter::precision_spelling_impl(spec::Precision p) const {
  static const PrecisionSpelling fp16{
      .scalar = "float16_t",
      .vector = "f16vec",
      .constructor = "f16vec",
      .cast = "float16_t",
      .literal = "{}hf",
      .constant = "const float16_t {} = {};",
      .note =
          "// fp16: float16_t and f16vecN through GL_EXT_shader_explicit_arithmetic_types_float16, which the\n"
          "// includer enables after its #version line, before any code (this file does not: an included file\n"
          "// cannot promise to come first):\n"
          "//   #extension GL_EXT_shader_explicit_arithmetic_types_float16 : require\n"
          "// Functions overload the fp32 ones (float16_t is a type of its own); constants are NAME_fp16.\n"};
  static const PrecisionSpelling relaxed{
      .scalar = "mediump float",
      .vector = "mediump vec",
      .constructor = "vec",
      .cast = "float",
      .literal = "{}",
      .constant = "const mediump float {} = {};",
      .suffix_functions = true,
      .note =
          "// relaxed: mediump float (SPIR-V RelaxedPrecision: a device may compute each operation in fp16 or\n"
          "// fp32). mediump float is float, so functions and constants are NAME_relaxed.\n"};
  return p == spec::Precision::Fp16 ? &fp16 : p == spec::Precision::Relaxed ? &relaxed : nullptr;
}

std::string GlslEmitter::constant_decl_impl(const std::string& name, float value) const {
  return "const float " + name + " = " + decimal(value) + ";\n";
}

}  // namespace brdf::emit
