// emit/emit.cpp — the emitter factory and the trace → passes → print pipeline.
#include "emit/emit.h"

#include <fmt/format.h>
#include <stdexcept>

#include "emit/cpp_emitter.h"
#include "emit/glsl_emitter.h"
#include "emit/hlsl_emitter.h"
#include "gen/passes/exact_op_pass.h"
#include "gen/passes/pass.h"
#include "spec/exact_ops.h"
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

std::vector<EmittedParam> emitted_signature(const spec::TermInfo& info, const EmitOptions& options) {
  return make_emitter(options.target)->signature(info, options);
}
namespace {
// Unreal's Common.ush helpers are float: code of another precision defines its own (half Pow5(half x)).
void own_common_helpers(ir::Module& m, const std::string& prefix) {
  for (uint32_t i = 0; i < m.size(); ++i) {
    ir::Function& f = m.at(i);
    if (f.origin != ir::Origin::CommonHelper) continue;
    f.origin = ir::Origin::LocalHelper;
    f.name = prefix + f.name;
  }
}
}  // namespace

spec::TracedModule prepare_terms(const std::vector<const spec::Term*>& terms, const EmitOptions& options) {
  if (options.exact_ops && options.precision == spec::Precision::Relaxed)
    throw std::invalid_argument(
        "exact-op mode has no relaxed form (fp32 and fp16 only): relaxed lets a device compute each operation "
        "in fp16 or fp32, so there are no bits to agree on");
  // const-fold folds literal arithmetic in float: exact for fp32, but 0.1 * 0.3 folded in float and then
  // rounded to half is not the half product of half(0.1) and half(0.3). In another precision the literals
  // stay, the printer keeps any chain of them apart (locals), and each target computes them.
  passes::PassManager pipeline;
  if (options.precision == spec::Precision::Fp32) {
    pipeline = passes::default_pipeline();
  } else {
    for (const char* n : {"cse", "dce"}) pipeline.add(passes::make_pass(n));
  }
  if (!options.exact_ops) {
    spec::TracedModule tm = spec::trace_terms(terms);
    if (pipeline.run(tm.module) == passes::Status::Failure) throw std::runtime_error("a pass failed");
    // Unreal's Common.ush helpers are float: code of another precision defines its own.
    if (options.precision != spec::Precision::Fp32) own_common_helpers(tm.module, "");
    return tm;
  }
  // The helpers first (the precision's own: spec/exact_ops.h): module order is the dependency order the
  // emitters print in.
  spec::TracedModule tm;
  passes::ExactOpPass exact(spec::add_exact_op_helpers(tm.module, options.precision));
  for (const spec::Term* t : terms) tm.term_functions.push_back(t->trace(tm.module));
  if (pipeline.run(tm.module) == passes::Status::Failure || exact.run(tm.module) == passes::Status::Failure ||
      pipeline.run(tm.module) == passes::Status::Failure)
    throw std::runtime_error("the exact-op rewrite failed");
  // Unreal's Common.ush helpers are neither the software implementations (its ClampedPow calls the native
  // pow) nor precise: in exact-op mode the file defines its own, renamed so as not to clash with them (nor,
  // in fp16, with the plain fp16 file's half Pow5).
  own_common_helpers(tm.module, "Exact");
  return tm;
}

std::string emit_terms(const std::vector<const spec::Term*>& terms, const EmitOptions& options) {
  spec::TracedModule tm = prepare_terms(terms, options);
  EmitUnit unit{&tm.module, tm.term_functions, {}};
  for (const spec::Term* t : terms) unit.infos.push_back(&t->info);
  EmitOptions o = options;
  o.precise = o.precise || o.exact_ops;
  return make_emitter(o.target)->emit_file(unit, o);
}

}  // namespace brdf::emit
