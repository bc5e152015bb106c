// verify/run/stages/plan.cpp — the plan stage (see plan.h).
#include "verify/run/stages/plan.h"

#include "emit/emit.h"
#include "spec/exact_ops.h"
#include "verify/run/input_generator.h"
#include "verify/run/precision_rules.h"
#include "verify/run/run_cache.h"

namespace brdf::verify {
namespace {

// Per-term input seed: a function of the run's seed and of what the inputs are drawn from (input_key),
// not of the term's position, so shards see the same inputs as a full run, and terms of the same
// parameters (D_GGX, D_Blinn, ...) the same inputs, which the pipeline then generates once.
uint64_t term_seed(uint64_t seed, const std::string& key) {
  uint64_t h = 1469598103934665603ull ^ seed;
  for (char c : key) h = (h ^ static_cast<unsigned char>(c)) * 1099511628211ull;
  return h;
}

PipelineTerm pipeline_term(const VerifyOptions& o, const spec::Term* term, uint32_t fn, bool exact_ops, bool gpu) {
  InputOptions io;
  io.random = o.samples;
  io.first = o.first_sample, io.extremes = o.extremes;
  io.seed = term_seed(o.seed, input_key(term->info));
  io.half = on_half_grid(o.precision);
  PipelineTerm t{&term->info, fn, io, nullptr, cpp_precision(o.precision) == spec::Precision::Fp16};
  if (gpu)
    t.programs = [term, &o, exact_ops] {
      return compile_gpu_programs(*term, o.profile, o.mutate_source, exact_ops, o.precision);
    };
  return t;
}

}  // namespace

std::vector<const spec::Term*> shard_terms(const VerifyOptions& o) {
  std::vector<const spec::Term*> terms;
  for (size_t i = 0; i < o.terms.size(); ++i)
    if (i % o.shard_count == o.shard_index) terms.push_back(o.terms[i]);
  return terms;
}

RunPlan make_plan(const VerifyOptions& o, const std::string& device, bool exact_ops, bool gpu) {
  RunPlan plan;
  plan.gpu = gpu;
  plan.exact_ops = exact_ops;
  plan.caching = o.cache && !o.mutate_source;
  const std::vector<const spec::Term*> terms = shard_terms(o);
  plan.traced = spec::trace_terms(terms);
  if (exact_ops) plan.exact = emit::prepare_terms(terms, exact_cpp_options(o.profile, o.precision));
  for (size_t k = 0; k < terms.size(); ++k) {
    PlannedTerm t;
    t.term = terms[k];
    t.fn = plan.traced.term_functions[k];
    if (exact_ops) {
      t.exact_fn = plan.exact.term_functions[k];
      t.calls_exact_helpers = spec::calls_exact_op_helpers(plan.exact.module, t.exact_fn);
    }
    if (plan.caching) t.cache_key = RunCache::key(*t.term, o, device);
    if (!plan.caching || !o.cache->contains(t.cache_key)) {
      t.slot = plan.fresh.size();
      plan.fresh.push_back(t.term);
      plan.fresh_functions.push_back(t.fn);
      if (exact_ops) plan.fresh_exact_functions.push_back(t.exact_fn);
      plan.pipeline_terms.push_back(pipeline_term(o, t.term, t.fn, exact_ops, gpu));
    }
    plan.terms.push_back(std::move(t));
  }
  return plan;
}

size_t next_fresh(const RunPlan& plan, size_t k) {
  size_t j = k + 1;
  while (j < plan.terms.size() && plan.terms[j].reused()) ++j;
  return j;
}

emit::EmitOptions exact_cpp_options(spec::Profile profile, spec::Precision precision) {
  emit::EmitOptions options{emit::Target::Cpp, profile, emit::Frame::Standalone, false};
  options.exact_ops = true;
  options.precision = precision;
  return options;
}

}  // namespace brdf::verify
