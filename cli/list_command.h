// cli/list_command.h — `brdfgen list`: every term with its family, signature, profiles and citation.
#pragma once
#include <CLI/CLI.hpp>
#include <string>
#include <vector>

namespace brdf::cli {

struct ListArgs {
  std::string api;                               // empty: every profile
  std::vector<std::string> variants{"shipped"};  // --variant: a comma list of spec::Variant names
  std::string precision;                         // "fp16": the constants that change in half instead of the term table
};

CLI::App* add_list_command(CLI::App& app, ListArgs& args);
int run_list(const ListArgs& args);

}  // namespace brdf::cli
