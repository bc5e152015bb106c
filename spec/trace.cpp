// spec/trace.cpp — the thread-local tracer stack.
#include "spec/trace.h"

namespace brdf::dsl {
namespace {
thread_local std::vector<Tracer> tracers;
}

Tracer& current_tracer() {
  if (tracers.empty()) throw DslError(Diag::TraceOutsideTerm, "a DSL value was used outside a traced term or helper");
  return tracers.back();
}

TraceScope::TraceScope(ir::Module& m, ir::Function& f) { tracers.push_back({&m, &f}); }
TraceScope::~TraceScope() { tracers.pop_back(); }

}  // namespace brdf::dsl
