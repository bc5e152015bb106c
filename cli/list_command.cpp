// cli/list_command.cpp — the term table.
#include "cli/list_command.h"

#include <fmt/format.h>
#include <algorithm>
#include <cmath>
#include <optional>

#include "cli/choices.h"
#include "cli/exit_status.h"
#include "cli/term_selection.h"
#include "emit/emit_options.h"
#include "spec/half_constants.h"
#include "spec/registry.h"

namespace brdf::cli {

CLI::App* add_list_command(CLI::App& app, ListArgs& a) {
  CLI::App* cmd = app.add_subcommand("list", "List every term: family, signature, API profiles, citation");
  cmd->add_option("--api", a.api, "only the terms of this profile (" + profile_choices() + ")")
      ->check(one_of(emit::parse_profile, profile_choices()));
  cmd->add_option("--precision", a.precision,
                  "fp16: instead of the table, the constants that change when rounded to half (the value each "
                  "becomes, and whether it is subnormal, 0 or inf there)")
      ->check(CLI::IsMember({"fp16"}));
  cmd->add_option("--variant", a.variants,
                  "shipped (the profiles' own terms), stable (the stable variants: D_GGX_Stable, ...), or a comma "
                  "list of them")
      ->delimiter(',')
      ->check(one_of(spec::parse_variant, variant_choices()))
      ->capture_default_str();
  return cmd;
}

namespace {

std::string profiles_of(const spec::TermInfo& info) {
  std::string profiles;
  for (spec::Profile p : info.profiles) profiles += (profiles.empty() ? "" : ",") + std::string(spec::to_string(p));
  return profiles;
}

// One line per constant of each term that changes in half; the count at the end.
void print_half_constants(const std::optional<spec::Profile>& only, const std::vector<spec::Variant>& variants) {
  fmt::print("{:<52} {:<20} {:>16} {:>16} {:>10}  {}\n", "term", "in", "constant", "in half", "change", "kind");
  size_t count = 0;
  for (const spec::Term& t : spec::all_terms()) {
    if (only && !t.info.in_profile(*only)) continue;
    if (std::find(variants.begin(), variants.end(), t.info.variant) == variants.end()) continue;
    for (const spec::HalfConstant& c : spec::constants_changed_in_half(t)) {
      const std::string shown = c.name.empty() ? fmt::format("{}", c.value) : fmt::format("{} {}", c.name, c.value);
      const std::string change =
          std::isfinite(c.in_half) ? fmt::format("{:+.3g} %", (c.in_half / c.value - 1) * 100) : std::string("-");
      fmt::print("{:<52} {:<8} {:<20} {:>16} {:>16} {:>10}  {}\n", t.info.key(), profiles_of(t.info), c.function, shown,
                 c.in_half, change, c.change);
      ++count;
    }
  }
  fmt::print("{} constants change in half (round to nearest even)\n", count);
}

}  // namespace

int run_list(const ListArgs& a) {
  std::optional<spec::Profile> only;
  if (!a.api.empty()) {
    only = emit::parse_profile(a.api);  // (checked by the option's validator)
  }
  if (a.precision == "fp16") {
    print_half_constants(only, parse_variants(a.variants));
    return kOk;
  }
  fmt::print("{:<12} {:<8} {:<96} {}\n", "family", "profile", "signature", "citation");
  const std::vector<spec::Variant> variants = parse_variants(a.variants);
  for (const spec::Term& t : spec::all_terms()) {
    if (only && !t.info.in_profile(*only)) continue;
    if (std::find(variants.begin(), variants.end(), t.info.variant) == variants.end()) continue;
    fmt::print("{:<12} {:<8} {:<96} {}\n", spec::to_string(t.info.family), profiles_of(t.info), t.info.signature(),
               t.info.variant == spec::Variant::Shipped
                   ? t.info.citation
                   : fmt::format("{} variant of {}: {}", spec::to_string(t.info.variant), t.info.variant_of,
                                 t.info.variant_reason));
  }
  return kOk;
}

}  // namespace brdf::cli
