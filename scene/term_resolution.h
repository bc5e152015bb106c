// scene/term_resolution.h — a profile's term name looked up in the spec registry: the overloads of the
// profile's API, else of another profile, else none (a name a later build adds: the lookup tolerates it).
#pragma once
#include <string>
#include <string_view>
#include <vector>

#include "spec/term.h"

namespace brdf::scene {

struct TermResolution {
  std::vector<const spec::Term*> terms;  // every overload of the name found, in spec order
  std::string profile;                   // the API profile they were found in; "" when none
  bool found() const { return !terms.empty(); }
};

// The overloads named |name| in the API profile |api|; where it has none, those of the first profile (in
// spec order) that has the name; where no profile has it, none.
TermResolution resolve_term(std::string_view api, std::string_view name);

// The names of the registry's terms of the API profile |api| (empty when the build has no such profile),
// each once, in spec order.
std::vector<std::string> term_names_in(std::string_view api);

}  // namespace brdf::scene
