// gen/ir/printer.h — the IR as text, one node a line, for PassManager::run's dump after each pass
// (gen/passes/pass.h) and for pass tests:
//   func D_GGX(float %Roughness, float %NoH) -> float
//     %2 = mul %0, %0 : float  ; a
//     ...
//     return %9
#pragma once
#include <string>

#include "gen/ir/module.h"

namespace brdf::ir {

std::string print_function(const Module& m, uint32_t fn);
std::string print_module(const Module& m);

}  // namespace brdf::ir
