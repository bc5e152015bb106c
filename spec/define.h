// spec/define.h — how a spec file declares a term: parameter metadata builders and define_term, which
// takes the parameter types from the definition's own signature (so no type is written twice).
#pragma once
#include <string>
#include <utility>
#include <vector>

#include "spec/dsl.h"
#include "spec/term.h"

namespace brdf::spec {

// Parameter metadata; the type comes from the definition's signature.
inline ParamInfo roughness(const char* name) { return {name, {}, Semantic::Roughness, {Domain::Interval, 0, 1}}; }
inline ParamInfo alpha(const char* name) { return {name, {}, Semantic::Alpha, {Domain::Interval, 0, 1}}; }
inline ParamInfo alpha2(const char* name) { return {name, {}, Semantic::Alpha2, {Domain::Interval, 0, 1}}; }
// A colour; |s| says which (DiffuseColor, SpecularColor or F90).
inline ParamInfo colour(const char* name, Semantic s) { return {name, {}, s, {Domain::Color, 0, 1}}; }
inline ParamInfo weight(const char* name, float lo, float hi) {
  return {name, {}, Semantic::Weight, {Domain::Interval, lo, hi}};
}
// A cosine of two unit vectors of the sampled geometry, clamped to the front hemisphere by the caller.
inline ParamInfo cosine(const char* name, Semantic s) { return {name, {}, s, {Domain::Geometric, 0, 1}}; }
// A tangent-frame projection (XoH, YoV, ...): any sign.
inline ParamInfo projection(const char* name, Semantic s) { return {name, {}, s, {Domain::Geometric, -1, 1}}; }
inline ParamInfo unit_vector(const char* name, Semantic s) { return {name, {}, s, {Domain::UnitVector, -1, 1}}; }
// A value read from a table whose entries lie in [lo, hi] (each component); TermInfo::samples says how.
inline ParamInfo sampled(const char* name, float lo = 0, float hi = 1) {
  return {name, {}, Semantic::Sampled, {Domain::Interval, lo, hi}};
}

// Throws (BRDF0005) unless every sampled parameter of |info| has exactly one TableSample that fits it: as
// many channels as the parameter has components, two coordinates naming its inputs, and inputs that are
// scalars (their type is set here) named unlike the term's other parameters.
void check_samples(TermInfo& info);

// The metadata of a term of one family, built the same way in every spec file:
//   const TermFamily vis{Family::Visibility, "Vis_SmithJoint"};
//   define_term(vis("Vis_Schlick", {Profile::Ue4}, {roughness("Roughness"), kNoV, kNoL}, schlick), &vis_schlick_ue4);
// A term approximates the family's reference model (TERMS.md's last table) unless it names its own
// ("" for none), and its result lies in the family's output range; its result type comes from the
// definition (define_term).
struct TermFamily {
  Family family;
  const char* reference = "";
  OutputRange output = {};  // every term of the family: >= 0 unless the family says more

  TermInfo operator()(const char* name, std::vector<Profile> profiles, std::vector<ParamInfo> params,
                      const char* citation = "", const char* own_reference = nullptr) const {
    return TermInfo{.name = name,
                    .family = family,
                    .profiles = std::move(profiles),
                    .citation = citation,
                    .params = std::move(params),
                    .result = {},
                    .reference = own_reference ? own_reference : reference,
                    .output = output};
  }
};

// The metadata of the stable variant of |original| (spec/term.h's Variant): the original's, named
// original + "_Stable" (a name no Unreal or glTF symbol has, so both fit in one file), with |reason| (what it
// computes differently, and why that is stable) as its citation's first line. Its definition must take the
// original's parameters (define_term checks the count and types against the metadata).
TermInfo stable_variant(const TermInfo& original, const char* reason);

// Declares a term from |info| (name, family, profiles, citation, parameters, reference) and |body|.
template <class R, class... A>
Term define_term(TermInfo info, R (*body)(A...)) {
  if (info.params.size() != sizeof...(A))
    throw DslError(Diag::TermSignature, info.name + ": metadata lists " + std::to_string(info.params.size()) +
                                            " parameters, the definition takes " + std::to_string(sizeof...(A)));
  size_t i = 0;
  ((info.params[i++].type = A::type()), ...);
  info.result = R::type();
  for (const ParamInfo& p : info.params) {
    bool vec3 = p.type == ir::Type::f32(3);
    bool wants_vec3 = p.domain.kind == Domain::Color || p.domain.kind == Domain::UnitVector;
    if (vec3 != wants_vec3)
      throw DslError(Diag::TermSignature, info.name + ": parameter " + p.name + " has type " + ir::to_string(p.type) +
                                              ", which its domain does not fit");
  }
  check_samples(info);
  std::vector<std::string> names;
  for (const ParamInfo& p : info.params) names.push_back(p.name);
  std::string name = info.name;
  return Term{std::move(info), [name, names, body](ir::Module& m) {
                return dsl::trace_function(m, name, names, body, ir::Origin::Term);
              }};
}

}  // namespace brdf::spec
