// emit/cpp_emitter.h — C++: one header-only file in namespace brdf, standard library only, results
// defined for -ffp-contract=off. Its vector types and intrinsics are gen/ir/float_semantics.h, copied in.
#pragma once
#include "emit/c_like_emitter.h"

namespace brdf::emit {

class CppEmitter : public CLikeEmitter {
 public:
  using Super = CLikeEmitter;

 protected:
  std::string type_name_impl(ir::Type t) const override;
  std::string literal_impl(float v) const override;
  const IntrinsicTable& intrinsics_impl() const override;
  std::string file_begin_impl(const EmitOptions& o) const override;
  std::string file_end_impl(const EmitOptions& o) const override;
  std::string constant_decl_impl(const std::string& name, float value) const override;
  const PrecisionSpelling* precision_spelling_impl(spec::Precision p) const override;
  std::string function_qualifier_impl() const override { return "inline "; }
  std::string precise_impl() const override { return ""; }
  bool try_emit_swizzle_impl(const std::string& operand, uint32_t aux, ir::Type result,
                             std::string& out) const override;
};

}  // namespace brdf::emit
