// emit/emit.cpp — the emitter factory and the trace → passes → print pipeline.
#include "emit/emit.h"

#include <stdexcept>

#include "emit/cpp_emitter.h"
#include "emit/glsl_emitter.h"
#include "emit/hlsl_emitter.h"
#include "gen/passes/pass.h"
#include "spec/registry.h"

namespace brdf::emit {

std::unique_ptr<CLikeEmitter> make_emitter(Target t) {
  switch (t) {
    case Target::Hlsl: return std::make_unique<HlslEmitter>();
    case Target::Glsl: return std::make_unique<GlslEmitter>();
    case Target::Cpp: return std::make_unique<CppEmitter>();
  }
  throw std::invalid_argument("unknown emit target");
}

std::string emit_terms(const std::vector<const spec::Term*>& terms, const EmitOptions& options) {
  spec::TracedModule tm = spec::trace_terms(terms);
  if (passes::default_pipeline().run(tm.module) == passes::Status::Failure) throw std::runtime_error("a pass failed");
  EmitUnit unit{&tm.module, tm.term_functions, {}};
  for (const spec::Term* t : terms) unit.infos.push_back(&t->info);
  return make_emitter(options.target)->emit_file(unit, options);
}

}  // namespace brdf::emit
