// emit/glsl_emitter.h — GLSL 450 core include file: include guard, no #version, own prelude.
#pragma once
#include "emit/c_like_emitter.h"

namespace brdf::emit {

class GlslEmitter : public CLikeEmitter {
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
};

}  // namespace brdf::emit
