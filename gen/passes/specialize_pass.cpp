// gen/passes/specialize_pass.cpp — the decisions over the ranges of the original graph, then one memoised
// rebuild that applies them (a removed guard becomes its operand, a constant node its literal).
#include "gen/passes/specialize_pass.h"

#include <fmt/format.h>
#include <optional>

#include "gen/ir/mutator.h"

namespace brdf::passes {
namespace {
using namespace brdf::ir;

// |id| of |f| (in |m|) as people read it: the name the spec gave it, a literal, or the op (a call: the helper's
// name) over its operands, to |depth|.
std::string describe(const Module& m, const Function& f, NodeId id, int depth = 5) {
  const Graph& g = f.graph;
  const Node& n = g.node(id);
  if (!g.name(id).empty()) return g.name(id);
  if (n.op == Op::Const) return n.type.is_float() ? fmt::format("{}", n.value) : (n.value != 0 ? "true" : "false");
  if (depth == 0) return "...";
  std::vector<std::string> a;
  for (NodeId k : n.operands()) a.push_back(describe(m, f, k, depth - 1));
  const OpInfo& info = op_info(n.op);
  if (n.op == Op::Swizzle) {
    std::string s = a[0] + ".";
    for (int k = 0; k < swizzle_count(n.aux); ++k) s += "xyzw"[swizzle_component(n.aux, k)];
    return s;
  }
  if (n.op == Op::Neg) return "-" + a[0];
  if (n.op == Op::Select) return fmt::format("({} ? {} : {})", a[0], a[1], a[2]);
  if (info.arity == 2 && !has_flag(n.op, kIntrinsic)) return fmt::format("({} {} {})", a[0], info.token, a[1]);
  const std::string callee = n.op == Op::Construct ? to_string(n.type)
                             : n.op == Op::Call    ? m.at(n.aux).name
                                                   : std::string(info.token);
  return fmt::format("{}({})", callee, fmt::join(a, ", "));
}

struct Decision {
  enum Kind { Keep, Operand, Fold } kind = Keep;
  int operand = 0;
  float value = 0;
  std::string what, why;
};

class Decider {
 public:
  Decider(const Module& m, const Function& f, const std::vector<RangeValue>& r, SpecializeFault fault)
      : m_(m), f_(f), r_(r), fault_(fault), reads_param_(f.graph.size(), 0) {
    for (NodeId id = 0; id < f.graph.size(); ++id) {
      const Node& n = f.graph.node(id);
      reads_param_[id] = n.op == Op::Param;
      for (NodeId k : n.operands()) reads_param_[id] |= reads_param_[k];
    }
  }

  Decision decide(NodeId id) const {
    const Node& n = f_.graph.node(id);
    Decision d = guard(id, n);
    if (d.kind != Decision::Keep) return d;
    // A value over literals only is const-fold's to fold, or not (a literal the spec named stays a local).
    if (!reads_param_[id] || n.op == Op::Param || n.op == Op::Call || n.type != Type::f32()) return d;
    if (auto v = r_[id].c[0].single()) {
      d.kind = Decision::Fold, d.value = *v;
      d.what = fmt::format("{} -> {}", describe(m_, f_, id), fmt::format("{}", *v));
      d.why = fmt::format("it takes the one value {}", fmt::format("{}", *v));
    }
    return d;
  }

 private:
  const ValueRange& comp(const Node& n, int k, int i) const {
    return r_[n.args[k]].c[f_.graph.node(n.args[k]).type.width == 1 ? 0 : i];
  }
  std::string term(const Node& n, int k) const {
    const NodeId a = n.args[k];
    const std::string s = describe(m_, f_, a);
    if (f_.graph.node(a).op == Op::Const) return s;
    std::string ranges;
    for (int i = 0; i < f_.graph.node(a).type.width; ++i) ranges += (i ? ", " : "") + r_[a].c[i].to_string();
    return s + " in " + ranges;
  }
  // Whether x < y is never true (|never|) or always true, component by component over the node's width, with no
  // NaN and no two zeros of different signs that could meet.
  std::optional<bool> less(const Node& n, int x, int y) const {
    std::optional<bool> out;
    for (int i = 0; i < n.type.width; ++i) {
      const ValueRange &a = comp(n, x, i), &b = comp(n, y, i);
      if (a.nan || b.nan) return std::nullopt;
      const BoolRange c = RangeOps::lt(a, b);
      if (!c.decided()) return std::nullopt;
      if ((a.neg_zero && b.pos_zero) || (a.pos_zero && b.neg_zero)) return std::nullopt;
      if (out && *out != c.can_true) return std::nullopt;
      out = c.can_true;
    }
    return out;
  }
  bool same_type(const Node& n, int k) const { return f_.graph.node(n.args[k]).type == n.type; }

  Decision pick(const Node& n, int k, std::string why) const {
    Decision d{Decision::Operand, k, 0, "", std::move(why)};
    d.what = fmt::format("{} -> {}", describe(m_, f_, static_cast<NodeId>(&n - &f_.graph.node(0))),
                         describe(m_, f_, n.args[k]));
    return d;
  }

