// gen/passes/pass.h — the pass interface and the pass manager (SPIRV-Tools style): one pass per file,
// a three-valued status, and an optional IR dump between passes. Passes never throw.
#pragma once
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "gen/ir/module.h"

namespace brdf::passes {

enum class Status { Failure, Changed, Unchanged };

class Pass {
 public:
  virtual ~Pass() = default;
  virtual std::string_view name() const = 0;  // the CLI spelling: "const-fold"
  virtual Status run(ir::Module& m) = 0;
};

class PassManager {
 public:
  void add(std::unique_ptr<Pass> p) { passes_.push_back(std::move(p)); }
  // Runs every pass in order, stopping at the first Failure. With |dump| set, the module's IR text after
  // each pass is appended to it.
  Status run(ir::Module& m, std::string* dump = nullptr);
  std::vector<std::string_view> names() const;

 private:
  std::vector<std::unique_ptr<Pass>> passes_;
};

// The passes every emit runs, in order: const-fold, cse, dce. None changes a floating-point result.
PassManager default_pipeline();
// The pass named |name|, or null.
std::unique_ptr<Pass> make_pass(std::string_view name);

}  // namespace brdf::passes
