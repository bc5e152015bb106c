// verify/stability/condition.cpp — condition numbers from the dual-number gradient (see condition.h).
#include "verify/stability/condition.h"

#include <cmath>
#include <limits>

#include "gen/ir/op.h"

namespace brdf::verify {
namespace {

// Σ |∂f/∂x_i| · scale_i / |f|, with the conventions of condition.h.
double kappa(const ir::Dual& f, std::span<const double> scale) {
  if (std::isnan(f.v)) return std::numeric_limits<double>::quiet_NaN();
  double sum = 0;
  for (size_t i = 0; i < scale.size(); ++i)
    if (f.d[i] != 0 && scale[i] != 0) sum += std::fabs(f.d[i]) * scale[i];
  if (sum == 0) return 0;
  return f.v == 0 ? std::numeric_limits<double>::infinity() : sum / std::fabs(f.v);
}

bool geometric(const spec::ParamInfo& p) {
  return p.domain.kind == spec::Domain::Geometric || p.domain.kind == spec::Domain::UnitVector;
}

}  // namespace

std::vector<Condition> condition_numbers(ir::DualEvaluator& e, uint32_t fn, const spec::TermInfo& info,
                                         std::span<const float> args) {
  std::vector<double> relative, renderer;
  size_t k = 0;
  for (const spec::ParamInfo& p : info.params)
    for (int c = 0; c < p.type.width; ++c, ++k) {
      const double x = std::fabs(static_cast<double>(args[k]));
      relative.push_back(x);
      renderer.push_back(geometric(p) ? std::max(x, 1.0) : x);
    }
  std::vector<Condition> out;
  for (const ir::Dual& f : ir::evaluate_dual(e, fn, args)) out.push_back({f.v, kappa(f, relative), kappa(f, renderer)});
  return out;
}

uint64_t rounding_operations(const ir::Module& m, uint32_t fn) {
  const ir::Function& f = m.at(fn);
  const std::vector<char> live = ir::live_nodes(f.graph, f.result);
  uint64_t n = 0;
  for (size_t id = 0; id < live.size(); ++id) {
    if (!live[id]) continue;
    const ir::Node& node = f.graph.node(static_cast<ir::NodeId>(id));
    const int w = node.type.width;
    switch (node.op) {
      case ir::Op::Call: n += rounding_operations(m, node.aux); break;
      case ir::Op::Dot: n += 2 * m.at(fn).graph.node(node.args[0]).type.width - 1; break;
      case ir::Op::Length: n += 2 * m.at(fn).graph.node(node.args[0]).type.width; break;
      case ir::Op::Normalize: n += 2 * w + w; break;  // dot, rsqrt, and a product per component
      default:
        if (ir::has_flag(node.op, ir::kArith) || ir::has_flag(node.op, ir::kIntrinsic)) n += w;
    }
  }
  return n;
}

}  // namespace brdf::verify
