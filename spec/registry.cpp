// spec/registry.cpp — the term table and its lookups.
#include "spec/registry.h"

#include <algorithm>
#include <set>

namespace brdf::spec {

const std::vector<Term>& all_terms() {
  static const std::vector<Term> terms = [] {
    std::vector<Term> t;
    add_diffuse_terms(t);
    add_ndf_terms(t);
    add_visibility_terms(t);
    add_fresnel_terms(t);
    add_environment_terms(t);
    add_gltf_terms(t);
    return t;
  }();
  return terms;
}

std::vector<const Term*> all_terms(Variant v) {
  std::vector<const Term*> out;
  for (const Term& t : all_terms())
    if (t.info.variant == v) out.push_back(&t);
  return out;
}

std::vector<const Term*> terms_in_profile(Profile profile, Variant v) {
  std::vector<const Term*> out;
  for (const Term* t : all_terms(v))
    if (t->info.in_profile(profile)) out.push_back(t);
  return out;
}

std::vector<const Term*> find_terms(Profile profile, const std::string& name) {
  std::vector<const Term*> out;
  for (const Term& t : all_terms())
    if (t.info.in_profile(profile) && t.info.name == name) out.push_back(&t);
  return out;
}

const Term* variant_of(const Term& original, Variant v) {
  if (v == Variant::Shipped) return &original;
  auto types = [](const TermInfo& i) {
    std::vector<ir::Type> out;
    for (const ParamInfo& p : i.params) out.push_back(p.type);
    return out;
  };
  for (const Term& t : all_terms())
    if (t.info.variant == v && t.info.variant_of == original.info.name && t.info.profiles == original.info.profiles &&
        types(t.info) == types(original.info))
      return &t;
  return nullptr;
}

namespace {
size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<size_t> row(b.size() + 1);
  for (size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (size_t i = 1; i <= a.size(); ++i) {
    size_t diag = row[0];
    row[0] = i;
    for (size_t j = 1; j <= b.size(); ++j) {
      size_t up = row[j];
      bool same =
          std::tolower(static_cast<unsigned char>(a[i - 1])) == std::tolower(static_cast<unsigned char>(b[j - 1]));
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diag + (same ? 0 : 1)});
      diag = up;
    }
  }
  return row[b.size()];
}
}  // namespace

std::vector<std::string> closest_names(const std::string& name, size_t n) {
  std::set<std::string> names;
  for (const Term& t : all_terms()) names.insert(t.info.name);
  std::vector<std::pair<size_t, std::string>> ranked;
  for (const std::string& s : names) ranked.emplace_back(edit_distance(name, s), s);
  std::stable_sort(ranked.begin(), ranked.end(), [](auto& x, auto& y) { return x.first < y.first; });
  std::vector<std::string> out;
  for (size_t i = 0; i < ranked.size() && i < n; ++i) out.push_back(ranked[i].second);
  return out;
}

TracedModule trace_terms(const std::vector<const Term*>& terms) {
  TracedModule tm;
  for (const Term* t : terms) tm.term_functions.push_back(t->trace(tm.module));
  return tm;
}

}  // namespace brdf::spec
