// emit/cpp_emitter.cpp — C++ spellings, the prelude copied from gen/ir/float_semantics.h, the header frame.
#include "emit/cpp_emitter.h"

#include "emit/banner.h"
#include "emit/cpp_prelude_text.h"
#include "gen/ir/diagnostics.h"

namespace brdf::emit {

std::string CppEmitter::type_name_impl(ir::Type t) const { return ir::to_string(t); }
std::string CppEmitter::literal_impl(float v) const { return decimal(v) + "f"; }

const CLikeEmitter::IntrinsicTable& CppEmitter::intrinsics_impl() const {
  static const IntrinsicTable table{};  // the prelude defines every intrinsic under its HLSL name
  return table;
}

bool CppEmitter::try_emit_swizzle_impl(const std::string& operand, uint32_t aux, ir::Type result,
                                       std::string& out) const {
  int n = ir::swizzle_count(aux);
  if (n == 1) return false;
  out = type_name_impl(result) + "(";
  for (int k = 0; k < n; ++k) out += (k ? ", " : "") + operand + "." + "xyzw"[ir::swizzle_component(aux, k)];
  out += ")";
  return true;
}

std::string CppEmitter::file_begin_impl(const EmitOptions& o) const {
  std::string_view text = kCppPreludeText;
  const std::string_view begin = "// ---- PRELUDE BEGIN ----\n", end = "// ---- PRELUDE END ----\n";
  size_t b = text.find(begin), e = text.find(end);
  internal_check(b != std::string_view::npos && e != std::string_view::npos) << "prelude markers missing";
  std::string_view prelude = text.substr(b + begin.size(), e - b - begin.size());
  return banner(o) +
         "// Header-only; standard library only. Results are defined for -ffp-contract=off (no fused\n"
         "// multiply-add), the semantics brdfgen verifies; other flags may change the last bits.\n"
         "#pragma once\n#include <cmath>\n\nnamespace brdf {\n\n" +
         std::string(prelude) + "\n";
}

std::string CppEmitter::file_end_impl(const EmitOptions&) const { return "}  // namespace brdf\n"; }

const CLikeEmitter::PrecisionSpelling* CppEmitter::precision_spelling_impl(spec::Precision) const { return nullptr; }

std::string CppEmitter::constant_decl_impl(const std::string& name, float value) const {
  return "inline constexpr float " + name + " = " + decimal(value) + "f;\n";
}

}  // namespace brdf::emit
