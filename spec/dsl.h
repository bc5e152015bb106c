// spec/dsl.h — the term-writing DSL: traced value types Float, Float2, Float3, Float4 and Bool, their
// operators, the intrinsics, select, swizzles, named locals (let) and named constants (PI).
// A term reads like the shader it becomes:
//   Float d = let("d", (NoH * a2 - NoH) * NoH + 1);
//   return a2 / (PI * d * d);
// Only float (and literals that convert to it) mixes implicitly with traced values.
#pragma once
#include <algorithm>
#include <array>
#include <concepts>
#include <string>
#include <type_traits>

#include "spec/trace.h"

namespace brdf::dsl {

template <int W>
class FloatN;

class Bool {
 public:
  static ir::Type type() { return ir::Type::boolean(); }
  static Bool from_node(ir::NodeId id) { return Bool(id); }
  ir::NodeId node() const { return id_; }

 private:
  explicit Bool(ir::NodeId id) : id_(id) {}
  ir::NodeId id_;
};

// A named constant (PI): printed by name, defined by the frame that needs it.
struct Symbol {
  const char* name;
  float value;
};
inline constexpr Symbol PI{"PI", 3.1415926535897932f};

template <int W>
class FloatN {
  static_assert(W >= 1 && W <= 4, "DSL vectors have 1 to 4 components");

 public:
  static ir::Type type() { return ir::Type::f32(W); }
  static FloatN from_node(ir::NodeId id) { return FloatN(FromNode{}, id); }
  ir::NodeId node() const { return id_; }

  // A literal: keeps the float value written.
  FloatN(float v) requires(W == 1) : id_(current_graph().constant(v)) {}
  FloatN(Symbol s) requires(W == 1) : id_(current_graph().constant(s.value, ir::Type::f32(), true)) {
    current_graph().set_name(id_, s.name);
  }
  template <class... A>
  requires(W > 1 && sizeof...(A) == W) explicit FloatN(const A&... parts) {
    std::array<ir::NodeId, W> ids{FloatN<1>(parts).node()...};
    id_ = current_graph().make(ir::Op::Construct, ids);
  }

  // Swizzles: v.x(), c.g(), q.zw().
  FloatN<1> x() const { return swizzle<1>({0}); }
  FloatN<1> y() const { return swizzle<1>({1}); }
  FloatN<1> z() const { return swizzle<1>({2}); }
  FloatN<1> w() const { return swizzle<1>({3}); }
  FloatN<1> r() const { return x(); }
  FloatN<1> g() const { return y(); }
  FloatN<1> b() const { return z(); }
  FloatN<2> xy() const { return swizzle<2>({0, 1}); }
  FloatN<2> zw() const { return swizzle<2>({2, 3}); }

 private:
  template <int N>
  FloatN<N> swizzle(std::array<int, N> comps) const {
    static_assert(W > 1, "swizzles apply to vectors");
    return FloatN<N>::from_node(current_graph().make(ir::Op::Swizzle, std::array{id_}, ir::pack_swizzle(comps)));
  }
  struct FromNode {};
  FloatN(FromNode, ir::NodeId id) : id_(id) {}
  ir::NodeId id_;

