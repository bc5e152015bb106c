// emit/hlsl_emitter.cpp — HLSL spellings and the two frames (unreal, standalone).
#include "emit/hlsl_emitter.h"

#include <fmt/format.h>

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
  if (o.frame == Frame::Unreal && o.precision != spec::Precision::Fp32)
    s += "// For Unreal: include it after Common.ush; its helpers are float, so this file has its own.\n";
  else if (o.frame == Frame::Unreal)
    s += "// Drop-in for Unreal's BRDF.ush: include it after Common.ush, which defines PI, Square, Pow5,\n"
         "// ClampedPow and PhongShadingPow; this file defines none of them.\n";
  else
    s += "// Standalone: defines its own PI and helpers.\n";
  return s + fmt::format("\n#ifndef {0}\n#define {0}\n\n", include_guard(o, "USH"));
}

std::string HlslEmitter::file_end_impl(const EmitOptions& o) const {
  return fmt::format("#endif // {}\n", include_guard(o, "USH"));
}

std::string HlslEmitter::constant_decl_impl(const std::string& name, float value) const {
  return "static const float " + name + " = " + decimal(value) + ";\n";
}

// glslang's HLSL front end reads min16float as float (RelaxedPrecision), so a min16float overload would
// redefine the float function: relaxed functions are named F_relaxed. It gives an intrinsic's result
// (max(NoL, NoV)) a precision only from the variable it is assigned to, not from its operands nor from
// a return: so relaxed code returns a local, and passes locals. glslang 12's HLSL has no half overloads
// of the intrinsics (it computes them in float and gives a float): fp16 code casts each result to half
// (a no-op for DXC, whose intrinsics take half), and keeps a call or constructor that is an intrinsic's
// operand in a local: glslang 12 reads such a half operand as 0 where the intrinsic converts it to float
// (exp(V_Sheen_L(NoV, t)), length(half3(at * ToV, ab * BoV, NoV)); found by
// tests/emit/literal_folding_test.cpp as a foreign 32-bit constant 0).
const CLikeEmitter::PrecisionSpelling* HlslEmitter::precision_spelling_impl(spec::Precision p) const {
  static const PrecisionSpelling fp16{
      .scalar = "half",
      .vector = "half",
      .constructor = "half",
      .cast = "half",
      .literal = "{}h",
      .constant = "static const half {} = {};",
      .cast_intrinsics = true,
      .intrinsic_operands_in_locals = true,
      .note =
          "// fp16: half and halfN need 16-bit types on (DXC -enable-16bit-types, Shader Model 6.2; glslang\n"
          "// --hlsl-enable-16bit-types); without them half is float. Functions overload the fp32 ones, and\n"
          "// this file defines its own half helpers in every frame; constants are NAME_fp16.\n"};
  static const PrecisionSpelling relaxed{
      .scalar = "min16float",
      .vector = "min16float",
      .constructor = "min16float",
      .cast = "min16float",
      .literal = "{}",
      .constant = "static const min16float {} = {};",
      .suffix_functions = true,
      .values_in_locals = true,
      .note =
          "// relaxed: min16float (SPIR-V RelaxedPrecision: a device may compute each operation in fp16 or fp32),\n"
          "// for builds without 16-bit types. glslang reads min16float as float, so functions, helpers and\n"
          "// constants are NAME_relaxed.\n"};
  return p == spec::Precision::Fp16 ? &fp16 : p == spec::Precision::Relaxed ? &relaxed : nullptr;
}

// Inside Unreal, a term spells its signature as Unreal's BRDF.ush does (EnvBRDFApprox in half); the body
// stays in the file's precision. On desktop Unreal, half is float.
spec::Precision HlslEmitter::signature_precision_impl(const spec::TermInfo* info, const EmitOptions& o) const {
  if (info && o.frame == Frame::Unreal && o.precision == spec::Precision::Fp32) return info->unreal_spelling;
  return o.precision;
}

bool HlslEmitter::defines_impl(const ir::Function& f, const EmitOptions& o) const {
  return o.frame == Frame::Standalone || f.origin == ir::Origin::LocalHelper;
}
bool HlslEmitter::defines_symbols_impl(const EmitOptions& o) const { return o.frame == Frame::Standalone; }

}  // namespace brdf::emit
