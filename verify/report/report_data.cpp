// verify/report/report_data.cpp — the measurements of one report (see report_data.h).
#include "verify/report/report_data.h"

#include <fmt/format.h>

#include <chrono>
#include <map>

#include "emit/emit.h"
#include "gen/ir/diagnostics.h"
#include "spec/registry.h"
#include "verify/backends/kernel_source.h"
#include "verify/device/shader_compiler.h"
#include "verify/run/conformance_run.h"
#include "verify/run/input_generator.h"
#include "verify/run/parallel.h"
#include "verify/run/precision_rules.h"
#include "verify/run/run_cache.h"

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

  // One timing program per profile, C++ precision and flag set (a compile takes seconds), holding only the terms
  // no earlier program timed: a term defined alike in two profiles is timed once.
  void measure_cpu() {
    if (!o.cpu_timing) return;
    const Clock::time_point t0 = Clock::now();
    std::map<std::pair<std::string, spec::Precision>, std::vector<CpuTime>> timed;  // by identity, C++ precision
    for (spec::Precision cp : {spec::Precision::Fp32, spec::Precision::Fp16})
      for (spec::Profile p : o.profiles) {
        // The rows of |p| whose C++ is of precision |cp| (relaxed's is the float C++: cpp_precision).
        std::vector<TermData*> rows;
        std::vector<const spec::Term*> terms;
        for (TermData& d : r.terms) {
          if (d.profile != p || cpp_precision(d.precision) != cp) continue;
          rows.push_back(&d);
          if (!timed.count({id_of(d.term, p), cp}) && std::find(terms.begin(), terms.end(), d.term) == terms.end())
            terms.push_back(d.term);
        }
        if (!terms.empty()) {
          const spec::TracedModule tm = spec::trace_terms(terms);
          const std::string cpp = emit::emit_terms(terms, emit_options(emit::Target::Cpp, p, cp));
          std::vector<TimedFunction> fns;
          for (size_t k = 0; k < terms.size(); ++k)
            fns.push_back({&tm.module.at(tm.term_functions[k]),
                           random_inputs(*terms[k], o.timing_elements, o.seed, cp).streams, cp});
          for (const std::vector<std::string>& flags : {std::vector<std::string>{"-O2"}, {"-O3", "-march=native"}}) {
            const std::vector<CpuTime> times = time_cpp_all(cpp, fns, o.timing_elements, flags, o.timing_runs);
            for (size_t k = 0; k < terms.size(); ++k) timed[{id_of(terms[k], p), cp}].push_back(times[k]);
          }
        }
        for (TermData* d : rows) d->cpu = timed.at({id_of(d->term, p), cp});
      }
    r.times.cpu += since(t0);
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
      job.sweep_s = since(t0);
    });
    for (const Job& job : jobs) r.times.model += job.model_s, r.times.sweep += job.sweep_s;
    for (size_t i = 0; i < r.terms.size(); ++i) {
      r.terms[i].model = jobs[row_job[i]].model;
      r.terms[i].findings = jobs[row_job[i]].findings;
    }
  }
};

}  // namespace

std::string describe(const ReportTimes& t) {
  return fmt::format(
      "conformance {:.1f} s, compile {:.1f} s, device timing {:.1f} s, C++ timing {:.1f} s, model {:.1f} s, "
      "sweep {:.1f} s",
      t.conformance, t.compile, t.device, t.cpu, t.model, t.sweep);
}

ReportData gather_report(const ReportOptions& o) {
  const Clock::time_point start = Clock::now();
  ReportData r;
  r.precisions = o.precisions;
  Gatherer g{o, r, {}, {}, {}};
  Clock::time_point t0 = Clock::now();
  for (spec::Precision p : o.precisions)
    for (size_t i = 0; i < o.profiles.size(); ++i) g.measure_errors(o.profiles[i], p, o.terms[i]);
  r.times.conformance = since(t0);
  VulkanContext context(o.device, false);
  r.device_is_cpu = context.device_info().name.find("llvmpipe") != std::string::npos;
  size_t at = 0;
  for (spec::Precision p : o.precisions)
    for (size_t i = 0; i < o.profiles.size(); ++i) {
      g.measure_costs(context, o.profiles[i], p, o.terms[i], r.terms.data() + at);
      at += o.terms[i].size();
    }
  g.measure_cpu();
  g.measure_model_and_sweep();
  r.times.total = since(start);
  return r;
}

}  // namespace brdf::verify
