// gen/passes/dependency_closure.h — an analysis: the functions a set of terms reaches through calls,
// callees before callers (the order a C-like file must define them in).
#pragma once
#include <vector>

#include "gen/ir/module.h"

namespace brdf::passes {

// Every function reachable from |roots| (roots included), in dependency order: each function after all
// of its callees; among independent functions, module order.
std::vector<uint32_t> dependency_closure(const ir::Module& m, const std::vector<uint32_t>& roots);

}  // namespace brdf::passes