  Decision guard(NodeId id, const Node& n) const {
    switch (n.op) {
      case Op::Max: {  // max(a, b) = a < b ? b : a
        if (fault_ == SpecializeFault::MaxAlwaysRemoved && same_type(n, 0)) return pick(n, 0, "(fault injected)");
        const std::optional<bool> l = less(n, 0, 1);
        if (l == false && same_type(n, 0))
          return pick(n, 0, fmt::format("{} is never below {}", term(n, 0), term(n, 1)));
        if (l == true && same_type(n, 1))
          return pick(n, 1, fmt::format("{} is always below {}", term(n, 0), term(n, 1)));
        return {};
      }
      case Op::Min: {  // min(a, b) = b < a ? b : a
        const std::optional<bool> l = less(n, 1, 0);
        if (l == false && same_type(n, 0))
          return pick(n, 0, fmt::format("{} is never above {}", term(n, 0), term(n, 1)));
        if (l == true && same_type(n, 1))
          return pick(n, 1, fmt::format("{} is always above {}", term(n, 0), term(n, 1)));
        return {};
      }
      case Op::Clamp:
      case Op::Saturate: {  // min(max(x, lo), hi): both guards never trigger
        const bool sat = n.op == Op::Saturate;
        for (int i = 0; i < n.type.width; ++i) {
          const ValueRange& x = comp(n, 0, i);
          const ValueRange lo = sat ? ValueRange::point(0) : comp(n, 1, i);
          const ValueRange hi = sat ? ValueRange::point(1) : comp(n, 2, i);
          if (!inside(x, lo, hi)) return {};
        }
        return pick(n, 0,
                    sat ? fmt::format("{} lies within [0, 1]", term(n, 0))
                        : fmt::format("{} lies within [{}, {}]", term(n, 0), describe(m_, f_, n.args[1]),
                                      describe(m_, f_, n.args[2])));
      }
      case Op::Select: {
        const BoolRange& c = r_[n.args[0]].b;
        if (!c.decided()) return {};
        const Node& cn = f_.graph.node(n.args[0]);
        std::string why = fmt::format("{} is always {}", describe(m_, f_, n.args[0]), c.can_true ? "true" : "false");
        if (has_flag(cn.op, kCompare)) why += fmt::format(" ({}; {})", term(cn, 0), term(cn, 1));
        return pick(n, c.can_true ? 1 : 2, why);
      }
      default: (void)id; return {};
    }
  }

  static bool inside(const ValueRange& x, const ValueRange& lo, const ValueRange& hi) {
    auto never_less = [](const ValueRange& a, const ValueRange& b) {
      if (a.nan || b.nan || !RangeOps::lt(a, b).decided() || RangeOps::lt(a, b).can_true) return false;
      return !((a.neg_zero && b.pos_zero) || (a.pos_zero && b.neg_zero));
    };
    return never_less(x, lo) && never_less(hi, x);
  }

  // (a Decider over one function's ranges)
  const Module& m_;
  const Function& f_;
  const std::vector<RangeValue>& r_;
  SpecializeFault fault_;
  std::vector<char> reads_param_;  // per node: whether it reads a parameter
};

// Applies the decisions: a removed guard becomes its (rebuilt) operand, a constant node its literal.
class Applier : public Mutator {
 public:
  Applier(const Function& f, const std::vector<Decision>& d) : Mutator(true), f_(f), d_(d) {}

 protected:
  NodeId visit(Graph& out, const Node& old, std::span<const NodeId> args) override {
    const Decision& d = d_[static_cast<NodeId>(&old - &f_.graph.node(0))];  // (|old| lies in f_'s graph)
    switch (d.kind) {
      case Decision::Operand: return args[d.operand];
      case Decision::Fold: return out.constant(d.value);
      case Decision::Keep: break;
    }
    return Mutator::visit(out, old, args);
  }

 private:
  const Function& f_;
  const std::vector<Decision>& d_;
};

}  // namespace

Status SpecializePass::run(ir::Module& m) {
  changes_.clear();
  if (fn_ >= m.size()) return Status::Failure;
  Function& f = m.at(fn_);
  std::vector<Decision> decisions(f.graph.size());
  try {
    const std::vector<RangeValue> ranges = analyse_ranges(m, fn_, params_);
    Decider decider(m, f, ranges, fault_);
    for (NodeId id = 0; id < f.graph.size(); ++id) decisions[id] = decider.decide(id);
  } catch (const std::exception&) {
    return Status::Failure;
  }
  // The nodes the result still reaches once the decisions apply (users come after their operands): only
  // their changes are recorded.
  std::vector<char> live(f.graph.size(), 0);
  live[f.result] = 1;
  for (NodeId id = static_cast<NodeId>(f.graph.size()); id-- > 0;) {
    if (!live[id]) continue;
    const Decision& d = decisions[id];
    const Node& n = f.graph.node(id);
    if (d.kind == Decision::Operand) live[n.args[d.operand]] = 1;
    if (d.kind == Decision::Keep)
      for (NodeId k : n.operands()) live[k] = 1;
    if (d.kind != Decision::Keep) changes_.push_back({f.name, d.what, d.why + " " + over_});
  }
  std::reverse(changes_.begin(), changes_.end());
  if (changes_.empty()) return Status::Unchanged;
  for (NodeId id = 0; id < f.graph.size(); ++id)
    if (!live[id]) decisions[id] = {};  // (not reached: nothing to apply)
  Applier(f, decisions).mutate(f);
  Mutator().mutate(f);  // drops what the removed guards left unreached
  return Status::Changed;
}

}  // namespace brdf::passes
