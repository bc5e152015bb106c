// cli/term_selection.h — turns --api, --terms and --variant into the list of terms to work on.
#pragma once
#include <string>
#include <vector>

#include "spec/term.h"

namespace brdf::cli {

// The terms of |profile| named in |names| (all overloads of each name; in spec order), or every term of
// the profile when |names| is empty, in the |variants| asked for (--variant): each shipped term where
// Shipped is asked for, followed by its stable variant (spec/term.h) where Stable is asked for and the
// spec has one. A name may name a variant itself (D_GGX_Stable), which selects it whatever |variants| says.
// An unknown name is a CliError(kBadInput) that names the closest existing terms, and says when the name
// exists only in another profile; so is a selection without a term (a named term has no variant asked for).
std::vector<const spec::Term*> select_terms(spec::Profile profile, const std::vector<std::string>& names,
                                            const std::vector<spec::Variant>& variants = {spec::Variant::Shipped});

// The variants of a --variant list of names (each checked by the option's validator).
std::vector<spec::Variant> parse_variants(const std::vector<std::string>& names);

// The variants' names for messages and help texts: "shipped or stable".
std::string variant_choices();

}  // namespace brdf::cli
