// gen/ir/graph.h — one function body as a typed SSA graph of immutable, hash-consed nodes.
// Nodes are created only through Graph::make, which infers and checks the result type and returns the
// existing node for a structurally identical request: common subexpressions are shared by construction.
#pragma once
#include <array>
#include <cstdint>
#include <span>
#include <string>
#include <unordered_map>
#include <vector>

#include "gen/ir/op.h"
#include "gen/ir/type.h"

namespace brdf::ir {

using NodeId = uint32_t;
constexpr int kMaxArgs = 4;

struct Node {
  Op op;
  Type type;
  uint8_t nargs = 0;
  std::array<NodeId, kMaxArgs> args{};
  uint32_t aux = 0;  // Param: index; Swizzle: packed components; Call: callee; Const: 1 = named symbol
  float value = 0;   // Const: the literal (Bool: 0 or 1)

  std::span<const NodeId> operands() const { return {args.data(), nargs}; }
};

// Swizzle components packed in aux: count in bits 0..2, component k in bits 3+2k..4+2k.
uint32_t pack_swizzle(std::span<const int> comps);
int swizzle_count(uint32_t aux);
int swizzle_component(uint32_t aux, int k);

class Graph {
 public:
  // Type-checked, hash-consed construction. |callee_type| is the result type of a Call.
  NodeId make(Op op, std::span<const NodeId> args, uint32_t aux = 0, float value = 0, Type call_type = {});
  NodeId param(uint32_t index, Type t);
  NodeId constant(float v, Type t = Type::f32(), bool symbol = false);

  const Node& node(NodeId id) const { return nodes_[id]; }
  size_t size() const { return nodes_.size(); }

  // The name the spec gave a value ("d", "a2", "PI"); the first name given wins.
  const std::string& name(NodeId id) const { return names_[id]; }
  void set_name(NodeId id, std::string name);

 private:
  NodeId intern(const Node& n);

  std::vector<Node> nodes_;
  std::vector<std::string> names_;
  std::unordered_map<std::string, NodeId> memo_;  // structural key → node
};

// Which nodes of |g| node |result| reaches, itself included (live[id] != 0): one backward sweep, since
// every operand is created before its users.
std::vector<char> live_nodes(const Graph& g, NodeId result);

// The result type of |op| over |args|, or a DslError naming the mismatch.
Type infer_type(Op op, std::span<const Type> args, uint32_t aux);

}  // namespace brdf::ir
