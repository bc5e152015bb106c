// spec/registry.h — every term of the spec, looked up by name and profile, and traced into a module.
#pragma once
#include <string>
#include <vector>

#include "gen/ir/module.h"
#include "spec/term.h"

namespace brdf::spec {

// Every term definition, in spec order (family by family, as TERMS.md lists them; the gltf profile's last).
const std::vector<Term>& all_terms();

// Every definition of variant |v| (spec/term.h), in spec order.
std::vector<const Term*> all_terms(Variant v);

// The terms of |profile| of variant |v| (by default the shipped ones: the profile's own output), in spec order.
std::vector<const Term*> terms_in_profile(Profile profile, Variant v = Variant::Shipped);

// The terms of |profile| named |name| (overloads share a name), of any variant (a variant's name is its
// own: D_GGX_Stable); empty when there is none.
std::vector<const Term*> find_terms(Profile profile, const std::string& name);

// The |v| variant of the shipped term |original|: the definition that names it as its original and has its
// profiles and parameter types; nullptr where the spec has none. |original| itself for Variant::Shipped.
const Term* variant_of(const Term& original, Variant v);

// Up to |n| term names (of any profile) closest to |name| by edit distance, for "did you mean" errors.
std::vector<std::string> closest_names(const std::string& name, size_t n = 3);

// A module holding |terms| (in the given order) and every helper they call. term_functions[i] is the
// module index of terms[i].
struct TracedModule {
  ir::Module module;
  std::vector<uint32_t> term_functions;
};
TracedModule trace_terms(const std::vector<const Term*>& terms);

// Per-family registration, one function per spec file.
void add_diffuse_terms(std::vector<Term>& terms);
void add_ndf_terms(std::vector<Term>& terms);
void add_visibility_terms(std::vector<Term>& terms);
void add_fresnel_terms(std::vector<Term>& terms);
void add_environment_terms(std::vector<Term>& terms);
void add_gltf_terms(std::vector<Term>& terms);  // the gltf profile's terms, of several families

}  // namespace brdf::spec
