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

std::vector<char> Mutator::live_nodes(const Function& f) const {
  std::vector<char> live(f.graph.size(), only_live_ ? 0 : 1);
  live[f.result] = 1;
  for (size_t i = f.graph.size(); i-- > 0;)
    if (live[i])
      for (NodeId a : f.graph.node(static_cast<NodeId>(i)).operands()) live[a] = 1;
  // Parameters stay, used or not: they are the signature.
  for (size_t i = 0; i < f.graph.size(); ++i)
    if (f.graph.node(static_cast<NodeId>(i)).op == Op::Param) live[i] = 1;
  return live;
}

bool Mutator::mutate(Function& f) {
  Graph out;
  std::vector<NodeId> map(f.graph.size(), 0);
  std::vector<char> live = live_nodes(f);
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
