// scene/specialized_term.cpp — the specialized trace, and its changes found by one trace into a scratch module.
#include "scene/specialized_term.h"

#include <stdexcept>

namespace brdf::scene {

std::vector<passes::ValueRange> domain_ranges(const spec::TermInfo& info) {
  std::vector<passes::ValueRange> out;
  for (const spec::ParamInfo& p : info.params)
    for (int c = 0; c < p.type.width; ++c) out.push_back(passes::ValueRange::of(p.domain.lo, p.domain.hi));
  return out;
}

SpecializedTerm specialize_term(const spec::Term& term, passes::SpecializeFault fault) {
  SpecializedTerm s;
  s.term.info = term.info;
  s.term.trace = [original = term.trace, ranges = domain_ranges(term.info), fault](ir::Module& m) {
    const uint32_t fn = original(m);
    if (passes::SpecializePass(fn, ranges, "over the scene", fault).run(m) == passes::Status::Failure)
      throw std::runtime_error(m.at(fn).name + ": the specialize pass failed");
    return fn;
  };
  // The pass is deterministic: its changes in a scratch module are those of every later trace.
  ir::Module scratch;
  const uint32_t fn = term.trace(scratch);
  passes::SpecializePass pass(fn, domain_ranges(term.info), "over the scene", fault);
  if (pass.run(scratch) == passes::Status::Failure)
    throw std::runtime_error(term.info.name + ": the specialize pass failed");
  s.changes = pass.changes();
  return s;
}

}  // namespace brdf::scene
