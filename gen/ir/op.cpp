// gen/ir/op.cpp — the op-info table and type spelling.
#include "gen/ir/op.h"

#include "gen/ir/type.h"

namespace brdf::ir {

const OpInfo& op_info(Op op) {
  static constexpr OpInfo table[] = {
#define BRDF_OP(name, token, prec, arity, flags, eval, member) {#name, token, Prec::prec, arity, flags},
#include "gen/ir/ops.def"
#undef BRDF_OP
  };
  return table[static_cast<int>(op)];
}

std::string to_string(Type t) {
  std::string s = t.kind == ScalarKind::Bool ? "bool" : "float";
  if (t.width > 1) s += static_cast<char>('0' + t.width);
  return s;
}

}  // namespace brdf::ir
