// emit/c_like_emitter.cpp — traversal, local naming, precedence and layout shared by every target.
#include "emit/c_like_emitter.h"

#include "emit/banner.h"

#include <fmt/format.h>
#include <algorithm>
#include <cmath>
#include <set>
#include <stdexcept>

#include "gen/ir/diagnostics.h"
#include "gen/ir/half.h"
#include "gen/passes/dependency_closure.h"
#include "spec/half_constants.h"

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

// What a shader compiler may do with an operation whose operands are all literals (or PI). glslang
// folds such GLSL and HLSL expressions in double, and DXC evaluates HLSL literals in 64 bits; either
// rounds to float once, at the end. For one operation that matches the IR's float evaluation: + - * /,
// sqrt and 1/x are correctly rounded, and double has more than 2p + 2 bits, so rounding twice is
// innocuous; negation, abs, min, max, the clamps, comparisons and select do not round. A chain of two
// folded as one may differ in the last bits (21.0 / 20.0 * 0.96 folds to 1.00800002, the float
// operations give 1.0079999), and so may one operation the C++ target rounds more than once (rsqrt,
// dot, lerp, ...) or takes from the float library (pow, exp, log).
enum class Folding {
  Structure,  // builds or picks components: adds no operation to a literal expression
  OneExact,   // folded alone, gives the float result; in a chain, may not
  Inexact,    // folded even alone, may not give the float result
};
Folding folding(Op op) {  // (from the op's flags in ops.def)
  if (ir::has_flag(op, ir::kLeaf) || ir::has_flag(op, ir::kStructure)) return Folding::Structure;
  return ir::has_flag(op, ir::kOnce) ? Folding::OneExact : Folding::Inexact;
}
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

const TableSpelling* CLikeEmitter::table_spelling_impl(const EmitOptions&) const { return nullptr; }
spec::Precision CLikeEmitter::signature_precision_impl(const spec::TermInfo*, const EmitOptions& o) const {
  return o.precision;
}

const CLikeEmitter::PrecisionSpelling& CLikeEmitter::spelling(spec::Precision p) const {
  const PrecisionSpelling* s = precision_spelling_impl(p);
  if (!s) throw std::invalid_argument(fmt::format("this target has no {} precision", spec::to_string(p)));
  return *s;
}

std::string CLikeEmitter::type_name(ir::Type t, spec::Precision p) const {
  if (p == spec::Precision::Fp32 || !t.is_float()) return type_name_impl(t);
  const PrecisionSpelling& s = spelling(p);
  return t.width == 1 ? std::string(s.scalar) : fmt::format("{}{}", s.vector, t.width);
}

std::string CLikeEmitter::constructor_name(ir::Type t, spec::Precision p) const {
  if (p == spec::Precision::Fp32 || !t.is_float()) return type_name_impl(t);
  if (t.width == 1) return std::string(spelling(p).cast);
  return fmt::format("{}{}", spelling(p).constructor, t.width);
}

// fp16 prints the value a half holds (finite or not: a literal above 65504 is printed as written, and
// the compiler rounds it to inf as the comment says); relaxed prints the spec's float value, which a
// device running the operation in fp16 rounds itself.
std::string CLikeEmitter::literal(float v, spec::Precision p) const {
  if (p == spec::Precision::Fp32) return literal_impl(v);
  const float h = round_to_half(v);
  const float shown = p == spec::Precision::Fp16 && std::isfinite(h) ? h : v;
  return fmt::format(fmt::runtime(spelling(p).literal), decimal(shown));
}

std::string CLikeEmitter::symbol_name(const std::string& symbol, spec::Precision p) const {
  return p == spec::Precision::Fp32 ? symbol : fmt::format("{}_{}", symbol, spec::to_string(p));
}

std::string CLikeEmitter::function_name(const ir::Function& f, spec::Precision p) const {
  if (p == spec::Precision::Fp32) return f.name;
  bool overloads = false;
  for (const ir::Parameter& q : f.params) overloads |= q.type.is_float() && !spelling(p).suffix_functions;
  if (overloads) return f.name;
  return fmt::format("{}_{}", f.name, spec::to_string(p));
}

namespace {
// The comment on a line whose literal |v| changes in half ("" when it does not): fp16 holds the rounded
// value, relaxed may (a device may run the operation in fp16).
std::string half_note(float v, spec::Precision p) {
  if (p == spec::Precision::Fp32) return "";
  const std::string_view change = spec::half_change(v);
  if (change.empty()) return "";
  return fmt::format("{} {} {} in half ({})", CLikeEmitter::decimal(v), p == spec::Precision::Fp16 ? "is" : "may be",
                     CLikeEmitter::decimal(round_to_half(v)), change);
}
}  // namespace

