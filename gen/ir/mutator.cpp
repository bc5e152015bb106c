// gen/ir/mutator.cpp — the memoised graph rebuild behind every rewriting pass.
#include "gen/ir/mutator.h"

#include <array>

namespace brdf::ir {

NodeId Mutator::visit(Graph& out, const Node& old, std::span<const NodeId> args) {
  switch (old.op) {
    case Op::Param: return out.param(old.aux, old.type);
    case Op::Const: return out.constant(old.value, old.type, old.aux == 1);
    default: return out.make(old.op, args, old.aux, old.value, old.type);
  }
}

bool Mutator::mutate(Function& f) {
  Graph out;
  std::vector<NodeId> map(f.graph.size(), 0);
  // The old nodes to rebuild: those the result reaches (or all), and the parameters, used or not: they
  // are the signature.
  std::vector<char> live = only_live_ ? live_nodes(f.graph, f.result) : std::vector<char>(f.graph.size(), 1);
  for (size_t i = 0; i < f.graph.size(); ++i)
    if (f.graph.node(static_cast<NodeId>(i)).op == Op::Param) live[i] = 1;
  bool changed = false;
  for (NodeId id = 0; id < f.graph.size(); ++id) {
    if (!live[id]) {
      changed = true;
      continue;
    }
    const Node& old = f.graph.node(id);
    std::array<NodeId, kMaxArgs> args{};
    for (int k = 0; k < old.nargs; ++k) args[k] = map[old.args[k]];
    NodeId nid = visit(out, old, std::span<const NodeId>(args.data(), old.nargs));
    map[id] = nid;
    if (!f.graph.name(id).empty()) out.set_name(nid, f.graph.name(id));
    const Node& now = out.node(nid);
    if (now.op != old.op || now.nargs != old.nargs || now.aux != old.aux || now.value != old.value || nid != id)
      changed = true;
    for (int k = 0; k < old.nargs; ++k)
      if (now.args[k] != args[k]) changed = true;
  }
  NodeId result = map[f.result];
  changed = changed || out.size() != f.graph.size();
  f.graph = std::move(out);
  f.result = result;
  return changed;
}

}  // namespace brdf::ir
