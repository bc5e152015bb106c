// cli/exit_status.h — brdfgen's documented exit statuses (README "Exit status").
#pragma once
#include <string>

namespace brdf::cli {

enum ExitStatus : int {
  kOk = 0,           // everything asked for was done (and, for verify, passed)
  kCheckFailed = 1,  // verify: a check failed
  kBadInput = 2,     // bad usage or input: unknown option, term, target, profile or frame
  kEnvironment = 3,  // the environment: no Vulkan device, a shader that does not compile
  kOutputError = 4,  // an output file could not be written (nothing already there was changed)
};

// A user-facing failure: one line, and the status to exit with.
struct CliError {
  int status;
  std::string message;
};

}  // namespace brdf::cli
