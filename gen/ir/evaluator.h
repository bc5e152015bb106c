// gen/ir/evaluator.h — one generic interpreter of the IR over many numeric types (Dr.Jit style).
// |Ops| supplies the scalar type T, the Bool type B and every scalar op; vector ops are component-wise
// and the composite intrinsics are formulas over scalar ops: dot sums left to right, length = sqrt(dot),
// normalize = v * rsqrt(dot). A float Ops with the C++ target's semantics lives in float_evaluator.h.
#pragma once
#include <algorithm>
#include <array>
#include <deque>
#include <new>
#include <span>
#include <type_traits>
#include <utility>
#include <vector>

#include "gen/ir/diagnostics.h"
#include "gen/ir/module.h"

namespace brdf::ir {

template <class T, class B>
struct Value {
  std::array<T, 4> c{};
  B b{};
};

template <class Ops>
class Evaluator {
 public:
  using T = typename Ops::T;
  using B = typename Ops::B;
  using V = Value<T, B>;

  explicit Evaluator(const Module& m, Ops ops = {}) : module_(m), ops_(ops), plans_(m.size()) {}

  // Evaluates function |fn| of the module on |args| (one Value per parameter). Components past the
  // result's width are left default.
  V run(uint32_t fn, std::span<const V> args) {
    const Function& f = module_.at(fn);
    internal_check(args.size() == f.params.size()) << f.name << ": wrong argument count";
    top_args_.clear();
    for (const V& a : args) top_args_.push_back(&a);
    V out;
    run_into(fn, top_args_.data(), out);
    return out;
  }

  // Every node's value of function |fn| on |args|, dead nodes too, by node id: an analysis's view of the
  // whole graph (gen/passes/range_analysis.h). Callees are evaluated as run() does, their nodes not kept.
  std::vector<V> run_every_node(uint32_t fn, std::span<const V> args) {
    const Function& f = module_.at(fn);
    internal_check(args.size() == f.params.size()) << f.name << ": wrong argument count";
    std::vector<V> vals(f.graph.size());
    std::vector<const V*> at(f.graph.size());
    for (NodeId id = 0; id < f.graph.size(); ++id) {
      const Node& n = f.graph.node(id);
      if (n.op == Op::Param)
        vals[id] = args[n.aux];
      else
        eval_node(f.graph, n, at, vals[id]);
      at[id] = &vals[id];
    }
    return vals;
  }

  Ops& ops() { return ops_; }
  const Module& module() const { return module_; }

 private:
  // The body of run(): |args| points at one Value per parameter, and the result goes into |out|. Values
  // over many lanes (gen/ir/lanes.h) are large, so nothing is copied that need not be: a parameter or
  // an operand is read where it lies (through |at|, one pointer per node), and a call passes pointers.
  void run_into(uint32_t fn, const V* const* args, V& out) {
    const Function& f = module_.at(fn);
    const std::vector<NodeId>& order = plan(fn);
    // One scratch buffer per call depth, reused across runs (helpers call recursively).
    if (scratch_.size() <= depth_) scratch_.emplace_back(), at_.emplace_back();
    std::vector<V>& vals = scratch_[depth_];
    std::vector<const V*>& at = at_[depth_];
    if (vals.size() < f.graph.size()) vals.resize(f.graph.size()), at.resize(f.graph.size());
    ++depth_;
    for (NodeId id : order) {
      const Node& n = f.graph.node(id);
      if (n.op == Op::Param) {
        at[id] = args[n.aux];
      } else {
        eval_node(f.graph, n, at, vals[id]);
        at[id] = &vals[id];
      }
    }
    --depth_;
    const V& result = *at[f.result];
    if (f.result_type.is_float()) {
      for (int i = 0; i < std::min<int>(f.result_type.width, 4); ++i) out.c[i] = result.c[i];
    } else {
      out.b = result.b;
    }
  }

  // The nodes reachable from the result, in topological (creation) order.
  const std::vector<NodeId>& plan(uint32_t fn) {
    std::vector<NodeId>& p = plans_[fn];
    if (!p.empty()) return p;
    const Function& f = module_.at(fn);
    const std::vector<char> live = live_nodes(f.graph, f.result);
    for (size_t i = 0; i < live.size(); ++i)
      if (live[i]) p.push_back(static_cast<NodeId>(i));
    return p;
  }

