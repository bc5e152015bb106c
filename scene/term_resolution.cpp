// scene/term_resolution.cpp — lookups by the profile's name string, so that scene/ needs no list of the
// API profiles a build has.
#include "scene/term_resolution.h"

#include <algorithm>

#include "spec/registry.h"

namespace brdf::scene {

namespace {

bool in_api(const spec::TermInfo& t, std::string_view api) {
  return std::any_of(t.profiles.begin(), t.profiles.end(), [&](spec::Profile p) { return spec::to_string(p) == api; });
}

}  // namespace

TermResolution resolve_term(std::string_view api, std::string_view name) {
  TermResolution r;
  for (const spec::Term* t : spec::all_terms(spec::Variant::Shipped))
    if (t->info.name == name && in_api(t->info, api)) r.terms.push_back(t);
  if (r.found()) {
    r.profile = api;
    return r;
  }
  for (const spec::Term* t : spec::all_terms(spec::Variant::Shipped)) {
    if (t->info.name != name || t->info.profiles.empty()) continue;
    const std::string_view other = spec::to_string(t->info.profiles.front());
    if (r.profile.empty()) r.profile = other;
    if (in_api(t->info, r.profile)) r.terms.push_back(t);
  }
  return r;
}

std::vector<std::string> term_names_in(std::string_view api) {
  std::vector<std::string> names;
  for (const spec::Term* t : spec::all_terms(spec::Variant::Shipped))
    if (in_api(t->info, api) && std::find(names.begin(), names.end(), t->info.name) == names.end())
      names.push_back(t->info.name);
  return names;
}

}  // namespace brdf::scene
