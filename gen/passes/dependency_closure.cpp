// gen/passes/dependency_closure.cpp — reachability over Call nodes.
#include "gen/passes/dependency_closure.h"

namespace brdf::passes {

std::vector<uint32_t> dependency_closure(const ir::Module& m, const std::vector<uint32_t>& roots) {
  std::vector<char> reached(m.size(), 0);
  std::vector<uint32_t> stack(roots.begin(), roots.end());
  while (!stack.empty()) {
    uint32_t f = stack.back();
    stack.pop_back();
    if (reached[f]) continue;
    reached[f] = 1;
    const ir::Graph& g = m.at(f).graph;
    for (ir::NodeId id = 0; id < g.size(); ++id)
      if (g.node(id).op == ir::Op::Call) stack.push_back(g.node(id).aux);
  }
  // Tracing adds a callee before its caller, so module order is a dependency order.
  std::vector<uint32_t> out;
  for (uint32_t i = 0; i < m.size(); ++i)
    if (reached[i]) out.push_back(i);
  return out;
}

}  // namespace brdf::passes
