// gen/passes/const_fold_pass.cpp — bit-exact literal folding as a graph mutator.
#include "gen/passes/const_fold_pass.h"

#include <bit>
#include <optional>

#include "gen/ir/float_semantics.h"
#include "gen/ir/mutator.h"

namespace brdf::passes {
namespace {
using namespace brdf::ir;

class Folder : public Mutator {
 public:
  Folder() : Mutator(/*only_live=*/false) {}  // dead leftovers are DCE's job
  bool folded() const { return folded_; }

 protected:
  NodeId visit(Graph& out, const Node& old, std::span<const NodeId> a) override {
    NodeId r = fold(out, old, a);
    if (r == kNoFold) return Mutator::visit(out, old, a);
    folded_ = true;
    return r;
  }

 private:
  static constexpr NodeId kNoFold = ~NodeId{0};
  bool folded_ = false;

  NodeId fold(Graph& out, const Node& old, std::span<const NodeId> a) {
    // A literal the spec named (let("F0", 0.04f)) is a local of the output, not a literal to fold away.
    auto lit = [&](int k) -> std::optional<float> {
      const Node& n = out.node(a[k]);
      if (n.op == Op::Const && n.aux == 0 && n.type == Type::f32() && out.name(a[k]).empty()) return n.value;
      return std::nullopt;
    };
    auto is = [&](int k, float v) {
      auto x = lit(k);
      return x && std::bit_cast<uint32_t>(*x) == std::bit_cast<uint32_t>(v);
    };
    auto same_type = [&](int k) { return out.node(a[k]).type == old.type; };
    const bool scalar = old.type == Type::f32();
    switch (old.op) {
      case Op::Neg:
        if (auto x = lit(0)) return out.constant(-*x);
        break;
      case Op::Add:
      case Op::Sub:
      case Op::Mul:
        if (scalar && lit(0) && lit(1)) {
          float x = *lit(0), y = *lit(1);
          return out.constant(old.op == Op::Add ? x + y : old.op == Op::Sub ? x - y : x * y);
        }
        if (old.op == Op::Mul && is(1, 1.0f) && same_type(0)) return a[0];
        if (old.op == Op::Mul && is(0, 1.0f) && same_type(1)) return a[1];
        if (old.op == Op::Sub && is(1, 0.0f) && same_type(0)) return a[0];
        break;
      case Op::Div:
        if (is(1, 1.0f) && same_type(0)) return a[0];
        break;
      case Op::Min:
        if (scalar && lit(0) && lit(1)) return out.constant(brdf::min(*lit(0), *lit(1)));
        break;
      case Op::Max:
        if (scalar && lit(0) && lit(1)) return out.constant(brdf::max(*lit(0), *lit(1)));
        break;
      case Op::Abs:
        if (scalar && lit(0)) return out.constant(brdf::abs(*lit(0)));
        break;
      case Op::Saturate:
        if (scalar && lit(0)) return out.constant(brdf::saturate(*lit(0)));
        break;
      case Op::Clamp:
        if (scalar && lit(0) && lit(1) && lit(2)) return out.constant(brdf::clamp(*lit(0), *lit(1), *lit(2)));
        break;
      case Op::Select: {
        const Node& c = out.node(a[0]);
        if (c.op == Op::Const) return c.value != 0 ? a[1] : a[2];
        break;
      }
      case Op::Swizzle: {
        const Node& v = out.node(a[0]);
        if (v.op == Op::Construct && swizzle_count(old.aux) == 1) return v.args[swizzle_component(old.aux, 0)];
        break;
      }
      case Op::Lt:
      case Op::Le:
      case Op::Gt:
      case Op::Ge:
      case Op::Eq:
      case Op::Ne:
        if (lit(0) && lit(1)) return out.constant(compare(old.op, *lit(0), *lit(1)) ? 1.0f : 0.0f, Type::boolean());
        break;
      default: break;
    }
    return kNoFold;
  }

  static bool compare(Op op, float x, float y) {
    switch (op) {
      case Op::Lt: return x < y;
      case Op::Le: return x <= y;
      case Op::Gt: return x > y;
      case Op::Ge: return x >= y;
      case Op::Eq: return x == y;
      default: return x != y;
    }
  }
};

}  // namespace

Status ConstFoldPass::run(ir::Module& m) {
  bool changed = false;
  for (uint32_t i = 0; i < m.size(); ++i) {
    Folder folder;
    size_t before = m.at(i).graph.size();
    folder.mutate(m.at(i));
    changed |= folder.folded() || m.at(i).graph.size() != before;
  }
  return changed ? Status::Changed : Status::Unchanged;
}

}  // namespace brdf::passes
