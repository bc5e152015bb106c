// cli/main.cpp — the brdfgen command line: subcommand dispatch, one-line errors, exit statuses.
#include <fmt/format.h>
#include <CLI/CLI.hpp>
#include <exception>

#include "cli/emit_command.h"
#include "cli/exit_status.h"
#include "cli/list_command.h"
#include "cli/report_command.h"
#include "cli/verify_command.h"
#include "gen/version.h"

int main(int argc, char** argv) {
  using namespace brdf::cli;
  CLI::App app{"brdfgen: BRDF shading terms written once, emitted as HLSL / GLSL / C++ and verified"};
  app.set_version_flag("--version", "brdfgen " BRDFGEN_VERSION);
  app.require_subcommand(1);
  app.footer(
      "Exit status: 0 success; 1 a check failed; 2 bad usage or input; 3 environment (no Vulkan device,\n"
      "compile failure); 4 an output file could not be written.");
  EmitArgs emit_args;
  ListArgs list_args;
  CLI::App* emit_cmd = add_emit_command(app, emit_args);
  CLI::App* list_cmd = add_list_command(app, list_args);
  VerifyArgs verify_args;
  CLI::App* verify_cmd = add_verify_command(app, verify_args);
  ReportArgs report_args;
  CLI::App* report_cmd = add_report_command(app, report_args);
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    fmt::print(stderr, "brdfgen: error: {} (see brdfgen --help)\n", e.what());
    return kBadInput;
  }
  try {
    if (*emit_cmd) return run_emit(emit_args);
    if (*list_cmd) return run_list(list_args);
    if (*verify_cmd) return run_verify(verify_args);
    if (*report_cmd) return run_report(report_args);
  } catch (const CliError& e) {
    fmt::print(stderr, "brdfgen: error: {}\n", e.message);
    return e.status;
  } catch (const std::exception& e) {
    fmt::print(stderr, "brdfgen: internal error: {}\n", e.what());
    return 70;
  }
  return kOk;
}
