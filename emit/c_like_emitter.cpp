// emit/c_like_emitter.cpp — traversal, local naming, precedence and layout shared by every target.
#include "emit/c_like_emitter.h"

#include <fmt/format.h>
#include <set>

#include "gen/ir/diagnostics.h"
#include "gen/passes/dependency_closure.h"

namespace brdf::emit {
using ir::Node;
using ir::NodeId;
using ir::Op;
using ir::Prec;

namespace {
struct Printed {
  std::string text;
  Prec prec;
};
std::string wrap(const Printed& p, Prec need) { return p.prec < need ? "(" + p.text + ")" : p.text; }
Prec tighter(Prec p) { return static_cast<Prec>(static_cast<int>(p) + 1); }
}  // namespace

std::string CLikeEmitter::decimal(float v) {
  std::string s = fmt::format("{}", v);
  if (s.find_first_of(".en") == std::string::npos) s += ".0";
  return s;
}

bool CLikeEmitter::defines_impl(const ir::Function& f, const EmitOptions&) const {
  return f.origin != ir::Origin::Term;
}
bool CLikeEmitter::defines_symbols_impl(const EmitOptions&) const { return true; }

bool CLikeEmitter::try_emit_swizzle_impl(const std::string&, uint32_t, ir::Type, std::string&) const { return false; }

// Prints one function body: decides locals, names them, and prints expressions with minimal parentheses.
class CLikeEmitter::FunctionPrinter {
 public:
  FunctionPrinter(const CLikeEmitter& e, const ir::Module& m, const ir::Function& f, bool precise)
      : e_(e), m_(m), f_(f), g_(f.graph), precise_(precise), local_(g_.size(), 0), names_(g_.size()) {}

  std::string body() {
    const std::vector<char> live = ir::live_nodes(g_, f_.result);
    std::vector<int> uses(g_.size(), 0);  // per live node: how many live operands name it (the result: 1)
    uses[f_.result] = 1;
    for (size_t i = 0; i < g_.size(); ++i)
      if (live[i])
        for (NodeId a : g_.node(static_cast<NodeId>(i)).operands()) ++uses[a];
    std::set<std::string> taken;
    for (const ir::Parameter& p : f_.params) taken.insert(p.name);
    int temps = 0;
    std::string out;
    for (NodeId id = 0; id < g_.size(); ++id) {
      if (!live[id]) continue;
      const Node& n = g_.node(id);
      if (n.op == Op::Param) {
        names_[id] = f_.params[n.aux].name;
        continue;
      }
      if (!wants_local(id, n, uses[id])) continue;
      std::string name = g_.name(id).empty() ? fmt::format("t{}", temps++) : g_.name(id);
      for (int k = 2; taken.count(name); ++k) name = fmt::format("{}_{}", g_.name(id).empty() ? "t" : g_.name(id), k);
      taken.insert(name);
      std::string value = expr(id).text;  // printed before it becomes a local
      local_[id] = 1;
      names_[id] = name;
      out +=
          fmt::format("\t{}{} {} = {};\n", precise_ ? e_.precise_impl() : "", e_.type_name_impl(n.type), name, value);
    }
    return out + fmt::format("\treturn {};\n", expr(f_.result).text);
  }

 private:
  bool is_leaf(NodeId id) const {
    const Node& n = g_.node(id);
    return n.op == Op::Param || (n.op == Op::Const && (n.aux == 1 || g_.name(id).empty()));
  }

  bool wants_local(NodeId id, const Node& n, int uses) const {
    if (is_leaf(id) || n.type == ir::Type::boolean()) return false;
    if (!g_.name(id).empty()) return true;
    if (precise_ && n.op != Op::Swizzle && n.op != Op::Construct) return true;
    if (uses < 2) return false;
    if (n.op == Op::Call) return true;
    for (NodeId a : n.operands())
      if (!is_leaf(a) && !local_[a]) return true;
    return false;
  }

