// gen/passes/const_fold_pass.h — folds literal arithmetic only where the result is bit-exact in every
// target's semantics: + - * and negation of float literals (correctly rounded on the CPU and, per the
// Vulkan spec, on the GPU), min/max/abs/saturate/clamp of literals, select on a literal condition,
// swizzles of constructed vectors, and the identities x*1, 1*x, x-0 and x/1. Division of literals, named
// symbols (PI) and transcendental functions are never folded: targets do not round them alike. A literal
// the spec named with let() is not folded into its uses either: it stays the local the spec asked for
// (Unreal's `float F0 = 0.04;` ... `(1 - F0)`).
#pragma once
#include "gen/passes/pass.h"

namespace brdf::passes {

class ConstFoldPass : public Pass {
 public:
  std::string_view name() const override { return "const-fold"; }
  Status run(ir::Module& m) override;
};

}  // namespace brdf::passes
