// emit/glsl_emitter.cpp — GLSL spellings (vecN, mix, inversesqrt, clamp for saturate, 1.0 / x for rcp).
#include "emit/glsl_emitter.h"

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
    t[static_cast<int>(ir::Op::Saturate)] = "clamp($0, 0.0, 1.0)";
    t[static_cast<int>(ir::Op::Rcp)] = "(1.0 / $u0)";
    t[static_cast<int>(ir::Op::Rsqrt)] = "inversesqrt";
    t[static_cast<int>(ir::Op::Lerp)] = "mix";
    return t;
  }();
  return table;
}

std::string GlslEmitter::file_begin_impl(const EmitOptions& o) const {
  return banner(o) + "// GLSL 450 core include file (no #version): include it after your #version line.\n" +
         "\n#ifndef BRDFGEN_BRDF_GLSL\n#define BRDFGEN_BRDF_GLSL\n\n";
}

std::string GlslEmitter::file_end_impl(const EmitOptions&) const { return "#endif // BRDFGEN_BRDF_GLSL\n"; }

std::string GlslEmitter::constant_decl_impl(const std::string& name, float value) const {
  return "const float " + name + " = " + decimal(value) + ";\n";
}

// A table is a combined image sampler, passed in; textureLod samples it at a mip level.
const TableSpelling* GlslEmitter::table_spelling_impl(const EmitOptions&) const {
  static constexpr TableSpelling kSpelling{"sampler2D", "", "textureLod({texture}, {uv}, {lod})", false};
  return &kSpelling;
}

}  // namespace brdf::emit
