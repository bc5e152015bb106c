// gen/passes/dce_pass.h — dead-code elimination: drops every node the result does not reach (parameters
// stay: they are the signature).
#pragma once
#include "gen/passes/pass.h"

namespace brdf::passes {

class DcePass : public Pass {
 public:
  std::string_view name() const override { return "dce"; }
  Status run(ir::Module& m) override;
};

}  // namespace brdf::passes
