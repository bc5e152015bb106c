// gen/ir/module.h — functions (terms and the helpers they call) and the module that owns them.
#pragma once
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "gen/ir/graph.h"

namespace brdf::ir {

struct Parameter {
  std::string name;
  Type type;
};

// Where a function comes from: a term; a helper Unreal's Common.ush already defines (Pow5, Square);
// or a helper of the BRDF file itself (Vis_Charlie_L), which the Unreal frame must still define.
enum class Origin { Term, CommonHelper, LocalHelper };

struct Function {
  std::string name;  // the emitted name: "D_GGX", "Pow5"
  std::vector<Parameter> params;
  Type result_type;
  Graph graph;
  NodeId result = 0;
  Origin origin = Origin::Term;

  // "D_GGX(float,float)": unique within a module (overloads differ by parameter types).
  std::string key() const;
};

std::string function_key(const std::string& name, const std::vector<Type>& param_types);

class Module {
 public:
  // Adds |f| (its key must be new) and returns its index.
  uint32_t add(std::unique_ptr<Function> f);
  std::optional<uint32_t> find(const std::string& key) const;

  size_t size() const { return functions_.size(); }
  Function& at(uint32_t i) { return *functions_[i]; }
  const Function& at(uint32_t i) const { return *functions_[i]; }

 private:
  std::vector<std::unique_ptr<Function>> functions_;
};

}  // namespace brdf::ir