  Printed expr(NodeId id) const {
    const Node& n = g_.node(id);
    if (local_[id] || n.op == Op::Param) return {names_[id], Prec::Primary};
    if (n.op == Op::Const) {
      if (n.aux == 1) return {g_.name(id), Prec::Primary};
      if (n.type == ir::Type::boolean()) return {n.value != 0 ? "true" : "false", Prec::Primary};
      std::string lit = e_.literal_impl(n.value);
      return {lit, lit[0] == '-' ? Prec::Unary : Prec::Primary};
    }
    const ir::OpInfo& info = ir::op_info(n.op);
    auto operand = [&](int k, Prec need) { return wrap(expr(n.args[k]), need); };
    if (ir::has_flag(n.op, ir::kArith) || ir::has_flag(n.op, ir::kCompare)) {
      if (n.op == Op::Neg) {
        std::string a = operand(0, Prec::Unary);
        if (a[0] == '-') a = "(" + a + ")";
        return {"-" + a, Prec::Unary};
      }
      // Left-associative: the right operand must bind tighter, so (a + b) + c keeps its grouping.
      return {fmt::format("{} {} {}", operand(0, info.prec), info.token, operand(1, tighter(info.prec))), info.prec};
    }
    switch (n.op) {
      case Op::Select:
        return {fmt::format("{} ? {} : {}", operand(0, Prec::Equality), operand(1, Prec::Conditional),
                            operand(2, Prec::Conditional)),
                Prec::Conditional};
      case Op::Swizzle: {
        std::string base = operand(0, Prec::Postfix), out;
        if (e_.try_emit_swizzle_impl(base, n.aux, n.type, out)) return {out, Prec::Postfix};
        std::string s = base + ".";
        for (int k = 0; k < ir::swizzle_count(n.aux); ++k) s += "xyzw"[ir::swizzle_component(n.aux, k)];
        return {s, Prec::Postfix};
      }
      case Op::Construct:
      case Op::Call: {
        std::string s = n.op == Op::Call ? m_.at(n.aux).name : e_.type_name_impl(n.type);
        s += "(";
        for (int k = 0; k < n.nargs; ++k) s += (k ? ", " : "") + operand(k, Prec::Conditional);
        return {s + ")", Prec::Postfix};
      }
      default: break;
    }
    internal_check(ir::has_flag(n.op, ir::kIntrinsic)) << "no printing rule for " << info.name;
    std::string_view spell = e_.intrinsics_impl()[static_cast<int>(n.op)];
    if (spell.empty()) spell = info.token;
    if (spell.find('$') == std::string_view::npos) {
      std::string s = std::string(spell) + "(";
      for (int k = 0; k < n.nargs; ++k) s += (k ? ", " : "") + operand(k, Prec::Conditional);
      return {s + ")", Prec::Postfix};
    }
    std::string s;
    for (size_t i = 0; i < spell.size(); ++i) {
      if (spell[i] != '$') {
        s += spell[i];
        continue;
      }
      bool unary = spell[i + 1] == 'u';
      if (unary) ++i;
      s += operand(spell[i + 1] - '0', unary ? Prec::Unary : Prec::Conditional);
      ++i;
    }
    return {s, Prec::Postfix};
  }

  const CLikeEmitter& e_;
  const ir::Module& m_;
  const ir::Function& f_;
  const ir::Graph& g_;
  bool precise_;
  std::vector<char> local_;
  std::vector<std::string> names_;
};

std::string CLikeEmitter::emit_function(const ir::Module& m, uint32_t fn, const spec::TermInfo* info,
                                        const EmitOptions& o) {
  const ir::Function& f = m.at(fn);
  std::string s;
  if (info && !info->citation.empty()) s += "// " + info->citation + "\n";
  s += function_qualifier_impl() + type_name_impl(f.result_type) + " " + f.name + "(";
  for (size_t i = 0; i < f.params.size(); ++i)
    s += (i ? ", " : "") + type_name_impl(f.params[i].type) + " " + f.params[i].name;
  s += ")\n{\n";
  s += FunctionPrinter(*this, m, f, o.precise && o.target != Target::Cpp).body();
  return s + "}\n";
}

std::string CLikeEmitter::emit_file(const EmitUnit& unit, const EmitOptions& o) {
  const ir::Module& m = *unit.module;
  std::vector<uint32_t> closure = passes::dependency_closure(m, unit.term_functions);
  std::string s = file_begin_impl(o);
  if (defines_symbols_impl(o)) {
    std::set<std::string> symbols;
    std::string decls;
    for (uint32_t fn : closure) {
      const ir::Graph& g = m.at(fn).graph;
      for (NodeId id = 0; id < g.size(); ++id)
        if (g.node(id).op == Op::Const && g.node(id).aux == 1 && symbols.insert(g.name(id)).second)
          decls += constant_decl_impl(g.name(id), g.node(id).value);
    }
    if (!decls.empty()) s += decls + "\n";
  }
  for (uint32_t fn : closure)
    if (m.at(fn).origin != ir::Origin::Term && defines_impl(m.at(fn), o)) s += emit_function(m, fn, nullptr, o) + "\n";
  for (size_t i = 0; i < unit.term_functions.size(); ++i)
    s += emit_function(m, unit.term_functions[i], unit.infos[i], o) + "\n";
  return s + file_end_impl(o);
}

}  // namespace brdf::emit
