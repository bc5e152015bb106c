// cli/term_selection.cpp — --terms resolution with "did you mean" errors.
#include "cli/term_selection.h"

#include <fmt/format.h>
#include <set>

#include "cli/exit_status.h"
#include "spec/registry.h"

namespace brdf::cli {

std::vector<const spec::Term*> select_terms(spec::Profile profile, const std::vector<std::string>& names) {
  std::vector<const spec::Term*> all = spec::terms_in_profile(profile);
  if (names.empty()) return all;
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
  std::vector<const spec::Term*> out;
  for (const spec::Term* t : all)
    if (wanted.count(t->info.name)) out.push_back(t);
  return out;
}

}  // namespace brdf::cli
