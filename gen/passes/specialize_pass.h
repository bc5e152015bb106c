// gen/passes/specialize_pass.h — specialization of one function to ranges of its parameters (range_analysis.h):
// a guard that provably cannot trigger is removed (max(x, c) -> x where x < c never holds, min likewise,
// clamp / saturate -> x where x lies inside the bounds, select(c, a, b) -> a or b where c is decided), and a
// node whose range is one float value (not NaN, a zero of known sign) becomes that literal. A guard with an
// operand that may be NaN is kept (a GPU's min/max is undefined there), and so is one whose operands may meet
// at zeros of different signs (max(-0, +0): the C++ gives -0, a GPU either). No change alters a float result
// for inputs in the ranges, bit for bit, on the C++ semantics. Only the function's own body is rewritten:
// calls stay calls (helpers are shared). Every change is recorded with its reason.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "gen/passes/pass.h"
#include "gen/passes/range_analysis.h"

namespace brdf::passes {

struct Specialization {
  std::string function;  // "D_GGX"
  std::string what;      // "max(NoV, 1e-05) -> NoV"
  std::string why;       // "NoV in [0.0625, 1] is never below 1e-05 over the scene"
};

// A deliberately wrong rule, for tests that show the verifier catching a bad specialization.
enum class SpecializeFault { None, MaxAlwaysRemoved };

class SpecializePass : public Pass {
 public:
  // |params|: one range per parameter component of function |fn| (analyse_ranges); |over| ends each reason
  // ("over the scene").
  SpecializePass(uint32_t fn, std::vector<ValueRange> params, std::string over = "over the input ranges",
                 SpecializeFault fault = SpecializeFault::None)
      : fn_(fn), params_(std::move(params)), over_(std::move(over)), fault_(fault) {}
  std::string_view name() const override { return "specialize"; }
  Status run(ir::Module& m) override;
  // What the last run changed, in node order; empty when nothing.
  const std::vector<Specialization>& changes() const { return changes_; }

 private:
  uint32_t fn_;
  std::vector<ValueRange> params_;
  std::string over_;
  SpecializeFault fault_;
  std::vector<Specialization> changes_;
};

}  // namespace brdf::passes
