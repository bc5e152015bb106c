// emit/emit.h — the emit module's public surface: make an emitter for a target, or emit a set of terms.
#pragma once
#include <memory>
#include <string>
#include <vector>

#include "emit/c_like_emitter.h"
#include "emit/emit_options.h"
#include "spec/term.h"

namespace brdf::emit {

// The one place targets are created.
std::unique_ptr<CLikeEmitter> make_emitter(Target t);

// Traces |terms|, runs the default passes and prints them as one file for |options|.
std::string emit_terms(const std::vector<const spec::Term*>& terms, const EmitOptions& options);

}  // namespace brdf::emit
