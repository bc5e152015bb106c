// cli/term_selection.h — turns --api and --terms into the list of terms to work on.
#pragma once
#include <string>
#include <vector>

#include "spec/term.h"

namespace brdf::cli {

// The terms of |profile| named in |names| (all overloads of each name; in spec order), or every term of
// the profile when |names| is empty. An unknown name is a CliError(kBadInput) that names the closest
// existing terms, and says when the name exists only in the other profile.
std::vector<const spec::Term*> select_terms(spec::Profile profile, const std::vector<std::string>& names);

}  // namespace brdf::cli
