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
  out = constructor_name(result, precision()) + "(";
  for (int k = 0; k < n; ++k) out += (k ? ", " : "") + operand + "." + "xyzw"[ir::swizzle_component(aux, k)];
  out += ")";
  return true;
}

namespace {
// The text between a source file's PRELUDE markers.
std::string prelude_of(std::string_view text) {
  const std::string_view begin = "// ---- PRELUDE BEGIN ----\n", end = "// ---- PRELUDE END ----\n";
  size_t b = text.find(begin), e = text.find(end);
  internal_check(b != std::string_view::npos && e != std::string_view::npos) << "prelude markers missing";
  return std::string(text.substr(b + begin.size(), e - b - begin.size()));
}
}  // namespace

std::string CppEmitter::file_begin_impl(const EmitOptions& o) const {
  const std::string head =
      banner(o) +
      "// Header-only; standard library only. Results are defined for -ffp-contract=off (no fused\n"
      "// multiply-add), the semantics brdfgen verifies; other flags may change the last bits.\n";
  if (o.precision == spec::Precision::Fp16)
    return head +
           "// Where the compiler targets F16C (-mf16c, -march=x86-64-v3), float <-> half use its instructions\n"
           "// (<immintrin.h>), else portable code: the same bits either way.\n"
           "#pragma once\n#include <cmath>\n#include <cstdint>\n#include <cstring>\n#if defined(__F16C__)\n"
           "#include <immintrin.h>\n#endif\n\nnamespace brdf {\n\n" +
           prelude_of(kCppHalfConversionsText) + "\n" + prelude_of(kCppHalfPreludeText) + "\n";
  return head + "#pragma once\n#include <cmath>\n\nnamespace brdf {\n\n" + prelude_of(kCppPreludeText) + "\n";
}

std::string CppEmitter::file_end_impl(const EmitOptions&) const { return "}  // namespace brdf\n"; }

// fp16 only: no C++ type computes each operation in fp16 or fp32 at the compiler's choice, so relaxed has
// no C++ form (emit_terms throws; the CLI says so).
const CLikeEmitter::PrecisionSpelling* CppEmitter::precision_spelling_impl(spec::Precision p) const {
  static const PrecisionSpelling fp16{
      .scalar = "half",
      .vector = "half",
      .constructor = "half",
      .cast = "half",
      .literal = "half({}f)",
      .constant = "inline const half {} = {};",
      .note =
          "// fp16: brdf::half (IEEE binary16 storage; each operation computed in float and rounded to nearest\n"
          "// even), half2, half3, half4. Functions overload the fp32 header's; constants are NAME_fp16. The\n"
          "// fp32 header's BRDF_USER_VECTOR_TYPES hook has no half counterpart.\n"};
  return p == spec::Precision::Fp16 ? &fp16 : nullptr;
}

std::string CppEmitter::constant_decl_impl(const std::string& name, float value) const {
  return "inline constexpr float " + name + " = " + decimal(value) + "f;\n";
}

}  // namespace brdf::emit
