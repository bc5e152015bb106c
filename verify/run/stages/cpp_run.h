// verify/run/stages/cpp_run.h — the C++ stage: the emitted C++ of the run's fresh terms, compiled once into
// one driver (as emitted, and in exact-op mode inside namespace exact_op), and each term run on it.
#pragma once
#include <memory>

#include "verify/backends/cpp_backend.h"
#include "verify/run/stages/term_state.h"

namespace brdf::verify {

class CompiledCpp {
 public:
  // Compiles the driver (throws CppBackendError); nothing when every term is reused.
  CompiledCpp(const RunPlan& plan, const VerifyOptions& options);

  // The term in slot |slot| on |n| samples of |inputs|: as emitted, and its exact-op emission.
  Streams run(size_t slot, const Streams& inputs, size_t n) { return backend_->run(slot, inputs, n); }
  Streams run_exact_op(size_t slot, const Streams& inputs, size_t n) { return backend_->run(fresh_ + slot, inputs, n); }

  // The C++ stage of one term: sets state.cpp, and state.cpp_exact_op in exact-op mode (both emissions on
  // one copy of the inputs where the exact-op form calls a software helper; else the same results).
  void run_term(TermState& state);

 private:
  std::unique_ptr<CppBackend> backend_;
  size_t fresh_ = 0;  // the exact-op functions follow the emitted ones
};

}  // namespace brdf::verify
