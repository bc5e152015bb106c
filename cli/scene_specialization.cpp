// cli/scene_specialization.cpp — the specialized terms and their manifest entries.
#include "cli/scene_specialization.h"

#include <fmt/format.h>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "cli/exit_status.h"

namespace brdf::cli {

std::vector<const spec::Term*> SceneSpecialization::pointers() const {
  std::vector<const spec::Term*> out;
  for (const scene::SpecializedTerm& t : terms) out.push_back(&t.term);
  return out;
}

SceneSpecialization specialize_scene(SceneSelection& sel, passes::SpecializeFault fault) {
  SceneSpecialization s;
  try {
    for (const auto& t : sel.narrowed) s.terms.push_back(scene::specialize_term(*t, fault));
  } catch (const std::runtime_error& e) {
    throw CliError{kBadInput, e.what()};
  }
  nlohmann::ordered_json manifest = nlohmann::ordered_json::parse(sel.manifest);
  for (auto& entry : manifest["terms"]) {
    nlohmann::ordered_json changes = nlohmann::ordered_json::array();
    for (const scene::SpecializedTerm& t : s.terms) {
      if (t.term.info.name != entry["name"]) continue;
      for (const passes::Specialization& c : t.changes)
        changes.push_back({{"signature", t.term.info.signature()}, {"removed", c.what}, {"why", c.why}});
    }
    entry["specialized"] = changes;
  }
  sel.manifest = manifest.dump(2) + "\n";
  size_t n = 0;
  for (const scene::SpecializedTerm& t : s.terms) {
    for (const passes::Specialization& c : t.changes)
      s.summary += fmt::format("specialized {}: {}: {}\n", t.term.info.key(), c.what, c.why);
    n += t.changes.size();
  }
  s.summary += fmt::format("specialized {} terms: {} changes\n", s.terms.size(), n);
  return s;
}

}  // namespace brdf::cli
