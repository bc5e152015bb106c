// gen/passes/pass.cpp — the pass manager and the pass factory.
#include "gen/passes/pass.h"

#include <exception>

#include "gen/ir/printer.h"
#include "gen/passes/const_fold_pass.h"
#include "gen/passes/cse_pass.h"
#include "gen/passes/dce_pass.h"

namespace brdf::passes {

Status PassManager::run(ir::Module& m, std::string* dump) {
  Status overall = Status::Unchanged;
  for (auto& p : passes_) {
    Status s;
    try {
      s = p->run(m);
    } catch (const std::exception&) {
      s = Status::Failure;
    }
    if (dump) *dump += "; after " + std::string(p->name()) + "\n" + ir::print_module(m);
    if (s == Status::Failure) return s;
    if (s == Status::Changed) overall = s;
  }
  return overall;
}

std::vector<std::string_view> PassManager::names() const {
  std::vector<std::string_view> out;
  for (auto& p : passes_) out.push_back(p->name());
  return out;
}

std::unique_ptr<Pass> make_pass(std::string_view name) {
  if (name == "const-fold") return std::make_unique<ConstFoldPass>();
  if (name == "cse") return std::make_unique<CsePass>();
  if (name == "dce") return std::make_unique<DcePass>();
  return nullptr;
}

PassManager default_pipeline() {
  PassManager pm;
  for (const char* n : {"const-fold", "cse", "dce"}) pm.add(make_pass(n));
  return pm;
}

}  // namespace brdf::passes
