// verify/process.h — runs a child process and captures what it prints (for the C++ compiler and the
// compiled C++ backend).
#pragma once
#include <string>
#include <vector>

namespace brdf::verify {

struct ProcessResult {
  int status = -1;     // exit status; 128 + signal when killed by a signal; -1 when it could not start
  std::string output;  // stdout and stderr together
};

ProcessResult run_process(const std::vector<std::string>& argv);

}  // namespace brdf::verify
