// gen/ir/printer.cpp — textual IR dump (fully explicit; no precedence, no inlining).
#include "gen/ir/printer.h"

#include <fmt/format.h>
#include <cctype>

namespace brdf::ir {

std::string print_function(const Module& m, uint32_t fn) {
  const Function& f = m.at(fn);
  std::string s = fmt::format("func {}(", f.name);
  for (size_t i = 0; i < f.params.size(); ++i)
    s += fmt::format("{}{} %{}", i ? ", " : "", to_string(f.params[i].type), f.params[i].name);
  s += fmt::format(") -> {}\n", to_string(f.result_type));
  for (NodeId id = 0; id < f.graph.size(); ++id) {
    const Node& n = f.graph.node(id);
    std::string op(op_info(n.op).name);
    for (char& c : op) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    std::string line = fmt::format("  %{} = {}", id, op);
    switch (n.op) {
      case Op::Param: line += fmt::format(" {}", n.aux); break;
      case Op::Const: line += fmt::format(" {}", n.value); break;
      case Op::Swizzle:
        line += " .";
        for (int k = 0; k < swizzle_count(n.aux); ++k) line += "xyzw"[swizzle_component(n.aux, k)];
        break;
      case Op::Call: line += " @" + m.at(n.aux).name; break;
      default: break;
    }
    for (int k = 0; k < n.nargs; ++k) line += fmt::format("{} %{}", k ? "," : "", n.args[k]);
    line += " : " + to_string(n.type);
    if (!f.graph.name(id).empty()) line += "  ; " + f.graph.name(id);
    s += line + "\n";
  }
  return s + fmt::format("  return %{}\n", f.result);
}

std::string print_module(const Module& m) {
  std::string s;
  for (uint32_t i = 0; i < m.size(); ++i) s += print_function(m, i);
  return s;
}

}  // namespace brdf::ir
