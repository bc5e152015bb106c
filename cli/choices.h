// cli/choices.h — a CLI11 validator for an option that takes one of a fixed set of names, and the API
// profiles' and precisions' names for its messages, and --precision's list; on a comma list (->delimiter(',')) CLI11
// applies it to each element. A bad value is a CLI::ValidationError, which main() reports as a one-line usage error
// (exit status 2).
#pragma once
#include <fmt/format.h>
#include <CLI/CLI.hpp>
#include <algorithm>
#include <string>
#include <vector>

#include "cli/exit_status.h"
#include "spec/term.h"

namespace brdf::cli {

// |parse| maps a name to an optional value (emit::parse_target and the like); |expected| lists the
// names for the message and the help text ("hlsl, glsl or cpp").
template <class Parse>
CLI::Validator one_of(Parse parse, std::string expected) {
  return CLI::Validator(
      [parse, expected](std::string& s) -> std::string {
        return parse(s) ? std::string() : fmt::format("unknown value '{}' (expected {})", s, expected);
      },
      expected);
}

// The API profiles' names for messages and help texts: "ue4, ue5 or gltf".
inline std::string profile_choices() {
  std::string s;
  const size_t n = std::size(spec::kProfiles);
  for (size_t i = 0; i < n; ++i)
    s += (i == 0 ? "" : i + 1 == n ? " or " : ", ") + std::string(to_string(spec::kProfiles[i]));
  return s;
}

// The precisions' names: "fp32, fp16 or relaxed".
inline std::string precision_choices() {
  std::string s;
  const size_t n = std::size(spec::kPrecisions);
  for (size_t i = 0; i < n; ++i)
    s += (i == 0 ? "" : i + 1 == n ? " or " : ", ") + std::string(to_string(spec::kPrecisions[i]));
  return s;
}

// --precision's comma list (each name already checked by one_of(spec::parse_precision, ...)), in order; a
// precision named twice is bad input (exit status 2).
inline std::vector<spec::Precision> parse_precisions(const std::vector<std::string>& names) {
  std::vector<spec::Precision> out;
  for (const std::string& name : names) {
    const spec::Precision p = *spec::parse_precision(name);
    if (std::find(out.begin(), out.end(), p) != out.end())
      throw CliError{kBadInput, fmt::format("--precision names '{}' twice", name)};
    out.push_back(p);
  }
  return out;
}

}  // namespace brdf::cli