bool CLikeEmitter::try_emit_swizzle_impl(const std::string&, uint32_t, ir::Type, std::string&) const { return false; }

// How a body pins its arithmetic (--precise, and exact-op mode). Pinned: the locals and expressions of the
// plain form, each local `precise`, and the returned value and every call argument a local too (so that
// every operation is in some precise local's expression): the text a compiler sees is the as-shipped
// text, its evaluation order pinned. So a term whose exact-op form calls no software helper has the same
// pinned program as emitted and in exact-op mode (the verifier then compiles and runs it once). Until
// 2026-12-18 --precise gave every operation a local of its own instead; on lavapipe both forms give the
// same bits for every sample of a seed-2 run of both profiles at 2^20 samples.
enum class Pinning { None, Pinned };

// Prints one function body: decides locals, names them, and prints expressions with minimal parentheses.
// No target sees a literal expression it could fold to another value than the IR's float evaluation:
// an expression over literals holds at most one operation, and only one that folds exactly (Folding);
// where the spec would chain more, the inner literal expressions become locals (`float t0 = 21.0 / 20.0;`).
class CLikeEmitter::FunctionPrinter {
 public:
  FunctionPrinter(const CLikeEmitter& e, const ir::Module& m, const ir::Function& f, Pinning pinning,
                  spec::Precision precision)
      : e_(e),
        m_(m),
        f_(f),
        g_(f.graph),
        pinned_(pinning == Pinning::Pinned),
        p_(precision),
        in_locals_(precision != spec::Precision::Fp32 && e.spelling(precision).values_in_locals),
        operands_in_locals_(precision != spec::Precision::Fp32 && e.spelling(precision).intrinsic_operands_in_locals),
        local_(g_.size(), 0),
        names_(g_.size()),
        literal_ops_(g_.size(), -1),
        call_arg_(g_.size(), 0),
        compare_arg_(g_.size(), 0),
        intrinsic_arg_(g_.size(), 0) {}

  std::string body() {
    const std::vector<char> live = ir::live_nodes(g_, f_.result);
    std::vector<int> uses(g_.size(), 0);  // per live node: how many live operands name it (the result: 1)
    uses[f_.result] = 1;
    for (size_t i = 0; i < g_.size(); ++i)
      if (live[i])
        for (NodeId a : g_.node(static_cast<NodeId>(i)).operands()) {
          ++uses[a];
          if (g_.node(static_cast<NodeId>(i)).op == Op::Call) call_arg_[a] = 1;
          if (ir::has_flag(g_.node(static_cast<NodeId>(i)).op, ir::kCompare)) compare_arg_[a] = 1;
          if (ir::has_flag(g_.node(static_cast<NodeId>(i)).op, ir::kIntrinsic)) intrinsic_arg_[a] = 1;
        }
    for (const ir::Parameter& p : f_.params) taken_.insert(p.name);
    std::string out;
    for (NodeId id = 0; id < g_.size(); ++id) {
      if (!live[id]) continue;
      const Node& n = g_.node(id);
      if (n.op == Op::Param) {
        names_[id] = f_.params[n.aux].name;
        continue;
      }
      break_literal_chain(n, out);
      if (wants_local(id, n, uses[id])) declare(id, out);
      literal_ops_[id] = literal_ops(id, n);
    }
    std::string value = expr(f_.result).text;
    return out + fmt::format("\treturn {};{}\n", value, take_notes());
  }

 private:
  bool is_leaf(NodeId id) const {
    const Node& n = g_.node(id);
    return n.op == Op::Param || (n.op == Op::Const && (n.aux == 1 || g_.name(id).empty()));
  }

  bool wants_local(NodeId id, const Node& n, int uses) const {
    if (is_leaf(id) || n.type == ir::Type::boolean()) return false;
    if (!g_.name(id).empty()) return true;
    if ((pinned_ || in_locals_) && (id == f_.result || call_arg_[id])) return true;
    if (in_locals_ && compare_arg_[id]) return true;
    if (operands_in_locals_ && intrinsic_arg_[id] && (n.op == Op::Call || n.op == Op::Construct)) return true;
    if (uses < 2) return false;
    if (n.op == Op::Call) return true;
    for (NodeId a : n.operands())
      if (!is_leaf(a) && !local_[a]) return true;
    return false;
  }