  // Writes node |n|'s value into |r| (its slot in |vals|, distinct from every operand's): in place, since a
  // value over many lanes (gen/ir/lanes.h) is large to copy. Components past the node's width are stale.
  // One case per op of ops.def, formed from its |eval| and |member| columns.
  void eval_node(const Graph& g, const Node& n, const std::vector<const V*>& at, V& r) {
    const int w = std::min<int>(n.type.width, 4);  // (the bound tells GCC's -Wstringop-overflow too)
    auto arg = [&](int k) -> const V& { return *at[n.args[k]]; };
    // Component i of operand k, broadcasting a scalar operand.
    auto comp = [&](int k, int i) -> const T& {
      const Node& a = g.node(n.args[k]);
      return arg(k).c[a.type.width == 1 ? 0 : i];
    };
    // f over the operands |k...|, component by component.
    auto map = [&]<int... k>(std::integer_sequence<int, k...>, auto f) {
      for (int i = 0; i < w; ++i) put(r.c[i], [&] { return f(comp(k, i)...); });
    };
    Ops& o = ops_;
#define BRDF_EVAL_map(member, arity) \
  map(std::make_integer_sequence<int, arity>{}, [&](const auto&... x) { return o.member(x...); })
#define BRDF_EVAL_compare(member, arity) r.b = o.member(arg(0).c[0], arg(1).c[0])
#define BRDF_EVAL_swapped(member, arity) r.b = o.member(arg(1).c[0], arg(0).c[0])
#define BRDF_EVAL_select(member, arity) \
  for (int i = 0; i < w; ++i) r.c[i] = o.member(arg(0).b, arg(1).c[i], arg(2).c[i])
#define BRDF_EVAL_constant(member, arity) \
  if (!n.type.is_float())                 \
    r.b = o.bool_##member(n.value != 0);  \
  else                                    \
    r.c[0] = constant(n)
#define BRDF_EVAL_own(member, arity) eval_##member(g, n, at, r)
#define BRDF_OP(name, token, prec, arity, flags, eval, member) \
  case Op::name: BRDF_EVAL_##eval(member, arity); return;
    switch (n.op) {
#include "gen/ir/ops.def"
    }
#undef BRDF_OP
#undef BRDF_EVAL_own
#undef BRDF_EVAL_constant
#undef BRDF_EVAL_select
#undef BRDF_EVAL_swapped
#undef BRDF_EVAL_compare
#undef BRDF_EVAL_map
    internal_check(false) << "unknown op";
  }

  // A float constant: a named symbol (PI, aux 1) through Ops's |symbol| where it has one (an analysis may
  // take a symbol as the floats around its value, since a target may spell it in more digits), else its value.
  T constant(const Node& n) {
    if constexpr (requires { ops_.symbol(n.value); }) {
      if (n.aux == 1) return ops_.symbol(n.value);
    }
    return ops_.constant(n.value);
  }

  // The ops of eval |own| (ops.def), with eval_node's arguments.
  void eval_param(const Graph&, const Node&, const std::vector<const V*>&, V&) {
    internal_check(false) << "a parameter is not evaluated";  // (run_into points at the argument)
  }
  void eval_dot(const Graph& g, const Node& n, const std::vector<const V*>& at, V& r) {
    r.c[0] = dot(*at[n.args[0]], *at[n.args[1]], g.node(n.args[0]).type.width);
  }
  void eval_length(const Graph& g, const Node& n, const std::vector<const V*>& at, V& r) {
    r.c[0] = ops_.sqrt(dot(*at[n.args[0]], *at[n.args[0]], g.node(n.args[0]).type.width));
  }
  void eval_normalize(const Graph&, const Node& n, const std::vector<const V*>& at, V& r) {
    const int w = std::min<int>(n.type.width, 4);
    const V& a = *at[n.args[0]];
    // Ops may say how a component is formed from the squared length (the Vulkan bound inherits from
    // x / length(x)); by default it is x * rsqrt(dot), as the C++ target computes it.
    T d = dot(a, a, w);
    if constexpr (requires { ops_.normalize_component(d, d); }) {
      for (int i = 0; i < w; ++i) r.c[i] = ops_.normalize_component(a.c[i], d);
    } else {
      T s = ops_.rsqrt(d);
      for (int i = 0; i < w; ++i) r.c[i] = ops_.mul(a.c[i], s);
    }
  }
  void eval_swizzle(const Graph&, const Node& n, const std::vector<const V*>& at, V& r) {
    const int w = std::min<int>(n.type.width, 4);
    for (int i = 0; i < w; ++i) r.c[i] = at[n.args[0]]->c[swizzle_component(n.aux, i)];
  }
  void eval_construct(const Graph&, const Node& n, const std::vector<const V*>& at, V& r) {
    const int w = std::min<int>(n.type.width, 4);
    for (int i = 0; i < w; ++i) r.c[i] = at[n.args[i]]->c[0];
  }
  void eval_call(const Graph&, const Node& n, const std::vector<const V*>& at, V& r) {
    internal_check(n.nargs == static_cast<int>(module_.at(n.aux).params.size()))
        << module_.at(n.aux).name << ": wrong argument count";
    std::array<const V*, kMaxArgs> call_args{};
    for (int k = 0; k < std::min<int>(n.nargs, kMaxArgs); ++k) call_args[k] = at[n.args[k]];
    run_into(n.aux, call_args.data(), r);
  }

  // slot = make(): for a trivially destructible T the result is built in the slot itself (guaranteed
  // elision: a wide lane value is not copied), else assigned.
  template <class F>
  static void put(T& slot, F make) {
    if constexpr (std::is_trivially_destructible_v<T>)
      ::new (static_cast<void*>(&slot)) T(make());
    else
      slot = make();
  }

  T dot(const V& a, const V& b, int w) {
    T s = ops_.mul(a.c[0], b.c[0]);
    for (int i = 1; i < w; ++i) s = ops_.add(s, ops_.mul(a.c[i], b.c[i]));
    return s;
  }

 private:
  const Module& module_;
  Ops ops_;
  std::vector<std::vector<NodeId>> plans_;
  std::deque<std::vector<V>> scratch_;    // deque: references stay valid as calls nest deeper
  std::deque<std::vector<const V*>> at_;  // per depth: where each node's value lies
  std::vector<const V*> top_args_;        // run()'s arguments (reused: no allocation per run)
  size_t depth_ = 0;
};

}  // namespace brdf::ir
