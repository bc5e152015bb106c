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
//
// fp16 (add_exact_op_helpers(m, Precision::Fp16)): the same functions over halves, evaluated in half by
// every target (the module is printed with half types; every literal is a half). The constants change
// (1.5·2^10 rounds to an integer, Veltkamp's split is 2^6 + 1), the double-word parts are double-half,
// and half's narrow range shapes the algorithms: log2's reduced argument is carried scaled by 2^10 (its
// low parts would otherwise be subnormal), a split of |y| > 512 is scaled first (y·65 overflows above
// 1007), exp clamps |x| to 32 before its split, and 2^n takes at most 2^±8 and then bits down to 2^-24.
// Accuracy against MPFR (tests/spec/exact_ops_half_test.cpp, exhaustively over all 65,536 halves): log2
// 0.52, log 0.53, exp2 0.97, exp 1.16, rsqrt 1.33 half ULP at most; pow 1.02 half ULP at most on a grid
// of 253,944 pairs whose results are normal halves. The edge cases are the fp32 ones with half's limits:
// log2(2^-24) = -24, exp2 overflows to inf from 16 and underflows through the subnormals to 2^-24 and 0.
#pragma once
#include "gen/ir/module.h"
#include "gen/passes/exact_op_pass.h"
#include "spec/term.h"

namespace brdf::spec {

// Traces the helpers of |precision| into |m| (those already there are reused: one module, one precision)
// and returns their indices for passes::ExactOpPass. Their names, the same in both precisions (one
// emitted file is one precision): ExactPow, ExactExp, ExactExp2, ExactLog, ExactLog2, ExactRsqrt, and
// the double-word kernels they share, ExactLog2Split and ExactExp2Split. Relaxed has no exact-op form
// (std::invalid_argument): a device may compute each of its operations in fp16 or fp32.
passes::ExactOpFunctions add_exact_op_helpers(ir::Module& m, Precision precision = Precision::Fp32);

// Whether function |fn| of |m| reaches a call of an exact-op helper (else its exact-op form differs
// from its emitted form only by composites spelled out as the C++ prelude defines them).
bool calls_exact_op_helpers(const ir::Module& m, uint32_t fn);

}  // namespace brdf::spec
