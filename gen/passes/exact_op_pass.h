// gen/passes/exact_op_pass.h — exact-op mode's rewrite: every op whose result the Vulkan rules leave
// inexact (pow, exp, exp2, log, log2, inversesqrt) becomes a call of a software implementation built
// only from correctly rounded operations, and every composite whose GPU evaluation order or edge
// behaviour is left open (min, max, clamp, saturate, lerp, dot, length, normalize, rcp) is spelled out
// in the order the C++ target computes it (emit/cpp_prelude.h), so that a device whose + - * / and sqrt
// are correctly rounded must give the C++ result bit for bit. The helpers are IR functions the caller
// adds to the module (gen/ must not know the spec): spec/exact_ops.h. Run the default passes afterwards
// (a lerp of two literals becomes literal arithmetic, which const-fold folds in float: never leave two
// literals a shader compiler folds in double).
#pragma once
#include <cstdint>
#include <optional>

#include "gen/ir/op.h"
#include "gen/passes/pass.h"

namespace brdf::passes {

// Module indices of the scalar helpers: float(float), pow: float(float, float).
struct ExactOpFunctions {
  std::optional<uint32_t> pow, exp, exp2, log, log2, rsqrt;
  // The helper replacing |op|, or nullopt (an op not replaced by a call).
  std::optional<uint32_t> of(ir::Op op) const;
};

class ExactOpPass : public Pass {
 public:
  explicit ExactOpPass(ExactOpFunctions functions) : functions_(functions) {}
  std::string_view name() const override { return "exact-op"; }
  // Rewrites every function but the helpers; Failure when an op needs a helper |functions| lacks.
  Status run(ir::Module& m) override;

 private:
  ExactOpFunctions functions_;
};

}  // namespace brdf::passes
