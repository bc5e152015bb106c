// spec/half_constants.cpp — constants that change in half (see half_constants.h).
#include "spec/half_constants.h"

#include <bit>
#include <cmath>
#include <set>

#include "gen/ir/half.h"
#include "gen/passes/dependency_closure.h"
#include "spec/registry.h"

namespace brdf::spec {
namespace {

std::string_view change_of(float in_half) {
  if (std::isinf(in_half)) return "overflows to inf";
  if (in_half == 0) return "flushes to 0";
  if (std::fabs(in_half) < std::ldexp(1.0f, -14)) return "subnormal in half";
  return "rounded";
}

}  // namespace

std::string_view half_change(float value) {
  const float in_half = round_to_half(value);
  if (in_half == value || value != value) return "";
  return change_of(in_half);
}

std::vector<HalfConstant> constants_changed_in_half(const Term& term) {
  const TracedModule tm = trace_terms({&term});
  std::vector<HalfConstant> out;
  for (uint32_t fn : passes::dependency_closure(tm.module, tm.term_functions)) {
    const ir::Function& f = tm.module.at(fn);
    std::set<uint32_t> seen;  // float bits
    for (ir::NodeId id = 0; id < f.graph.size(); ++id) {
      const ir::Node& n = f.graph.node(id);
      if (n.op != ir::Op::Const || !n.type.is_float()) continue;
      const float in_half = round_to_half(n.value);
      if (in_half == n.value || !seen.insert(std::bit_cast<uint32_t>(n.value)).second) continue;
      out.push_back({f.name, n.aux == 1 ? f.graph.name(id) : std::string(), n.value, in_half, change_of(in_half)});
    }
  }
  return out;
}

}  // namespace brdf::spec
