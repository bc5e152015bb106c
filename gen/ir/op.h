// gen/ir/op.h — the Op enum and its static info, expanded from ops.def.
#pragma once
#include <cstdint>
#include <string_view>

namespace brdf::ir {

// C-like precedence classes, loosest first. Emitters parenthesise from these.
enum class Prec : uint8_t { Conditional, Equality, Relational, Additive, Multiplicative, Unary, Postfix, Primary };

enum OpFlags : unsigned {
  kLeaf = 1,
  kArith = 2,
  kCompare = 4,
  kIntrinsic = 8,
  kOnce = 16,
  kStructure = 32
};  // (ops.def)

enum class Op : uint8_t {
#define BRDF_OP(name, token, prec, arity, flags, eval, member) name,
#include "gen/ir/ops.def"
#undef BRDF_OP
};

struct OpInfo {
  std::string_view name;   // "Mul"
  std::string_view token;  // "*", or the default intrinsic spelling "min"
  Prec prec;
  int arity;  // -1: variadic
  unsigned flags;
};

const OpInfo& op_info(Op op);
inline bool has_flag(Op op, OpFlags f) { return (op_info(op).flags & f) != 0; }

}  // namespace brdf::ir
