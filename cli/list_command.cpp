// cli/list_command.cpp — the term table.
#include "cli/list_command.h"

#include <fmt/format.h>

#include "cli/choices.h"
#include "cli/exit_status.h"
#include "emit/emit_options.h"
#include "spec/registry.h"

namespace brdf::cli {

CLI::App* add_list_command(CLI::App& app, ListArgs& a) {
  CLI::App* cmd = app.add_subcommand("list", "List every term: family, signature, API profiles, citation");
  cmd->add_option("--api", a.api, "only the terms of this profile (" + profile_choices() + ")")
      ->check(one_of(emit::parse_profile, profile_choices()));
  return cmd;
}

int run_list(const ListArgs& a) {
  std::optional<spec::Profile> only;
  if (!a.api.empty()) {
    only = emit::parse_profile(a.api);  // (checked by the option's validator)
  }
  fmt::print("{:<12} {:<8} {:<96} {}\n", "family", "profile", "signature", "citation");
  for (const spec::Term& t : spec::all_terms()) {
    if (only && !t.info.in_profile(*only)) continue;
    std::string profiles;
    for (spec::Profile p : t.info.profiles) {
      if (!profiles.empty()) profiles += ',';
      profiles += spec::to_string(p);
    }
    fmt::print("{:<12} {:<8} {:<96} {}\n", spec::to_string(t.info.family), profiles, t.info.signature(),
               t.info.citation);
  }
  return kOk;
}

}  // namespace brdf::cli
