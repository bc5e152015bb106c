// verify/report/report_data.cpp — the measurements of one report (see report_data.h).
#include "verify/report/report_data.h"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <map>
#include <memory>
#include <set>
#include <thread>

#include "emit/emit.h"
#include "gen/ir/diagnostics.h"
#include "spec/registry.h"
#include "verify/backends/kernel_source.h"
#include "verify/device/shader_compiler.h"
#include "verify/report/device_findings.h"
#include "verify/run/conformance_run.h"
#include "verify/run/input_generator.h"
#include "verify/run/parallel.h"
#include "verify/run/precision_rules.h"
#include "verify/run/run_cache.h"
#include "verify/stability/stable_variant.h"

namespace brdf::verify {
namespace {

using Clock = std::chrono::steady_clock;
double since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

constexpr const char* kNoShaderFloat16 = "no shaderFloat16 on the device";

emit::EmitOptions emit_options(emit::Target target, spec::Profile profile, spec::Precision precision) {
  emit::EmitOptions o{target, profile, emit::Frame::Standalone, false};
  o.sampled_as_inputs = true;  // the kernels take a sampled value from their buffers
  o.precision = precision;
  return o;
}

InputSet random_inputs(const spec::Term& t, size_t n, uint64_t seed, spec::Precision p) {
  InputOptions io;
  io.random = n;
  io.seed = seed;
  io.extremes = false;
  io.half = on_half_grid(p);
  return generate_inputs(t.info, io);
}

// What a term's mathematics is, whatever its profile: its emitted C++ without the banner's profile line (a term
// defined alike in ue4 and ue5 has one identity, as RunCache's key has it). Sweeps and model errors are shared by it.
std::string identity(const spec::Term& t, spec::Profile p) {
  VerifyOptions v;
  v.profile = p;
  return RunCache::key(t, v, "");
}

struct Gatherer {
  const ReportOptions& o;
  ReportData& r;
  RunCache cache;                                            // one conformance result per term shared by the profiles
  std::map<std::vector<uint32_t>, KernelTime> device_times;  // by optimized SPIR-V and inputs' precision
  std::map<std::pair<spec::Profile, const spec::Term*>, std::string> identities;

  const std::string& id_of(const spec::Term* t, spec::Profile p) {
    auto [it, fresh] = identities.try_emplace({p, t});
    if (fresh) it->second = identity(*t, p);
    return it->second;
  }

  void measure_errors(spec::Profile p, spec::Precision precision, const std::vector<const spec::Term*>& terms) {
    VerifyOptions v;
    v.profile = p;
    v.precision = precision;
    v.fp16_support = o.fp16_support;
    v.terms = terms;
    v.samples = o.samples;
    v.seed = o.seed;
    v.device = o.device;
    v.cache = &cache;
    const RunResult run = run_conformance(v);
    r.device = run.device;
    for (size_t k = 0; k < terms.size(); ++k) {
      internal_check(run.terms.at(k).key == terms[k]->info.key()) << "report: the run's terms are not in order";
      TermData d{p, terms[k], run.terms[k].key, precision, {}, {}, {}, {}, {}, {}, {}, {}};
      for (const BackendResult& b : run.terms[k].backends) {
        std::string skipped;
        if (b.skipped) skipped = run.gpu_skipped && b.backend != "cpp" ? kNoShaderFloat16 : "skipped by the run";
        d.backends.push_back({b.backend, b.to_exact[static_cast<size_t>(InputClass::InDomain)],
                              b.to_exact[static_cast<size_t>(InputClass::Extreme)], skipped});
      }
      d.findings = device_findings(terms[k]->info, run.terms[k], on_half_grid(precision));  // (the sweep's go first)
      r.terms.push_back(std::move(d));
    }
  }

