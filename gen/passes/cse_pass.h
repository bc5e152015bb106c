// gen/passes/cse_pass.h — common-subexpression elimination. Graph::make hash-conses, so a graph built
// through it is already CSE'd; after a rewrite (folding can make two nodes equal) this pass rebuilds the
// graph to merge them again. Merging identical pure computations changes no result.
#pragma once
#include "gen/passes/pass.h"

namespace brdf::passes {

class CsePass : public Pass {
 public:
  std::string_view name() const override { return "cse"; }
  Status run(ir::Module& m) override;
};

}  // namespace brdf::passes
