// gen/ir/mutator.h — rebuilds a function's graph node by node into a fresh graph (Halide's IRGraphMutator
// shape): each old node is visited once, its operands already rebuilt, and the result memoised, so shared
// subexpressions are rewritten once. Rebuilding goes through Graph::make, so it re-hash-conses.
#pragma once
#include <span>
#include <vector>

#include "gen/ir/module.h"

namespace brdf::ir {

class Mutator {
 public:
  // |only_live|: rebuild only the nodes the result reaches (so dead code is dropped).
  explicit Mutator(bool only_live = true) : only_live_(only_live) {}
  virtual ~Mutator() = default;
  // Rebuilds |f| in place; returns true when the graph changed (node count or any node).
  bool mutate(Function& f);

 protected:
  // Builds the replacement of |old| into |out|, whose operands are already rebuilt as |args|.
  // The default rebuilds the same op.
  virtual NodeId visit(Graph& out, const Node& old, std::span<const NodeId> args);

 private:
  bool only_live_;
};

}  // namespace brdf::ir