  void measure_costs(VulkanContext& context, spec::Profile p, spec::Precision precision,
                     const std::vector<const spec::Term*>& terms, TermData* data) {
    Clock::time_point t0 = Clock::now();
    const std::string glsl = emit::emit_terms(terms, emit_options(emit::Target::Glsl, p, precision));
    const std::string hlsl = emit::emit_terms(terms, emit_options(emit::Target::Hlsl, p, precision));
    const spec::TracedModule tm = spec::trace_terms(terms);
    const bool runs = !needs_shader_float16(precision) || o.fp16_support.value_or(context.fp16_support()).runs_fp16();
    CompileOptions co;
    co.hlsl_16bit_types = precision == spec::Precision::Fp16;
    r.times.compile += since(t0);  // the emission and the trace
    for (size_t k = 0; k < terms.size(); ++k) {
      t0 = Clock::now();
      const ir::Function& f = tm.module.at(tm.term_functions[k]);
      const std::vector<uint32_t> g =
          optimize_spirv(compile_to_spirv(glsl_kernel(glsl, f, precision), ShaderLanguage::Glsl, f.name, co));
      const std::vector<uint32_t> h =
          optimize_spirv(compile_to_spirv(hlsl_kernel(hlsl, f, precision), ShaderLanguage::Hlsl, f.name, co));
      data[k].glsl_cost = spirv_cost(g);
      data[k].hlsl_cost = spirv_cost(h);
      r.times.compile += since(t0);
      if (!runs) {
        data[k].device_skipped = kNoShaderFloat16;
        continue;
      }
      // The same program over the same inputs (a term shared by the profiles) is timed once. The inputs are a
      // function of the term's key, the seed and the grid: the key goes in beside the program.
      t0 = Clock::now();
      std::vector<uint32_t> id = g;
      for (char c : terms[k]->info.key() + (on_half_grid(precision) ? "/half" : "")) id.push_back(uint8_t(c));
      auto [it, fresh] = device_times.try_emplace(id);
      if (fresh) {
        const KernelShape shape = kernel_shape(f);
        ComputeKernel kernel(context, g, shape.inputs, shape.outputs);
        const InputSet in = random_inputs(*terms[k], o.timing_elements, o.seed, precision);
        const KernelInputs inputs(context, in.streams, in.n, kernel.chunk_elements());
        it->second = time_kernel(kernel, inputs, o.timing_runs);
      }
      data[k].device_time = it->second;
      r.times.device += since(t0);
    }
  }

  // One timing program per C++ precision and flag set (a compile takes seconds) with every profile's header in it,
  // each term once: a term defined alike in two profiles is timed once. Planned first, compiled on a thread of its
  // own while the conformance runs (plan_cpu, compile_cpu), run after it (run_cpu), when nothing else of the
  // report's runs beside the timing.
  struct CpuProgram {
    spec::Precision precision;                                       // of the C++: fp32 or fp16
    std::vector<std::pair<spec::Profile, const spec::Term*>> terms;  // in the order of |functions|
    std::shared_ptr<std::vector<spec::TracedModule>> modules;        // one per header
    std::vector<std::string> headers;
    std::vector<TimedFunction> functions;  // without inputs
    size_t n = 0;
    std::vector<std::string> flags;
    std::unique_ptr<TimingProgram> program;
  };
  std::vector<CpuProgram> cpu_programs;

  void plan_cpu() {
    if (!o.cpu_timing) return;
    std::set<std::pair<std::string, spec::Precision>> planned;  // by identity and C++ precision
    for (spec::Precision cp : {spec::Precision::Fp32, spec::Precision::Fp16}) {
      if (std::none_of(o.precisions.begin(), o.precisions.end(),
                       [&](spec::Precision p) { return cpp_precision(p) == cp; }))
        continue;
      CpuProgram c{cp, {}, std::make_shared<std::vector<spec::TracedModule>>(), {}, {}, 0, {}, nullptr};
      c.modules->reserve(o.profiles.size());
      for (size_t i = 0; i < o.profiles.size(); ++i) {
        std::vector<const spec::Term*> terms;
        for (const spec::Term* t : o.terms[i])
          if (planned.insert({id_of(t, o.profiles[i]), cp}).second) terms.push_back(t);
        if (terms.empty()) continue;
        c.modules->push_back(spec::trace_terms(terms));
        const spec::TracedModule& tm = c.modules->back();
        for (size_t k = 0; k < terms.size(); ++k) {
          c.terms.push_back({o.profiles[i], terms[k]});
          c.functions.push_back({&tm.module.at(tm.term_functions[k]), {}, cp, c.headers.size()});
        }
        c.headers.push_back(emit::emit_terms(terms, emit_options(emit::Target::Cpp, o.profiles[i], cp)));
      }
      c.n = cp == spec::Precision::Fp16 ? std::min(o.half_cpu_elements, o.timing_elements) : o.timing_elements;
      for (const std::vector<std::string>& flags : {std::vector<std::string>{"-O2"}, {"-O3", "-march=native"}}) {
        cpu_programs.push_back({c.precision, c.terms, c.modules, c.headers, c.functions, c.n, flags, nullptr});
      }
    }
  }

  void compile_cpu() {
    for (CpuProgram& c : cpu_programs) {
      c.program = std::make_unique<TimingProgram>(c.headers, c.functions, c.flags);
      r.times.cpu_compile += c.program->compile_seconds();
    }
  }

