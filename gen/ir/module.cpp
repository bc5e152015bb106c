// gen/ir/module.cpp — function keys and the module's function table.
#include "gen/ir/module.h"

#include "gen/ir/diagnostics.h"

namespace brdf::ir {

std::string function_key(const std::string& name, const std::vector<Type>& param_types) {
  std::string key = name + "(";
  for (size_t i = 0; i < param_types.size(); ++i) {
    if (i) key += ',';
    key += to_string(param_types[i]);  // (appending, not "," + string: GCC 12 warns falsely on that)
  }
  return key + ")";
}

std::string Function::key() const {
  std::vector<Type> types;
  for (const Parameter& p : params) types.push_back(p.type);
  return function_key(name, types);
}

uint32_t Module::add(std::unique_ptr<Function> f) {
  internal_check(!find(f->key())) << "function " << f->key() << " added twice";
  functions_.push_back(std::move(f));
  return static_cast<uint32_t>(functions_.size() - 1);
}

std::optional<uint32_t> Module::find(const std::string& key) const {
  for (uint32_t i = 0; i < functions_.size(); ++i)
    if (functions_[i]->key() == key) return i;
  return std::nullopt;
}

}  // namespace brdf::ir
