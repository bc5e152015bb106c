// gen/ir/graph.cpp — hash-consed node construction and the type rules of every op.
#include "gen/ir/graph.h"

#include <fmt/format.h>
#include <bit>
#include <cstring>

#include "gen/ir/diagnostics.h"

namespace brdf {
DslError::DslError(Diag id, const std::string& what)
    : std::runtime_error(fmt::format("BRDF{:04d}: {}", static_cast<int>(id), what)), id_(id) {}
}  // namespace brdf

namespace brdf::ir {

uint32_t pack_swizzle(std::span<const int> comps) {
  uint32_t aux = static_cast<uint32_t>(comps.size());
  for (size_t k = 0; k < comps.size(); ++k) aux |= static_cast<uint32_t>(comps[k]) << (3 + 2 * k);
  return aux;
}
int swizzle_count(uint32_t aux) { return static_cast<int>(aux & 7u); }
int swizzle_component(uint32_t aux, int k) { return static_cast<int>((aux >> (3 + 2 * k)) & 3u); }

namespace {

[[noreturn]] void mismatch(Op op, std::span<const Type> args) {
  std::string types;
  for (Type t : args) types += (types.empty() ? "" : ", ") + to_string(t);
  throw DslError(Diag::TypeMismatch, fmt::format("'{}' cannot take ({})", op_info(op).name, types));
}

// Same width, or one side scalar: the result has the wider width.
bool broadcast(Type a, Type b, Type& out) {
  if (!a.is_float() || !b.is_float()) return false;
  if (a.width != b.width && a.width != 1 && b.width != 1) return false;
  out = Type::f32(std::max(a.width, b.width));
  return true;
}

}  // namespace

Type infer_type(Op op, std::span<const Type> a, uint32_t aux) {
  const OpInfo& info = op_info(op);
  if (info.arity >= 0 && static_cast<int>(a.size()) != info.arity)
    throw DslError(Diag::BadArity, fmt::format("'{}' takes {} operands, not {}", info.name, info.arity, a.size()));
  Type out;
  switch (op) {
    case Op::Param:
    case Op::Const:
    case Op::Call: internal_check(false) << "leaf and call types are given, not inferred"; return {};
    case Op::Neg:
    case Op::Saturate:
    case Op::Abs:
    case Op::Sqrt:
    case Op::Rsqrt:
    case Op::Rcp:
    case Op::Exp:
    case Op::Exp2:
    case Op::Log:
    case Op::Log2:
      if (!a[0].is_float()) mismatch(op, a);
      return a[0];
    case Op::Add:
    case Op::Sub:
    case Op::Mul:
    case Op::Div:
    case Op::Min:
    case Op::Max:
      if (!broadcast(a[0], a[1], out)) mismatch(op, a);
      return out;
    case Op::Pow:
      if (!a[0].is_float() || a[0] != a[1]) mismatch(op, a);
      return a[0];
    case Op::Lt:
    case Op::Le:
    case Op::Gt:
    case Op::Ge:
    case Op::Eq:
    case Op::Ne:
      if (a[0] != Type::f32() || a[1] != Type::f32()) mismatch(op, a);
      return Type::boolean();
    case Op::Select:
      if (a[0] != Type::boolean() || a[1] != a[2]) mismatch(op, a);
      return a[1];
    case Op::Clamp:
      if (!a[0].is_float() || !a[1].is_float() || !a[2].is_float() || a[1] != a[2] || (a[1].width != 1 && a[1] != a[0]))
        mismatch(op, a);
      return a[0];
    case Op::Lerp:
      if (!a[0].is_float() || a[0] != a[1] || !a[2].is_float() || (a[2].width != 1 && a[2] != a[0])) mismatch(op, a);
      return a[0];
    case Op::Dot:
      if (!a[0].is_float() || a[0] != a[1] || a[0].width < 2) mismatch(op, a);
      return Type::f32();
    case Op::Length:
      if (!a[0].is_float() || a[0].width < 2) mismatch(op, a);
      return Type::f32();
    case Op::Normalize:
      if (!a[0].is_float() || a[0].width < 2) mismatch(op, a);
      return a[0];
    case Op::Swizzle: {
      int n = swizzle_count(aux);
      if (!a[0].is_float() || n < 1 || n > 4) mismatch(op, a);
      for (int k = 0; k < n; ++k)
        if (swizzle_component(aux, k) >= a[0].width)
          throw DslError(Diag::BadSwizzle, fmt::format("swizzle component {} of a {}",
                                                       "xyzw"[swizzle_component(aux, k)], to_string(a[0])));
      return Type::f32(static_cast<uint8_t>(n));
    }
    case Op::Construct:
      if (a.size() < 2 || a.size() > 4) mismatch(op, a);
      for (Type t : a)
        if (t != Type::f32()) mismatch(op, a);
      return Type::f32(static_cast<uint8_t>(a.size()));
  }
  internal_check(false) << "unknown op";
  return {};
}

std::vector<char> live_nodes(const Graph& g, NodeId result) {
  std::vector<char> live(g.size(), 0);
  live[result] = 1;
  for (size_t i = g.size(); i-- > 0;)
    if (live[i])
      for (NodeId a : g.node(static_cast<NodeId>(i)).operands()) live[a] = 1;
  return live;
}

NodeId Graph::intern(const Node& n) {
  std::string key(sizeof(Node), '\0');
  Node clean{};  // zero padding so the key is the node's fields alone
  clean.op = n.op;
  clean.type = n.type;
  clean.nargs = n.nargs;
  clean.args = n.args;
  clean.aux = n.aux;
  clean.value = n.value;
  std::memset(key.data(), 0, key.size());
  std::memcpy(key.data(), &clean.op, sizeof clean.op);
  size_t at = 1;
  std::memcpy(key.data() + at, &clean.type, sizeof clean.type), at += sizeof clean.type;
  std::memcpy(key.data() + at, &clean.nargs, 1), at += 1;
  std::memcpy(key.data() + at, clean.args.data(), sizeof clean.args), at += sizeof clean.args;
  std::memcpy(key.data() + at, &clean.aux, 4), at += 4;
  uint32_t bits = std::bit_cast<uint32_t>(clean.value);
  std::memcpy(key.data() + at, &bits, 4), at += 4;
  key.resize(at);
  auto [it, inserted] = memo_.try_emplace(std::move(key), static_cast<NodeId>(nodes_.size()));
  if (inserted) {
    nodes_.push_back(clean);
    names_.emplace_back();
  }
  return it->second;
}

NodeId Graph::make(Op op, std::span<const NodeId> args, uint32_t aux, float value, Type call_type) {
  internal_check(args.size() <= kMaxArgs) << "too many operands for " << op_info(op).name;
  Node n;
  n.op = op;
  n.nargs = static_cast<uint8_t>(args.size());
  for (size_t i = 0; i < args.size(); ++i) {
    internal_check(args[i] < nodes_.size()) << "operand from another graph";
    n.args[i] = args[i];
  }
  n.aux = aux;
  n.value = value;
  if (op == Op::Call) {
    n.type = call_type;
  } else {
    std::array<Type, kMaxArgs> types{};
    for (size_t i = 0; i < args.size(); ++i) types[i] = nodes_[args[i]].type;
    n.type = infer_type(op, std::span(types.data(), args.size()), aux);
  }
  return intern(n);
}

NodeId Graph::param(uint32_t index, Type t) {
  Node n;
  n.op = Op::Param;
  n.type = t;
  n.aux = index;
  return intern(n);
}

NodeId Graph::constant(float v, Type t, bool symbol) {
  Node n;
  n.op = Op::Const;
  n.type = t;
  n.value = v;
  n.aux = symbol ? 1 : 0;
  return intern(n);
}

void Graph::set_name(NodeId id, std::string name) {
  if (names_[id].empty()) names_[id] = std::move(name);
}

}  // namespace brdf::ir
