// verify/run/run_cache.cpp — the key of a term's result, and a stored result retargeted to another profile.
#include "verify/run/run_cache.h"

#include <fmt/format.h>

#include "emit/emit.h"
#include "verify/run/precision_rules.h"

namespace brdf::verify {

std::string RunCache::key(const spec::Term& term, const VerifyOptions& o, const std::string& device) {
  // (The exact-op emission is a function of the IR, which the code below already fixes.)
  std::string key = fmt::format(
      "{}\nseed {} samples {} max_failures {} shrink {} validation {} exact_ops {} device {} precision {}\n",
      term.info.key(), o.seed, o.samples, o.max_failures, o.shrink, o.validation, o.exact_ops, device,
      spec::to_string(o.precision));
  for (const DeviceDeviation& d : o.deviations) key += fmt::format("deviation {}: {}\n", describe(d), d.note);
  const std::string banner = fmt::format("api profile {}", spec::to_string(o.profile));
  auto add = [&](emit::Target target, bool precise) {
    emit::EmitOptions eo{target, o.profile, emit::Frame::Standalone, precise};
    eo.sampled_as_inputs = true;  // the code the kernels run (compile_gpu_programs)
    eo.precision = target == emit::Target::Cpp ? cpp_precision(o.precision) : o.precision;
    std::string code = emit::emit_terms({&term}, eo);
    if (const size_t at = code.find(banner); at != std::string::npos) code.erase(at, banner.size());
    key += code;
  };
  for (emit::Target target : {emit::Target::Glsl, emit::Target::Hlsl})
    for (bool precise : {false, true}) add(target, precise);
  add(emit::Target::Cpp, false);
  return key;
}

TermResult RunCache::reuse(const std::string& key, spec::Profile profile) const {
  const Entry& e = results_.at(key);
  TermResult tr = e.result;
  const std::string a = fmt::format("brdfgen verify --api {} ", spec::to_string(e.profile)),
                    b = fmt::format("brdfgen verify --api {} ", spec::to_string(profile));
  auto fix = [&](std::string& line) {
    for (size_t at = 0; (at = line.find(a, at)) != std::string::npos; at += b.size()) line.replace(at, a.size(), b);
  };
  for (BackendResult& backend : tr.backends) {
    for (std::string& line : backend.reproducers) fix(line);
    for (std::string& line : backend.brief_reproducers) fix(line);
    for (std::string& line : backend.worst_to_exact) fix(line);
    fix(backend.brief_worst_to_exact);
    for (Waiver& w : backend.waivers) fix(w.reproducer);
    for (std::string& line : backend.outside_domain_reproducers) fix(line);
  }
  tr.reused_from = std::string(spec::to_string(e.profile));
  tr.seconds = tr.setup_seconds = 0;
  return tr;
}

}  // namespace brdf::verify
