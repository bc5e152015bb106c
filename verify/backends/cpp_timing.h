// verify/backends/cpp_timing.h — the emitted C++'s time per evaluation on this CPU, for the report's run-time
// axis (issue 13 item 2): a small program includes the header, reads the input streams from a file, and
// times a batch loop over them (steady_clock, several runs, median), built at the flags asked for: -O2 (as
// the C++ backend builds) and -O3 -march=native (what an engine's release build of a CPU path may use).
// -ffp-contract=off always: the results are the ones brdfgen verifies.
#pragma once
#include <filesystem>
#include <string>
#include <vector>

#include "gen/ir/module.h"
#include "spec/term.h"

namespace brdf::verify {

struct CpuTime {
  double median_ns = 0, min_ns = 0, max_ns = 0;  // per evaluation
  int runs = 0;
  std::string flags;           // "-O2", "-O3 -march=native"
  double compile_seconds = 0;  // wall time of the timing program's compile (one for all its functions)
};

// Times |f| (a function of |header_text|'s, called by name through brdf::) over |n| elements of |inputs|
// (one stream per parameter component). Throws CppBackendError (cpp_backend.h) when the program does not
// compile or run.
CpuTime time_cpp(const std::string& header_text, const ir::Function& f, const std::vector<std::vector<float>>& inputs,
                 size_t n, const std::vector<std::string>& flags, int runs = 7);

// Several functions of one header in one program (one compile): |inputs[k]| holds |n| elements of each
// stream of |functions[k]|. One CpuTime per function, in order. A function of an fp16 header is called by its
// fp16 name, each input converted to brdf::half and the result back to float inside the timed loop (as a
// caller with float data does). brdf::half is a software type (every operation rounds through float): its
// time is that of the software half, not of a CPU's fp16 arithmetic.
struct TimedFunction {
  const ir::Function* function = nullptr;
  std::vector<std::vector<float>> inputs;
  spec::Precision precision = spec::Precision::Fp32;  // of the header's emission: fp32 or fp16
  size_t header = 0;  // TimingProgram: which of its headers the function is in (time_cpp_all's one: 0)
};
std::vector<CpuTime> time_cpp_all(const std::string& header_text, const std::vector<TimedFunction>& functions, size_t n,
                                  const std::vector<std::string>& flags, int runs = 7);

// time_cpp_all in two steps, so that a caller can compile while it does other work and run when the machine is
// quiet: the constructor writes and compiles the program (|functions|' inputs are not needed yet) and throws
// CppBackendError when it does not compile; run() times it over |inputs[k]| (the streams of function k, at least
// |n| elements each). Several |headers| (emissions of different profiles, of one precision) share one program
// and so one compile: header k > 0 is included inside a namespace of its own (TimedFunction::header says
// whose a function is). The program lives in a temporary directory, removed with the object.
class TimingProgram {
 public:
  TimingProgram(const std::vector<std::string>& headers, const std::vector<TimedFunction>& functions,
                const std::vector<std::string>& flags);
  ~TimingProgram();
  TimingProgram(const TimingProgram&) = delete;
  TimingProgram& operator=(const TimingProgram&) = delete;

  std::vector<CpuTime> run(const std::vector<std::vector<std::vector<float>>>& inputs, size_t n, int runs) const;
  double compile_seconds() const { return compile_seconds_; }

 private:
  void remove();
  std::filesystem::path dir_;
  std::string names_, flags_;
  std::vector<size_t> streams_;  // per function
  double compile_seconds_ = 0;
};

}  // namespace brdf::verify
