// emit/hlsl_emitter.cpp — HLSL spellings and the two frames (unreal, standalone).
#include "emit/hlsl_emitter.h"

#include "emit/banner.h"

namespace brdf::emit {

std::string HlslEmitter::type_name_impl(ir::Type t) const { return ir::to_string(t); }
std::string HlslEmitter::literal_impl(float v) const { return decimal(v); }

const CLikeEmitter::IntrinsicTable& HlslEmitter::intrinsics_impl() const {
  static const IntrinsicTable table{};  // HLSL's names are the IR's own
  return table;
}

std::string HlslEmitter::file_begin_impl(const EmitOptions& o) const {
  std::string s = banner(o);
  if (o.frame == Frame::Unreal)
    s += "// Drop-in for Unreal's BRDF.ush: include it after Common.ush, which defines PI, Square, Pow5,\n"
         "// ClampedPow and PhongShadingPow; this file defines none of them.\n";
  else
    s += "// Standalone: defines its own PI and helpers.\n";
  return s + "\n#ifndef BRDFGEN_BRDF_USH\n#define BRDFGEN_BRDF_USH\n\n";
}

std::string HlslEmitter::file_end_impl(const EmitOptions&) const { return "#endif // BRDFGEN_BRDF_USH\n"; }

std::string HlslEmitter::constant_decl_impl(const std::string& name, float value) const {
  return "static const float " + name + " = " + decimal(value) + ";\n";
}

bool HlslEmitter::defines_impl(const ir::Function& f, const EmitOptions& o) const {
  return o.frame == Frame::Standalone || f.origin == ir::Origin::LocalHelper;
}
bool HlslEmitter::defines_symbols_impl(const EmitOptions& o) const { return o.frame == Frame::Standalone; }

// Inside Unreal the table is declared at file scope, as BRDF.ush declares it, and sampled with Common.ush's
// Texture2DSampleLevel, as BRDF.ush samples it; standalone, it is passed in and sampled with the method.
const TableSpelling* HlslEmitter::table_spelling_impl(const EmitOptions& o) const {
  static constexpr TableSpelling kUnreal{"Texture2D", "SamplerState",
                                         "Texture2DSampleLevel({texture}, {sampler}, {uv}, {lod})", true};
  static constexpr TableSpelling kStandalone{"Texture2D", "SamplerState",
                                             "{texture}.SampleLevel({sampler}, {uv}, {lod})", false};
  return o.frame == Frame::Unreal ? &kUnreal : &kStandalone;
}

}  // namespace brdf::emit