  template <int>
  friend class FloatN;
};

using Float = FloatN<1>;
using Float2 = FloatN<2>;
using Float3 = FloatN<3>;
using Float4 = FloatN<4>;

// ---- operands: traced values, float literals and named constants mix; the width is static ----
template <class T>
struct operand_width : std::integral_constant<int, 0> {};
template <int W>
struct operand_width<FloatN<W>> : std::integral_constant<int, W> {};
template <std::floating_point T>
struct operand_width<T> : std::integral_constant<int, 1> {};
template <std::integral T>
struct operand_width<T> : std::integral_constant<int, 1> {};
template <>
struct operand_width<Symbol> : std::integral_constant<int, 1> {};

template <class T>
concept Operand = operand_width<std::remove_cvref_t<T>>::value >
0;
template <class T>
concept Traced = requires {
  std::remove_cvref_t<T>::type();
};
template <class T>
concept TracedOrSymbol = Traced<T> || std::is_same_v<std::remove_cvref_t<T>, Symbol>;
template <class... T>
concept AnyTraced = (Operand<T> && ...) && (TracedOrSymbol<T> || ...);

template <class T>
constexpr int width_v = operand_width<std::remove_cvref_t<T>>::value;

template <class T>
ir::NodeId node_of(const T& v) {
  if constexpr (Traced<T>)
    return v.node();
  else if constexpr (std::is_same_v<std::remove_cvref_t<T>, Symbol>)
    return Float(v).node();
  else
    return Float(static_cast<float>(v)).node();
}

template <int W, class... A>
FloatN<W> make_value(ir::Op op, const A&... a) {
  std::array<ir::NodeId, sizeof...(A)> ids{node_of(a)...};
  return FloatN<W>::from_node(current_graph().make(op, ids));
}

// ---- arithmetic ----
#define BRDF_DSL_BINARY(opname, sym)                                           \
  template <class A, class B>                                                  \
  requires AnyTraced<A, B>                                                     \
  auto operator sym(const A& a, const B& b) {                                  \
    return make_value<std::max(width_v<A>, width_v<B>)>(ir::Op::opname, a, b); \
  }
BRDF_DSL_BINARY(Add, +)
BRDF_DSL_BINARY(Sub, -)
BRDF_DSL_BINARY(Mul, *)
BRDF_DSL_BINARY(Div, /)
#undef BRDF_DSL_BINARY

template <int W>
FloatN<W> operator-(const FloatN<W>& a) {
  return make_value<W>(ir::Op::Neg, a);
}
template <int W, class B>
requires Operand<B> FloatN<W>
&operator*=(FloatN<W>& a, const B& b) { return a = a * b; }

#define BRDF_DSL_COMPARE(opname, sym)                                  \
  template <class A, class B>                                          \
  requires AnyTraced<A, B> Bool operator sym(const A& a, const B& b) { \
    std::array<ir::NodeId, 2> ids{node_of(a), node_of(b)};             \
    return Bool::from_node(current_graph().make(ir::Op::opname, ids)); \
  }
BRDF_DSL_COMPARE(Lt, <)
BRDF_DSL_COMPARE(Le, <=)
BRDF_DSL_COMPARE(Gt, >)
BRDF_DSL_COMPARE(Ge, >=)
BRDF_DSL_COMPARE(Eq, ==)
BRDF_DSL_COMPARE(Ne, !=)
#undef BRDF_DSL_COMPARE

// ---- intrinsics (HLSL names; each target spells them its own way) ----
#define BRDF_DSL_UNARY(fname, opname) \
  template <class A>                  \
  requires AnyTraced<A>               \
  auto fname(const A& a) { return make_value<width_v<A>>(ir::Op::opname, a); }
BRDF_DSL_UNARY(saturate, Saturate)
BRDF_DSL_UNARY(abs, Abs)
BRDF_DSL_UNARY(sqrt, Sqrt)
BRDF_DSL_UNARY(rsqrt, Rsqrt)
BRDF_DSL_UNARY(rcp, Rcp)
BRDF_DSL_UNARY(exp, Exp)
BRDF_DSL_UNARY(exp2, Exp2)
BRDF_DSL_UNARY(log, Log)
BRDF_DSL_UNARY(log2, Log2)
BRDF_DSL_UNARY(normalize, Normalize)
#undef BRDF_DSL_UNARY

template <class A, class B>
requires AnyTraced<A, B>
auto min(const A& a, const B& b) { return make_value<std::max(width_v<A>, width_v<B>)>(ir::Op::Min, a, b); }
template <class A, class B>
requires AnyTraced<A, B>
auto max(const A& a, const B& b) { return make_value<std::max(width_v<A>, width_v<B>)>(ir::Op::Max, a, b); }
template <class A, class B>
requires AnyTraced<A, B>
auto pow(const A& a, const B& b) { return make_value<std::max(width_v<A>, width_v<B>)>(ir::Op::Pow, a, b); }
template <class X, class L, class H>
requires AnyTraced<X>
auto clamp(const X& x, const L& lo, const H& hi) { return make_value<width_v<X>>(ir::Op::Clamp, x, lo, hi); }
template <class A, class B, class T>
requires AnyTraced<A, B, T>
auto lerp(const A& a, const B& b, const T& t) {
  return make_value<std::max(width_v<A>, width_v<B>)>(ir::Op::Lerp, a, b, t);
}
template <int W>
Float dot(const FloatN<W>& a, const FloatN<W>& b) {
  return make_value<1>(ir::Op::Dot, a, b);
}
template <int W>
Float length(const FloatN<W>& a) {
  return make_value<1>(ir::Op::Length, a);
}

// select(c, a, b): c ? a : b (C++ `if` cannot branch on a traced value).
template <class A, class B>
requires AnyTraced<A, B>
auto select(const Bool& c, const A& a, const B& b) {
  return make_value<std::max(width_v<A>, width_v<B>)>(ir::Op::Select, c, a, b);
}

// let("d", expr): names a local as the shader will name it. The first name a value gets wins.
template <int W>
FloatN<W> let(const char* name, const FloatN<W>& v) {
  current_graph().set_name(v.node(), name);
  return v;
}
inline Float let(const char* name, float v) { return let(name, Float(v)); }

// A call of a helper function (Pow5, Square, ...): traced once per signature into the module, and kept
// as a call in the IR so the output keeps Unreal's shape. |body| must be a plain function of DSL values.
template <class R, class... A>
R call_helper(ir::Origin origin, const char* name, const std::vector<std::string>& param_names, R (*body)(A...),
              const std::type_identity_t<A>&... args) {
  Tracer& t = current_tracer();
  ir::Module& m = *t.module;
  std::string key = ir::function_key(name, {A::type()...});
  auto index = m.find(key);
  if (!index) index = trace_function(m, name, param_names, body, origin);
  std::array<ir::NodeId, sizeof...(A)> ids{args.node()...};
  ir::Graph& g = current_graph();
  return R::from_node(g.make(ir::Op::Call, ids, *index, 0, R::type()));
}

}  // namespace brdf::dsl
