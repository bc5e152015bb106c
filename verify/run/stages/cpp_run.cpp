// verify/run/stages/cpp_run.cpp — the C++ stage (see cpp_run.h).
#include "verify/run/stages/cpp_run.h"

#include "emit/emit.h"
#include "verify/run/precision_rules.h"

namespace brdf::verify {

CompiledCpp::CompiledCpp(const RunPlan& plan, const VerifyOptions& o) : fresh_(plan.fresh.size()) {
  if (plan.fresh.empty()) return;
  emit::EmitOptions emitted{emit::Target::Cpp, o.profile, emit::Frame::Standalone, false};
  emitted.precision = cpp_precision(o.precision);
  std::vector<CppUnit> units{
      {emit::emit_terms(plan.fresh, emitted), &plan.traced.module, plan.fresh_functions, "", emitted.precision}};
  if (plan.exact_ops) {
    const emit::EmitOptions exact = exact_cpp_options(o.profile, o.precision);
    units.push_back({emit::emit_terms(plan.fresh, exact), &plan.exact.module, plan.fresh_exact_functions, "exact_op",
                     exact.precision});
  }
  CppBackendOptions cpp_options;
  cpp_options.work_dir = o.cpp_work_dir;
#if defined(__x86_64__) || defined(__i386__)
  // brdf::half's conversions in F16C's instructions where this CPU has them (the emitted header's portable
  // code gives the same bits: tests/gen/half_test.cpp); several times faster for the fp16 exact-op C++.
  if (emitted.precision == spec::Precision::Fp16 && __builtin_cpu_supports("f16c"))
    cpp_options.flags.push_back("-mf16c");
#endif
  backend_ = std::make_unique<CppBackend>(std::move(units), cpp_options);
}

void CompiledCpp::run_term(TermState& s) {
  const size_t slot = s.planned.slot;
  if (s.plan.exact_ops && s.planned.calls_exact_helpers) {
    auto both = backend_->run_many({slot, fresh_ + slot}, s.inputs.streams, s.n());
    s.cpp = std::move(both[0]), s.cpp_exact_op = std::move(both[1]);
    return;
  }
  s.cpp = run(slot, s.inputs.streams, s.n());
  if (s.plan.exact_ops) s.cpp_exact_op = s.cpp;
}

}  // namespace brdf::verify