  void run_cpu() {
    if (!o.cpu_timing) return;
    const Clock::time_point t0 = Clock::now();
    std::map<std::pair<std::string, spec::Precision>, std::vector<CpuTime>> timed;  // by identity, C++ precision
    for (const CpuProgram& c : cpu_programs) {
      std::vector<std::vector<std::vector<float>>> inputs;
      for (const auto& [p, t] : c.terms) inputs.push_back(random_inputs(*t, c.n, o.seed, c.precision).streams);
      const std::vector<CpuTime> times = c.program->run(inputs, c.n, o.timing_runs);
      for (size_t k = 0; k < c.terms.size(); ++k)
        timed[{id_of(c.terms[k].second, c.terms[k].first), c.precision}].push_back(times[k]);
    }
    for (TermData& d : r.terms) d.cpu = timed.at({id_of(d.term, d.profile), cpp_precision(d.precision)});
    cpu_programs.clear();  // (their directories go)
    r.times.cpu = since(t0);
  }

  // Model error and sweep per distinct (mathematics, precision): relaxed takes fp16's (both are evaluated as
  // fp16), a term shared by the profiles is done once. The jobs run on every worker thread.
  void measure_model_and_sweep() {
    struct Job {
      const spec::Term* term;
      spec::Precision precision;  // fp32 or fp16
      std::optional<ModelError> model;
      std::vector<Finding> findings;
      double model_s = 0, sweep_s = 0;
    };
    std::vector<Job> jobs;
    std::map<std::pair<std::string, spec::Precision>, size_t> job_of;
    std::vector<size_t> row_job;
    for (const TermData& d : r.terms) {
      const spec::Precision p = d.precision == spec::Precision::Fp32 ? d.precision : spec::Precision::Fp16;
      auto [it, fresh] = job_of.try_emplace({id_of(d.term, d.profile), p}, jobs.size());
      if (fresh) jobs.push_back({d.term, p, {}, {}, 0, 0});
      row_job.push_back(it->second);
    }
    parallel_jobs(jobs.size(), [&](size_t j) {
      Job& job = jobs[j];
      Clock::time_point t0 = Clock::now();
      job.model = model_error(*job.term, o.model_samples, o.seed, job.precision);
      job.model_s = since(t0);
      t0 = Clock::now();
      SweepOptions so;
      so.precision = job.precision;
      job.findings = sweep_term(*job.term, so);
      if (const spec::Term* v = spec::variant_of(*job.term, spec::Variant::Stable))
        name_stable_variant(job.findings, *v, so);
      job.sweep_s = since(t0);
    });
    for (const Job& job : jobs) r.times.model += job.model_s, r.times.sweep += job.sweep_s;
    for (size_t i = 0; i < r.terms.size(); ++i) {
      r.terms[i].model = jobs[row_job[i]].model;
      std::vector<Finding>& f = r.terms[i].findings;  // the run's device findings until now
      f.insert(f.begin(), jobs[row_job[i]].findings.begin(), jobs[row_job[i]].findings.end());
    }
  }
};

}  // namespace

std::string describe(const ReportTimes& t) {
  return fmt::format(
      "conformance {:.1f} s, compile {:.1f} s, device timing {:.1f} s, C++ compile {:.1f} s, C++ timing {:.1f} s, "
      "model {:.1f} s, sweep {:.1f} s",
      t.conformance, t.compile, t.device, t.cpu_compile, t.cpu, t.model, t.sweep);
}

ReportData gather_report(const ReportOptions& o) {
  const Clock::time_point start = Clock::now();
  ReportData r;
  r.precisions = o.precisions;
  Gatherer g{o, r, {}, {}, {}, {}};
  // The C++ timing programs compile on a thread of their own during the conformance runs (the compiler is a
  // process of its own; nothing is timed meanwhile).
  g.plan_cpu();
  std::exception_ptr compile_error;
  std::thread compiler([&] {
    try {
      g.compile_cpu();
    } catch (...) {
      compile_error = std::current_exception();
    }
  });
  Clock::time_point t0 = Clock::now();
  try {
    for (spec::Precision p : o.precisions)
      for (size_t i = 0; i < o.profiles.size(); ++i) g.measure_errors(o.profiles[i], p, o.terms[i]);
  } catch (...) {
    compiler.join();
    throw;
  }
  r.times.conformance = since(t0);
  compiler.join();
  if (compile_error) std::rethrow_exception(compile_error);
  g.run_cpu();
  VulkanContext context(o.device, false);
  r.device_is_cpu = context.device_info().name.find("llvmpipe") != std::string::npos;
  size_t at = 0;
  for (spec::Precision p : o.precisions)
    for (size_t i = 0; i < o.profiles.size(); ++i) {
      g.measure_costs(context, o.profiles[i], p, o.terms[i], r.terms.data() + at);
      at += o.terms[i].size();
    }
  g.measure_model_and_sweep();
  r.times.total = since(start);
  return r;
}

}  // namespace brdf::verify
