// cli/list_command.h — `brdfgen list`: every term with its family, signature, profiles and citation.
#pragma once
#include <CLI/CLI.hpp>
#include <string>

namespace brdf::cli {

struct ListArgs {
  std::string api;        // empty: every profile
  std::string precision;  // "fp16": the constants that change in half instead of the term table
};

CLI::App* add_list_command(CLI::App& app, ListArgs& args);
int run_list(const ListArgs& args);

}  // namespace brdf::cli
