// gen/passes/cse_pass.cpp — CSE by re-hash-consing rebuild.
#include "gen/passes/cse_pass.h"

#include "gen/ir/mutator.h"

namespace brdf::passes {

Status CsePass::run(ir::Module& m) {
  bool changed = false;
  for (uint32_t i = 0; i < m.size(); ++i) {
    size_t before = m.at(i).graph.size();
    ir::Mutator(/*only_live=*/false).mutate(m.at(i));
    changed |= m.at(i).graph.size() != before;
  }
  return changed ? Status::Changed : Status::Unchanged;
}

}  // namespace brdf::passes