  // How many operations a compiler folds to evaluate |id| as printed: 0 for a literal or PI, -1 when the
  // text reads a parameter or a local or calls a function (so no compiler folds it from literals).
  int literal_ops(NodeId id, const Node& n) const {
    if (local_[id] || n.op == Op::Param || n.op == Op::Call) return -1;
    int most = 0;
    for (NodeId a : n.operands()) {
      if (literal_ops_[a] < 0) return -1;
      most = std::max(most, literal_ops_[a]);
    }
    return n.op == Op::Const || folding(n.op) == Folding::Structure ? most : most + 1;
  }

  // Before |n| is printed over literal operands: the operands that would make it a chain (or, for an
  // inexact operation, every literal operand) become locals, so that |n| folds at most one operation.
  void break_literal_chain(const Node& n, std::string& out) {
    if (n.op == Op::Const || n.op == Op::Call) return;
    for (NodeId a : n.operands())
      if (literal_ops_[a] < 0) return;
    const Folding k = folding(n.op);
    if (k == Folding::Structure) return;
    for (NodeId a : n.operands())
      if (!local_[a] && (k == Folding::Inexact || literal_ops_[a] > 0)) {
        declare(a, out);
        literal_ops_[a] = -1;
      }
  }

  // Declares |id| as a local (its spec name, else the next t<k>) initialised with its expression.
  void declare(NodeId id, std::string& out) {
    const Node& n = g_.node(id);
    const std::string& spec_name = g_.name(id);
    std::string name = spec_name.empty() ? fmt::format("t{}", temps_++) : spec_name;
    for (int k = 2; taken_.count(name); ++k) name = fmt::format("{}_{}", spec_name.empty() ? "t" : spec_name, k);
    taken_.insert(name);
    std::string value = expr(id).text;  // printed before it becomes a local
    local_[id] = 1;
    names_[id] = name;
    const bool precise = pinned_ && n.type.is_float();
    out += fmt::format("\t{}{} {} = {};{}\n", precise ? e_.precise_impl() : "", e_.type_name(n.type, p_), name, value,
                       take_notes());
  }

  // The comment for the literals printed since the last line (" // 0.04 is 0.040008545 in half (rounded)").
  std::string take_notes() {
    std::string s;
    for (const std::string& note : notes_) s += (s.empty() ? " // " : "; ") + note;
    notes_.clear();
    return s;
  }

