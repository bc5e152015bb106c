// cli/choices.h — a CLI11 validator for an option that takes one of a fixed set of names; on a comma
// list (->delimiter(',')) CLI11 applies it to each element. A bad value is a CLI::ValidationError, which
// main() reports as a one-line usage error (exit status 2).
#pragma once
#include <fmt/format.h>
#include <CLI/CLI.hpp>
#include <string>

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

}  // namespace brdf::cli
