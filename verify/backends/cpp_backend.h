// verify/backends/cpp_backend.h — the C++ backend: the emitted C++ header compiled by a real C++ compiler into a
// driver program (-O2 -ffp-contract=off, warnings as errors) and fed the same structure-of-arrays inputs
// as the GPU kernels. Not an interpreter of the IR.
#pragma once
#include <filesystem>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "gen/ir/module.h"
#include "spec/term.h"
#include "verify/backends/process.h"

namespace brdf::verify {

class CppBackendError : public std::runtime_error {
  using std::runtime_error::runtime_error;
};

struct CppBackendOptions {
  std::string compiler;  // empty: $BRDFGEN_CXX, else the compiler brdfgen was built with, else c++
  std::vector<std::string> flags{"-std=c++17", "-O2", "-ffp-contract=off", "-Wall", "-Wextra", "-Werror"};
  // Empty: a fresh directory under the system temp dir, removed with the backend. Given: kept, and a driver
  // built there from the same sources with the same command is used again instead of compiled (the chunks
  // of a streamed run share one).
  std::filesystem::path work_dir;
};

// One emitted header and the functions of it the driver calls. A header after the first is included
// inside namespace |wrap| (its own brdf:: types and functions, so that two emissions of the same terms,
// as emitted and in exact-op mode, compile into one driver and one process).
struct CppUnit {
  std::string header_text;
  const ir::Module* module = nullptr;
  std::vector<uint32_t> functions;
  std::string wrap;  // empty for the first unit
  // The header's precision (emit --precision): fp16 functions take and return brdf::half, so the driver
  // rounds each input to half (brdf::half(x)) and widens each result to float.
  spec::Precision precision = spec::Precision::Fp32;
};

class CppBackend {
 public:
  // Compiles a driver that calls every function of |functions| (from |module|) through |header_text|.
  // Throws CppBackendError with the compiler's first error line when it does not compile.
  CppBackend(const std::string& header_text, const ir::Module& module, const std::vector<uint32_t>& functions,
             CppBackendOptions options = {});
  // The same over several headers: run()'s index k counts the units' functions in order.
  explicit CppBackend(std::vector<CppUnit> units, CppBackendOptions options = {});
  ~CppBackend();
  CppBackend(const CppBackend&) = delete;
  CppBackend& operator=(const CppBackend&) = delete;

  // Evaluates functions[k] on |n| elements of |inputs| (one stream per parameter component) and returns
  // one stream per result component. The driver process starts at the first call and stays up; inputs
  // and outputs go through memory shared with it.
  std::vector<std::vector<float>> run(size_t k, const std::vector<std::vector<float>>& inputs, size_t n);
  // Several functions of one signature on the same inputs, copied to the driver once: one result per
  // entry of |ks|.
  std::vector<std::vector<std::vector<float>>> run_many(const std::vector<size_t>& ks,
                                                        const std::vector<std::vector<float>>& inputs, size_t n);

  double compile_seconds() const { return compile_seconds_; }

 private:
  void build(const std::vector<CppUnit>& units, const CppBackendOptions& options);
  std::filesystem::path dir_;
  bool own_dir_ = false;
  std::filesystem::path exe_;
  std::vector<std::pair<uint32_t, uint32_t>> shapes_;  // inputs, outputs per function
  double compile_seconds_ = 0;
  std::unique_ptr<ChildProcess> driver_;
  int shm_ = -1;  // memfd shared with the driver
  void* map_ = nullptr;
  size_t capacity_ = 0;  // bytes of shm_, all mapped at map_
};

// The compiler CppBackend uses by default.
std::string default_cxx_compiler();

}  // namespace brdf::verify
