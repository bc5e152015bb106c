// tests/support/cli_process.h — the CLI tests' way to run the brdfgen binary built beside them (its path is
// BRDFGEN_CLI_PATH, set by tests/CMakeLists.txt) and read what it said.
#pragma once
#include <string>
#include <vector>

#include "verify/backends/process.h"

namespace brdf::test {

// Runs `brdfgen |args|...`: its exit status and its stdout and stderr together.
inline verify::ProcessResult brdfgen(std::vector<std::string> args) {
  args.insert(args.begin(), BRDFGEN_CLI_PATH);
  return verify::run_process(args);
}

// Whether |s| contains |part|.
inline bool has(const std::string& s, const std::string& part) { return s.find(part) != std::string::npos; }

}  // namespace brdf::test
