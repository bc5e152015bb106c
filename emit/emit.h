// emit/emit.h — the emit module's public surface: make an emitter for a target, or emit a set of terms.
#pragma once
#include <memory>
#include <string>
#include <vector>

#include "emit/c_like_emitter.h"
#include "emit/emit_options.h"
#include "spec/registry.h"
#include "spec/term.h"

namespace brdf::emit {

// The one place targets are created.
std::unique_ptr<CLikeEmitter> make_emitter(Target t);

// Traces |terms| and runs the default passes; with options.exact_ops, then adds the exact-op helpers
// (spec/exact_ops.h), rewrites every term and helper with passes::ExactOpPass and runs the default
// passes again. In another precision than fp32 the passes are cse and dce only (const-fold folds literal
// arithmetic in float, which is not half arithmetic), and Unreal's (float) Common.ush helpers become the
// file's own (Origin::LocalHelper). Exact-op mode takes fp32 and fp16, each with its own helpers; relaxed
// has none (std::invalid_argument). The module emit_terms prints, for evaluators that must agree with it
// (ir::evaluate_half_streams in fp16).
spec::TracedModule prepare_terms(const std::vector<const spec::Term*>& terms, const EmitOptions& options);

// The parameters |info|'s function has in the file emit_terms prints for |options| (emit/table_sample.h):
// the definition's own, except where it samples a table.
std::vector<EmittedParam> emitted_signature(const spec::TermInfo& info, const EmitOptions& options);

// Traces |terms|, runs the default passes and prints them as one file for |options|.
std::string emit_terms(const std::vector<const spec::Term*>& terms, const EmitOptions& options);

}  // namespace brdf::emit
