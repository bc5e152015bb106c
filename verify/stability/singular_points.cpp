// verify/stability/singular_points.cpp — guarded operands' zeros by grid and bisection (see singular_points.h).
#include "verify/stability/singular_points.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <memory>
#include <optional>

#include "gen/ir/float_evaluator.h"
#include "gen/ir/module.h"
#include "verify/numbers/ulp.h"

namespace brdf::verify {
namespace {

// The operand of |n| that must not be zero, and what it is.
std::optional<std::pair<ir::NodeId, const char*>> guarded_operand(const ir::Node& n) {
  switch (n.op) {
    case ir::Op::Div: return std::pair{n.args[1], "divisor of /"};
    case ir::Op::Rcp: return std::pair{n.args[0], "argument of rcp"};
    case ir::Op::Rsqrt: return std::pair{n.args[0], "argument of rsqrt"};
    case ir::Op::Sqrt: return std::pair{n.args[0], "argument of sqrt"};
    case ir::Op::Log: return std::pair{n.args[0], "argument of log"};
    case ir::Op::Log2: return std::pair{n.args[0], "argument of log2"};
    case ir::Op::Pow: return std::pair{n.args[0], "base of pow"};
    default: return std::nullopt;
  }
}

float from_ordered(int64_t i) {
  return std::bit_cast<float>(static_cast<int32_t>(i < 0 ? static_cast<int32_t>(-i) | INT32_MIN : i));
}

int sign(float x) { return x > 0 ? 1 : x < 0 ? -1 : 0; }

// One guarded operand as a function of its own, over one axis of the flattened inputs.
struct Probe {
  ir::FloatEvaluator& e;
  uint32_t fn;
  std::vector<float> args;
  int axis;
  float at(float x) {
    args[axis] = x;
    return ir::evaluate_float(e, fn, args)[0];
  }
};

// The float in [a, b] (a < b, s(a) and s(b) of opposite signs) where s is zero, or the two adjacent floats
// it changes sign between.
std::vector<float> bisect(Probe& s, float a, float b) {
  int64_t lo = ordered_float(a), hi = ordered_float(b);
  const int sign_lo = sign(s.at(a));
  while (hi - lo > 1) {
    const int64_t mid = lo + (hi - lo) / 2;
    const float v = s.at(from_ordered(mid));
    if (std::isnan(v) || sign(v) == 0) return {from_ordered(mid)};
    (sign(v) == sign_lo ? lo : hi) = mid;
  }
  return {from_ordered(lo), from_ordered(hi)};
}

}  // namespace

std::vector<SingularPoint> singular_points(const spec::Term& term, std::span<const float> base, int grid) {
  ir::Module m;
  const uint32_t fn = term.trace(m);
  // Each guarded scalar operand becomes a function of the term's parameters that returns it.
  std::vector<std::pair<uint32_t, const char*>> operands;
  const ir::Function& f = m.at(fn);
  const std::vector<char> live = ir::live_nodes(f.graph, f.result);
  for (size_t id = 0; id < live.size(); ++id) {
    if (!live[id]) continue;
    const auto g = guarded_operand(f.graph.node(static_cast<ir::NodeId>(id)));
    if (!g || f.graph.node(g->first).type != ir::Type::f32(1)) continue;
    auto probe = std::make_unique<ir::Function>(m.at(fn));
    probe->name += "#operand" + std::to_string(g->first);
    probe->result = g->first;
    probe->result_type = ir::Type::f32(1);
    if (m.find(probe->key())) continue;  // the same operand guards two ops
    operands.emplace_back(m.add(std::move(probe)), g->second);
  }
  ir::FloatEvaluator e(m);
  std::vector<SingularPoint> out;
  auto add = [&](std::vector<float> args, int axis, const char* what) {
    if (std::none_of(out.begin(), out.end(), [&](const SingularPoint& p) { return p.args == args; }))
      out.push_back({std::move(args), axis, what});
  };
  int axis = 0;
  for (const spec::ParamInfo& p : term.info.params) {
    for (int c = 0; c < p.type.width; ++c, ++axis) {
      if (p.domain.kind == spec::Domain::UnitVector) continue;
      for (const auto& [op_fn, what] : operands) {
        Probe s{e, op_fn, {base.begin(), base.end()}, axis};
        float prev = p.domain.lo, sprev = s.at(prev);
        for (int k = 0; k <= grid; ++k) {
          const float x =
              k == grid ? p.domain.hi
                        : static_cast<float>(p.domain.lo + (static_cast<double>(p.domain.hi) - p.domain.lo) * k / grid);
          const float sx = s.at(x);
          std::vector<float> zeros;
          if (!std::isnan(sx) && sign(sx) == 0)
            zeros = {x};
          else if (k > 0 && !std::isnan(sprev) && !std::isnan(sx) && sign(sprev) * sign(sx) < 0)
            zeros = bisect(s, prev, x);
          for (float z : zeros) {
            std::vector<float> args(base.begin(), base.end());
            args[axis] = z;
            add(std::move(args), axis, what);
          }
          prev = x, sprev = sx;
        }
      }
    }
  }
  return out;
}

}  // namespace brdf::verify
