// gen/passes/dce_pass.cpp — DCE: the mutator rebuilds only the live nodes.
#include "gen/passes/dce_pass.h"

#include "gen/ir/mutator.h"

namespace brdf::passes {

Status DcePass::run(ir::Module& m) {
  bool changed = false;
  for (uint32_t i = 0; i < m.size(); ++i) {
    size_t before = m.at(i).graph.size();
    ir::Mutator().mutate(m.at(i));
    changed |= m.at(i).graph.size() != before;
  }
  return changed ? Status::Changed : Status::Unchanged;
}

}  // namespace brdf::passes
