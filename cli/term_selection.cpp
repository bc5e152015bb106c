// cli/term_selection.cpp — --terms and --variant resolution with "did you mean" errors.
#include "cli/term_selection.h"

#include <fmt/format.h>

#include <algorithm>
#include <set>

#include "cli/exit_status.h"
#include "spec/registry.h"

namespace brdf::cli {

std::vector<const spec::Term*> select_terms(spec::Profile profile, const std::vector<std::string>& names,
                                            const std::vector<spec::Variant>& variants) {
  std::set<std::string> wanted;
  for (const std::string& n : names) {
    if (spec::find_terms(profile, n).empty()) {
      std::vector<std::string_view> others;  // the profiles that do have it
      for (spec::Profile other : spec::kProfiles)
        if (!spec::find_terms(other, n).empty()) others.push_back(spec::to_string(other));
      if (!others.empty())
        throw CliError{kBadInput, fmt::format("term '{}' is not in the {} profile (it is in {}: use --api {})", n,
                                              spec::to_string(profile), fmt::join(others, ", "), others[0])};
      throw CliError{kBadInput,
                     fmt::format("unknown term '{}'; closest: {}", n, fmt::join(spec::closest_names(n), ", "))};
    }
    wanted.insert(n);
  }
  auto asked = [&](spec::Variant v) { return std::find(variants.begin(), variants.end(), v) != variants.end(); };
  std::vector<const spec::Term*> out;
  for (const spec::Term* t : spec::terms_in_profile(profile)) {
    const bool named = names.empty() || wanted.count(t->info.name);
    for (spec::Variant v : spec::kVariants) {
      const spec::Term* x = spec::variant_of(*t, v);
      // A variant's own name selects it; the original's name selects the variants asked for.
      if (x && ((named && asked(v)) || (v != spec::Variant::Shipped && wanted.count(x->info.name)))) out.push_back(x);
    }
  }
  if (out.empty()) {
    std::vector<std::string> with;  // the terms that have a variant asked for
    for (const spec::Term* t : spec::terms_in_profile(profile))
      for (spec::Variant v : variants)
        if (v != spec::Variant::Shipped && spec::variant_of(*t, v)) with.push_back(t->info.name);
    with.erase(std::unique(with.begin(), with.end()), with.end());
    std::vector<std::string_view> vs;
    for (spec::Variant v : variants) vs.push_back(spec::to_string(v));
    const std::string of = names.empty() ? std::string("any term") : fmt::format("{}", fmt::join(names, ", "));
    const std::string have = with.empty() ? std::string("none") : fmt::format("{}", fmt::join(with, ", "));
    throw CliError{kBadInput, fmt::format("no {} variant of {} in the {} profile (the terms that have one: {})",
                                          fmt::join(vs, " or "), of, spec::to_string(profile), have)};
  }
  return out;
}

std::vector<spec::Variant> parse_variants(const std::vector<std::string>& names) {
  std::vector<spec::Variant> out;
  for (const std::string& n : names)
    if (const std::optional<spec::Variant> v = spec::parse_variant(n)) out.push_back(*v);
  return out;
}

std::string variant_choices() {
  std::string s;
  const size_t n = std::size(spec::kVariants);
  for (size_t i = 0; i < n; ++i)
    s += (i == 0 ? "" : i + 1 == n ? " or " : ", ") + std::string(to_string(spec::kVariants[i]));
  return s;
}

}  // namespace brdf::cli
