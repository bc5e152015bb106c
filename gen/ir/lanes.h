// gen/ir/lanes.h — an Ops adapter that runs any scalar Ops over N lanes at once, so ir::Evaluator
// interprets the graph once per N samples instead of once per sample (Dr.Jit's idea: the same generic
// function over a wider value type). Each lane owns a copy of the scalar Ops, so per-sample state (an
// "undecided" flag, say) stays per lane. Instantiate Evaluator<Lanes<S, N>> in the translation unit that
// defines S's ops, so the lane loops inline them.
#pragma once
#include <algorithm>
#include <array>
#include <cstddef>
#include <vector>

#include "gen/ir/evaluator.h"

namespace brdf::ir {

template <class S, size_t N>
struct Lanes {
  using T = std::array<typename S::T, N>;
  using B = std::array<typename S::B, N>;
  static constexpr size_t kLanes = N;

  std::array<S, N> lane;

  Lanes() = default;
  explicit Lanes(const S& s) { lane.fill(s); }

  // One member per op of ops.def that the Evaluator reaches through an Ops member (|eval| map, compare,
  // select, constant), each S's member of the same name lane by lane.
#define BRDF_LANES_OP1(R, name)                               \
  R name(const T& a) {                                        \
    R r;                                                      \
    for (size_t i = 0; i < N; ++i) r[i] = lane[i].name(a[i]); \
    return r;                                                 \
  }
#define BRDF_LANES_OP2(R, name)                                     \
  R name(const T& a, const T& b) {                                  \
    R r;                                                            \
    for (size_t i = 0; i < N; ++i) r[i] = lane[i].name(a[i], b[i]); \
    return r;                                                       \
  }
#define BRDF_LANES_OP3(R, name)                                           \
  R name(const T& a, const T& b, const T& c) {                            \
    R r;                                                                  \
    for (size_t i = 0; i < N; ++i) r[i] = lane[i].name(a[i], b[i], c[i]); \
    return r;                                                             \
  }
#define BRDF_LANES_map(member, arity) BRDF_LANES_OP##arity(T, member)
#define BRDF_LANES_compare(member, arity) BRDF_LANES_OP2(B, member)
#define BRDF_LANES_swapped(member, arity)  // (the compare's own member serves)
#define BRDF_LANES_select(member, arity)                                    \
  T member(const B& c, const T& a, const T& b) {                            \
    T r;                                                                    \
    for (size_t i = 0; i < N; ++i) r[i] = lane[i].member(c[i], a[i], b[i]); \
    return r;                                                               \
  }
#define BRDF_LANES_constant(member, arity)                          \
  T member(float v) {                                               \
    T r;                                                            \
    for (size_t i = 0; i < N; ++i) r[i] = lane[i].member(v);        \
    return r;                                                       \
  }                                                                 \
  B bool_##member(bool v) {                                         \
    B r;                                                            \
    for (size_t i = 0; i < N; ++i) r[i] = lane[i].bool_##member(v); \
    return r;                                                       \
  }
#define BRDF_LANES_own(member, arity)  // (the Evaluator's own code, over the members above)
#define BRDF_OP(name, token, prec, arity, flags, eval, member) BRDF_LANES_##eval(member, arity)
#include "gen/ir/ops.def"
#undef BRDF_OP
#undef BRDF_LANES_own
#undef BRDF_LANES_constant
#undef BRDF_LANES_select
#undef BRDF_LANES_swapped
#undef BRDF_LANES_compare
#undef BRDF_LANES_map
#undef BRDF_LANES_OP3
#undef BRDF_LANES_OP2
#undef BRDF_LANES_OP1

  // Present exactly when S has it (the Evaluator asks with a requires-expression).
  T normalize_component(const T& x, const T& dot) requires requires(S s, typename S::T v) {
    s.normalize_component(v, v);
  }
  {
    T r;
    for (size_t i = 0; i < N; ++i) r[i] = lane[i].normalize_component(x[i], dot[i]);
    return r;
  }
};

// Runs |fn| over elements [begin, end) of structure-of-arrays float streams (one per parameter
// component), N elements per interpretation of the graph. |lift(ops, x)| turns input float x into a
// lane value of S; |store(i, lane, result)| receives element i's result, found in lane |lane| of
// |result| (a Value over lanes). A last partial group repeats element |begin| in its unused lanes.
template <class S, size_t N, class Lift, class Store>
void run_streams(Evaluator<Lanes<S, N>>& ev, uint32_t fn, const std::vector<std::vector<float>>& inputs, size_t begin,
                 size_t end, Lift lift, Store store) {
  using V = typename Evaluator<Lanes<S, N>>::V;
  const Function& f = ev.module().at(fn);
  std::vector<V> args(f.params.size());
  for (size_t base = begin; base < end; base += N) {
    const size_t count = std::min(N, end - base);
    size_t stream = 0;
    for (size_t p = 0; p < f.params.size(); ++p)
      for (int c = 0; c < f.params[p].type.width; ++c, ++stream)
        for (size_t l = 0; l < N; ++l)
          args[p].c[c][l] = lift(ev.ops().lane[l], inputs[stream][l < count ? base + l : begin]);
    const V r = ev.run(fn, args);
    for (size_t l = 0; l < count; ++l) store(base + l, l, r);
  }
}

}  // namespace brdf::ir
