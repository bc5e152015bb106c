// verify/model/reference_model.h — each approximation against the model TERMS.md's last table names (its
// TermInfo::reference), over geometrically consistent shading configurations: the "model error" of the
// report (issue 13 item 1), as opposed to the numeric error against the term's own exact mathematics.
// A configuration is one N, V, L, tangent frame, roughness and colour; each parameter of the approximation
// and of the model takes the value its semantic has there (roughness r, Alpha r², Alpha2 r⁴, NoV, VoH, ...;
// F90 is 1, the models' assumption). Both are evaluated in double (gen/ir/dual_evaluator.h): the error is
// the mathematics', not the float evaluation's. The models:
//   - a term of the spec named by the reference (Vis_SmithJoint, D_Beckmann, V_Sheen), in any profile;
//   - "F_Fresnel without the 0.99 clamp": the exact dielectric Fresnel of n = (1 + √F0) / (1 − √F0);
//   - "split-sum pre-integrated GGX Smith Schlick": verify/model/split_sum.h;
//   - "Oren-Nayar qualitative model": Oren & Nayar's qualitative model as a BRDF, σ = Roughness² as Gotanda's
//     fit takes it (reference_model.cpp says how the angles come from N, V, L).
// Terms with a sampled input (EnvBRDF, whose AB is the table's) have no model error: model_error says none,
// and no_model_reason why.
// In fp16 the approximation is what the emitted fp16 code computes: its arguments rounded to half and the
// term evaluated with brdf::half semantics (gen/ir/half_evaluator.h); the model stays in double. Relaxed
// has no one semantics (each operation may run in fp16 or fp32): it is evaluated as fp16, the narrowest
// evaluation a device may choose (lavapipe runs it in fp32, where the fp32 row holds). fp32 keeps the
// double evaluation: float's rounding (2^-24) is far below any model error, half's (2^-11) is not.
#pragma once
#include <optional>
#include <string>
#include <vector>

#include "spec/term.h"

namespace brdf::verify {

struct ShadingConfiguration {
  double nov, nol, noh, voh;            // cosines with N = z
  double xoh, yoh, xov, xol, yov, yol;  // tangent-frame projections
  std::array<double, 3> h, x, y;        // H, X, Y
  double roughness;                     // perceptual
  std::array<double, 3> colour;         // every colour parameter
};

// |n| configurations from |seed|: V and L uniform over the upper hemisphere, the tangent frame at a uniform
// angle, roughness uniform in [1/64, 1], colour channels uniform in [0, 1].
std::vector<ShadingConfiguration> shading_configurations(size_t n, uint64_t seed);

struct ModelValues {
  std::vector<double> approximation, model;  // per result component
};

// |term| (in |precision|) and its model at |c|; none when the term has no model this build computes, or is its own.
std::optional<ModelValues> model_values(const spec::Term& term, const ShadingConfiguration& c,
                                        spec::Precision precision = spec::Precision::Fp32);

struct ModelError {
  std::string model;                                            // the reference
  size_t samples = 0;                                           // configurations where both values are finite
  double max_abs = 0, mean_abs = 0, max_rel = 0, mean_rel = 0;  // over samples and result components; rel
                                                                // where the model is not 0
};

// Why |term| has no model error, in words for the report ("its input AB is read from a table, ...", "no
// reference model in the spec"); empty when it has one.
std::string no_model_reason(const spec::Term& term);

std::optional<ModelError> model_error(const spec::Term& term, size_t samples = 4096, uint64_t seed = 1,
                                      spec::Precision precision = spec::Precision::Fp32);

}  // namespace brdf::verify
