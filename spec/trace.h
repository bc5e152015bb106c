// spec/trace.h — tracing: running a DSL function records its graph into a Function of a Module.
// A thread-local stack of tracers says which graph a DSL value is being recorded into.
#pragma once
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "gen/ir/diagnostics.h"
#include "gen/ir/module.h"

namespace brdf::dsl {

struct Tracer {
  ir::Module* module;
  ir::Function* function;
};

// The innermost trace in progress; a DslError (BRDF0004) when there is none.
Tracer& current_tracer();
inline ir::Graph& current_graph() { return current_tracer().function->graph; }

class TraceScope {
 public:
  TraceScope(ir::Module& m, ir::Function& f);
  ~TraceScope();
  TraceScope(const TraceScope&) = delete;
  TraceScope& operator=(const TraceScope&) = delete;
};

// Traces |body| as a new function |name| with |param_names| into |m| and returns its index there.
template <class R, class... A>
uint32_t trace_function(ir::Module& m, std::string name, const std::vector<std::string>& param_names, R (*body)(A...),
                        ir::Origin origin) {
  if (param_names.size() != sizeof...(A))
    throw DslError(Diag::TermSignature, name + ": " + std::to_string(param_names.size()) + " parameter names for " +
                                            std::to_string(sizeof...(A)) + " parameters");
  auto f = std::make_unique<ir::Function>();
  f->name = std::move(name);
  f->origin = origin;
  f->result_type = R::type();
  {
    TraceScope scope(m, *f);
    uint32_t i = 0;
    ((f->params.push_back({param_names[i], A::type()}), ++i), ...);
    // Parameters first, in order (argument evaluation order is unspecified), so node ids are stable.
    std::vector<ir::NodeId> ids;
    for (uint32_t k = 0; k < sizeof...(A); ++k) {
      ids.push_back(f->graph.param(k, f->params[k].type));
      f->graph.set_name(ids.back(), param_names[k]);
    }
    [&]<size_t... I>(std::index_sequence<I...>) { f->result = body(A::from_node(ids[I])...).node(); }
    (std::index_sequence_for<A...>{});
  }
  return m.add(std::move(f));
}

}  // namespace brdf::dsl
