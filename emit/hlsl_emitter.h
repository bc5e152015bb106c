// emit/hlsl_emitter.h — HLSL: a drop-in for Unreal's BRDF.ush (frame unreal) or a standalone include.
#pragma once
#include "emit/c_like_emitter.h"

namespace brdf::emit {

class HlslEmitter : public CLikeEmitter {
 public:
  using Super = CLikeEmitter;

 protected:
  std::string type_name_impl(ir::Type t) const override;
  std::string literal_impl(float v) const override;
  const IntrinsicTable& intrinsics_impl() const override;
  std::string file_begin_impl(const EmitOptions& o) const override;
  std::string file_end_impl(const EmitOptions& o) const override;
  std::string constant_decl_impl(const std::string& name, float value) const override;
  bool defines_impl(const ir::Function& f, const EmitOptions& o) const override;
  bool defines_symbols_impl(const EmitOptions& o) const override;
  const PrecisionSpelling* precision_spelling_impl(spec::Precision p) const override;
  spec::Precision signature_precision_impl(const spec::TermInfo* info, const EmitOptions& o) const override;
};

}  // namespace brdf::emit
