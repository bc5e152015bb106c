// gen/passes/exact_op_pass.cpp — the exact-op rewrite, one scalar component at a time.
#include "gen/passes/exact_op_pass.h"

#include <array>
#include <stdexcept>
#include <vector>

#include "gen/ir/mutator.h"

namespace brdf::passes {
using ir::Graph;
using ir::Node;
using ir::NodeId;
using ir::Op;

std::optional<uint32_t> ExactOpFunctions::of(Op op) const {
  switch (op) {
    case Op::Pow: return pow;
    case Op::Exp: return exp;
    case Op::Exp2: return exp2;
    case Op::Log: return log;
    case Op::Log2: return log2;
    case Op::Rsqrt: return rsqrt;
    default: return std::nullopt;
  }
}

namespace {

struct MissingHelper : std::runtime_error {
  using std::runtime_error::runtime_error;
};

class ExactOpMutator : public ir::Mutator {
 public:
  explicit ExactOpMutator(const ExactOpFunctions& f) : f_(f) {}

 protected:
  NodeId visit(Graph& out, const Node& old, std::span<const NodeId> args) override {
    const int w = old.type.width;
    auto comp = [&](size_t k, int i) {  // component i of operand k; a scalar operand broadcasts
      NodeId a = args[k];
      if (out.node(a).type.width == 1) return a;
      const std::array<int, 1> c{i};
      return out.make(Op::Swizzle, std::array{a}, ir::pack_swizzle(c));
    };
    auto per_component = [&](auto scalar) {
      std::vector<NodeId> parts;
      for (int i = 0; i < w; ++i) parts.push_back(scalar(i));
      return w == 1 ? parts[0] : out.make(Op::Construct, parts);
    };
    auto call = [&](Op op, std::span<const NodeId> a) {
      auto fn = f_.of(op);
      if (!fn) throw MissingHelper("no exact-op helper for " + std::string(ir::op_info(op).name));
      return out.make(Op::Call, a, *fn, 0, ir::Type::f32());
    };
    auto bin = [&](Op op, NodeId a, NodeId b) { return out.make(op, std::array{a, b}); };
    auto min = [&](NodeId x, NodeId y) { return out.make(Op::Select, std::array{bin(Op::Lt, y, x), y, x}); };
    auto max = [&](NodeId x, NodeId y) { return out.make(Op::Select, std::array{bin(Op::Lt, x, y), y, x}); };
    auto dot = [&](NodeId a, NodeId b, int width) {
      auto at = [&](NodeId v, int i) {
        const std::array<int, 1> c{i};
        return out.make(Op::Swizzle, std::array{v}, ir::pack_swizzle(c));
      };
      NodeId s = bin(Op::Mul, at(a, 0), at(b, 0));
      for (int i = 1; i < width; ++i) s = bin(Op::Add, s, bin(Op::Mul, at(a, i), at(b, i)));
      return s;
    };
    switch (old.op) {
      case Op::Pow: return per_component([&](int i) { return call(old.op, std::array{comp(0, i), comp(1, i)}); });
      case Op::Exp:
      case Op::Exp2:
      case Op::Log:
      case Op::Log2:
      case Op::Rsqrt: return per_component([&](int i) { return call(old.op, std::array{comp(0, i)}); });
      case Op::Rcp: return per_component([&](int i) { return bin(Op::Div, out.constant(1.0f), comp(0, i)); });
      case Op::Min: return per_component([&](int i) { return min(comp(0, i), comp(1, i)); });
      case Op::Max: return per_component([&](int i) { return max(comp(0, i), comp(1, i)); });
      case Op::Clamp: return per_component([&](int i) { return min(max(comp(0, i), comp(1, i)), comp(2, i)); });
      case Op::Saturate:
        return per_component([&](int i) { return min(max(comp(0, i), out.constant(0.0f)), out.constant(1.0f)); });
      case Op::Lerp:
        return per_component([&](int i) {
          return bin(Op::Add, comp(0, i), bin(Op::Mul, bin(Op::Sub, comp(1, i), comp(0, i)), comp(2, i)));
        });
      case Op::Dot: return dot(args[0], args[1], out.node(args[0]).type.width);
      case Op::Length: return out.make(Op::Sqrt, std::array{dot(args[0], args[0], out.node(args[0]).type.width)});
      case Op::Normalize: {
        NodeId s = call(Op::Rsqrt, std::array{dot(args[0], args[0], w)});
        return per_component([&](int i) { return bin(Op::Mul, comp(0, i), s); });
      }
      default: return Mutator::visit(out, old, args);
    }
  }

 private:
  const ExactOpFunctions& f_;
};

}  // namespace

Status ExactOpPass::run(ir::Module& m) {
  const std::array helpers{functions_.pow, functions_.exp,  functions_.exp2,
                           functions_.log, functions_.log2, functions_.rsqrt};
  bool changed = false;
  try {
    for (uint32_t i = 0; i < m.size(); ++i) {
      bool helper = false;
      for (const auto& h : helpers) helper = helper || h == i;
      if (!helper) changed |= ExactOpMutator(functions_).mutate(m.at(i));
    }
  } catch (const MissingHelper&) {
    return Status::Failure;
  }
  return changed ? Status::Changed : Status::Unchanged;
}

}  // namespace brdf::passes