  Printed expr(NodeId id) const {
    const Node& n = g_.node(id);
    if (local_[id] || n.op == Op::Param) return {names_[id], Prec::Primary};
    if (n.op == Op::Const) {
      if (n.aux == 1) return {e_.symbol_name(g_.name(id), p_), Prec::Primary};
      if (n.type == ir::Type::boolean()) return {n.value != 0 ? "true" : "false", Prec::Primary};
      if (std::string note = half_note(n.value, p_); !note.empty()) notes_.insert(note);
      std::string lit = e_.literal(n.value, p_);
      return {lit, lit[0] == '-' ? Prec::Unary : Prec::Primary};
    }
    const ir::OpInfo& info = ir::op_info(n.op);
    const bool is_operator = ir::has_flag(n.op, ir::kArith) || ir::has_flag(n.op, ir::kCompare);
    auto operand = [&](int k, Prec need) {
      // An operator over literals, as the operand of an operator in an expression that is not one, reads
      // as the one constant it is: `(1.0 / PI) * FdV`, `(21.0 / 20.0) * (1.0 - F0)`, as Unreal writes them.
      NodeId a = n.args[k];
      bool constant =
          is_operator && literal_ops_[a] > 0 && literal_ops_[id] < 0 && ir::has_flag(g_.node(a).op, ir::kArith);
      return wrap(expr(a), constant ? Prec::Primary : need);
    };
    if (is_operator) {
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
        std::string s = n.op == Op::Call ? e_.function_name(m_.at(n.aux), p_) : e_.constructor_name(n.type, p_);
        s += "(";
        for (int k = 0; k < n.nargs; ++k) s += (k ? ", " : "") + operand(k, Prec::Conditional);
        return {s + ")", Prec::Postfix};
      }
      default: break;
    }
    internal_check(ir::has_flag(n.op, ir::kIntrinsic)) << "no printing rule for " << info.name;
    Printed call = intrinsic(n);
    if (p_ == spec::Precision::Fp32 || !e_.spelling(p_).cast_intrinsics) return call;
    return {fmt::format("{}({})", e_.constructor_name(n.type, p_), call.text), Prec::Postfix};
  }

  Printed intrinsic(const Node& n) const {
    auto operand = [&](int k, Prec need) { return wrap(expr(n.args[k]), need); };
    const ir::OpInfo& info = ir::op_info(n.op);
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
      if (spell[i + 1] == 'k') {  // $k0, $k1: a literal in this precision
        s += e_.literal(static_cast<float>(spell[i + 2] - '0'), p_);
        i += 2;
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
  bool pinned_;
  spec::Precision p_;        // of the body
  bool in_locals_;           // PrecisionSpelling::values_in_locals
  bool operands_in_locals_;  // PrecisionSpelling::intrinsic_operands_in_locals
  std::vector<char> local_;
  std::vector<std::string> names_;
  std::vector<int> literal_ops_;  // per node: literal_ops() once decided; -1 before
  std::set<std::string> taken_;
  int temps_ = 0;
  std::vector<char> call_arg_;           // an operand of a call
  std::vector<char> compare_arg_;        // an operand of a comparison
  std::vector<char> intrinsic_arg_;      // an operand of an intrinsic
  mutable std::set<std::string> notes_;  // half_note()s of the literals printed since the last line
};

std::string CLikeEmitter::emit_function(const ir::Module& m, uint32_t fn, const spec::TermInfo* info,
                                        const EmitOptions& o) {
  const ir::Function& f = m.at(fn);
  std::string s;
  if (info && info->variant != spec::Variant::Shipped)
    s += "// The " + std::string(spec::to_string(info->variant)) + " variant of " + info->variant_of +
         " (the same mathematics, evaluated otherwise): " + info->variant_reason + "\n";
  if (info && !info->citation.empty()) s += "// " + info->citation + "\n";
  if (info) s += sampled_input_notes(*info, o);
  const spec::Precision sig = signature_precision_impl(info, o);
  s += function_qualifier_impl() + type_name(f.result_type, sig) + " " + function_name(f, o.precision) + "(" +
       parameter_list(f, info, o);
  s += ")\n{\n";
  if (info) s += table_samples(*info, o);
  const Pinning pinning = o.target != Target::Cpp && (o.precise || o.exact_ops) ? Pinning::Pinned : Pinning::None;
  s += FunctionPrinter(*this, m, f, pinning, o.precision).body();
  return s + "}\n";
}

std::string CLikeEmitter::constant_decl(const std::string& name, float value) const {
  if (precision_ == spec::Precision::Fp32) return constant_decl_impl(name, value);
  const std::string note = half_note(value, precision_);
  return fmt::format(fmt::runtime(spelling(precision_).constant), symbol_name(name, precision_),
                     literal(value, precision_)) +
         (note.empty() ? "" : " // " + note) + "\n";
}

std::string CLikeEmitter::emit_file(const EmitUnit& unit, const EmitOptions& o) {
  const ir::Module& m = *unit.module;
  std::vector<uint32_t> closure = passes::dependency_closure(m, unit.term_functions);
  if (o.precision != spec::Precision::Fp32) spelling(o.precision);  // (throws when the target has none)
  precision_ = o.precision;
  std::string s = file_begin_impl(o);
  // The precision's note follows the banner, which every target's frame begins with.
  const std::string head = banner(o);
  internal_check(s.starts_with(head)) << "a file frame that does not begin with the banner";
  if (o.precision != spec::Precision::Fp32) s.insert(head.size(), spelling(o.precision).note);
  // The symbols of another precision are the file's own (PI_fp16): declared in every frame.
  if (defines_symbols_impl(o) || o.precision != spec::Precision::Fp32) {
    std::set<std::string> symbols;
    std::string decls;
    for (uint32_t fn : closure) {
      const ir::Graph& g = m.at(fn).graph;
      for (NodeId id = 0; id < g.size(); ++id)
        if (g.node(id).op == Op::Const && g.node(id).aux == 1 && symbols.insert(g.name(id)).second)
          decls += constant_decl(g.name(id), g.node(id).value);
    }
    if (!decls.empty()) s += decls + "\n";
  }
  for (uint32_t fn : closure)
    if (m.at(fn).origin != ir::Origin::Term && defines_impl(m.at(fn), o)) s += emit_function(m, fn, nullptr, o) + "\n";
  std::vector<std::string> tables;  // declared at file scope so far
  for (size_t i = 0; i < unit.term_functions.size(); ++i)
    s += (unit.infos[i] ? table_declarations(*unit.infos[i], o, tables) : std::string()) +
         emit_function(m, unit.term_functions[i], unit.infos[i], o) + "\n";
  return s + file_end_impl(o);
}

}  // namespace brdf::emit
