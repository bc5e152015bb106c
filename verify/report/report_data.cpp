// verify/report/report_data.cpp — the measurements of one report (see report_data.h).
#include "verify/report/report_data.h"

#include "emit/emit.h"
#include "gen/ir/diagnostics.h"
#include "spec/registry.h"
#include "verify/backends/kernel_source.h"
#include "verify/device/shader_compiler.h"
#include "verify/run/conformance_run.h"
#include "verify/run/input_generator.h"
#include "verify/stability/stable_variant.h"

namespace brdf::verify {
namespace {

emit::EmitOptions emit_options(emit::Target target, spec::Profile profile) {
  emit::EmitOptions o{target, profile, emit::Frame::Standalone, false};
  o.sampled_as_inputs = true;  // the kernels take a sampled value from their buffers
  return o;
}

InputSet random_inputs(const spec::Term& t, size_t n, uint64_t seed) {
  InputOptions io;
  io.random = n;
  io.seed = seed;
  io.extremes = false;
  return generate_inputs(t.info, io);
}

void measure_errors(const ReportOptions& o, spec::Profile p, const std::vector<const spec::Term*>& terms,
                    std::vector<TermData>& out, std::string& device) {
  VerifyOptions v;
  v.profile = p;
  v.terms = terms;
  v.samples = o.samples;
  v.seed = o.seed;
  v.device = o.device;
  const RunResult r = run_conformance(v);
  device = r.device;
  for (size_t k = 0; k < terms.size(); ++k) {
    internal_check(r.terms.at(k).key == terms[k]->info.key()) << "report: the run's terms are not in order";
    TermData d{p, terms[k], r.terms[k].key, {}, {}, {}, {}, {}, {}, {}};
    for (const BackendResult& b : r.terms[k].backends)
      if (!b.skipped)
        d.backends.push_back({b.backend, b.to_exact[static_cast<size_t>(InputClass::InDomain)],
                              b.to_exact[static_cast<size_t>(InputClass::Extreme)]});
    out.push_back(std::move(d));
  }
}

void measure_costs(const ReportOptions& o, VulkanContext& context, spec::Profile p,
                   const std::vector<const spec::Term*>& terms, TermData* data) {
  const std::string glsl = emit::emit_terms(terms, emit_options(emit::Target::Glsl, p));
  const std::string hlsl = emit::emit_terms(terms, emit_options(emit::Target::Hlsl, p));
  const spec::TracedModule tm = spec::trace_terms(terms);
  for (size_t k = 0; k < terms.size(); ++k) {
    const ir::Function& f = tm.module.at(tm.term_functions[k]);
    const std::vector<uint32_t> g =
        optimize_spirv(compile_to_spirv(glsl_kernel(glsl, f), ShaderLanguage::Glsl, f.name));
    const std::vector<uint32_t> h =
        optimize_spirv(compile_to_spirv(hlsl_kernel(hlsl, f), ShaderLanguage::Hlsl, f.name));
    data[k].glsl_cost = spirv_cost(g);
    data[k].hlsl_cost = spirv_cost(h);
    const KernelShape shape = kernel_shape(f);
    ComputeKernel kernel(context, g, shape.inputs, shape.outputs);
    const InputSet in = random_inputs(*terms[k], o.timing_elements, o.seed);
    const KernelInputs inputs(context, in.streams, in.n, kernel.chunk_elements());
    data[k].device_time = time_kernel(kernel, inputs, o.timing_runs);
  }
  if (!o.cpu_timing) return;
  const std::string cpp = emit::emit_terms(terms, emit_options(emit::Target::Cpp, p));
  std::vector<TimedFunction> fns;
  for (size_t k = 0; k < terms.size(); ++k)
    fns.push_back({&tm.module.at(tm.term_functions[k]), random_inputs(*terms[k], o.timing_elements, o.seed).streams});
  for (const std::vector<std::string>& flags : {std::vector<std::string>{"-O2"}, {"-O3", "-march=native"}}) {
    const std::vector<CpuTime> times = time_cpp_all(cpp, fns, o.timing_elements, flags, o.timing_runs);
    for (size_t k = 0; k < terms.size(); ++k) data[k].cpu.push_back(times[k]);
  }
}

}  // namespace

ReportData gather_report(const ReportOptions& o) {
  ReportData r;
  for (size_t i = 0; i < o.profiles.size(); ++i) measure_errors(o, o.profiles[i], o.terms[i], r.terms, r.device);
  VulkanContext context(o.device, false);
  r.device_is_cpu = context.device_info().name.find("llvmpipe") != std::string::npos;
  size_t at = 0;
  for (size_t i = 0; i < o.profiles.size(); ++i) {
    measure_costs(o, context, o.profiles[i], o.terms[i], r.terms.data() + at);
    at += o.terms[i].size();
  }
  for (TermData& d : r.terms) {
    d.model = model_error(*d.term, o.model_samples, o.seed);
    d.findings = sweep_term(*d.term);
    if (const spec::Term* v = spec::variant_of(*d.term, spec::Variant::Stable)) name_stable_variant(d.findings, *v);
  }
  return r;
}

}  // namespace brdf::verify
