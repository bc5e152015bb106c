// spec/exact_ops.h — exact-op mode's software pow, exp, exp2, log, log2 and rsqrt: DSL helpers built
// only from + - * /, sqrt, comparisons, select and abs, with literals, so that they give the same bits
// on every target whose basic operations are correctly rounded (the C++ with -ffp-contract=off, a GPU
// with `precise`). No bit casts exist in the IR: rounding to an integer is the 1.5·2^23 add-subtract,
// 2^n a product of exact powers of two selected by the bits of n, the exponent of x found by exact
// scaling, and the parts that need more than float precision are double-float (Dekker's products).
//
// Accuracy (tests/spec/exact_ops_test.cpp holds them to it against MPFR): log2, log, exp2, exp and rsqrt
// (1/sqrt, two roundings) within 1.5 ULP over all finite floats; pow within 5 ULP where |y·log2 x| <= 126
// (results that are normal floats): log2's double-float value is good to about 2^-30 relative (its
// series tail is a float), which y·log2 x magnifies. Not correctly rounded, and need not be: the mode compares targets
// with each other, not with the exact value.
// Edge behaviour, as C's: log(0) = -inf, log(x < 0) = NaN, log(inf) = inf; exp2 overflows to inf and
// underflows through the subnormals to +0 (one rounding); pow(x, 0) = pow(1, y) = 1 (even for NaN),
// pow(0, y > 0) = +0, pow(0, y < 0) = +inf, pow(inf, y) = inf or 0, pow(x < 0, y) = NaN (the GPU's pow is
// undefined there; C's would give a value for an integer y); NaN propagates otherwise.
#pragma once
#include "gen/ir/module.h"
#include "gen/passes/exact_op_pass.h"

namespace brdf::spec {

// Traces the helpers into |m| (those already there are reused) and returns their indices for
// passes::ExactOpPass. Their names: ExactPow, ExactExp, ExactExp2, ExactLog, ExactLog2, ExactRsqrt, and
// the double-float kernels they share, ExactLog2Split and ExactExp2Split.
passes::ExactOpFunctions add_exact_op_helpers(ir::Module& m);

// Whether function |fn| of |m| reaches a call of an exact-op helper (else its exact-op form differs
// from its emitted form only by composites spelled out as the C++ prelude defines them).
bool calls_exact_op_helpers(const ir::Module& m, uint32_t fn);

}  // namespace brdf::spec
