// verify/run/run_cache.h — the term results of earlier runs in this process, so a run of several profiles
// verifies once what they share: a term defined alike in ue4 and ue5 emits the same GLSL, HLSL and C++ in
// both, gets the same inputs (they are seeded by its key) and so gives the same result.
#pragma once
#include <map>
#include <string>

#include "spec/term.h"
#include "verify/run/conformance_run.h"

namespace brdf::verify {

class RunCache {
 public:
  // Everything a term's result depends on: its key, the seed, the sample count, the options that shape
  // the result, the device, and the code emitted for it in every language and form. The banner line
  // naming the profile is left out: a term defined alike in two profiles emits the same code otherwise.
  static std::string key(const spec::Term& term, const VerifyOptions& options, const std::string& device);

  bool contains(const std::string& key) const { return results_.count(key) != 0; }
  // The stored result as a run of |profile| reports it: its reproducer commands name |profile| (the
  // term is the same in both), reused_from names the profile that computed it, and no time was spent.
  TermResult reuse(const std::string& key, spec::Profile profile) const;
  void store(const std::string& key, spec::Profile profile, const TermResult& result) {
    results_.insert_or_assign(key, Entry{profile, result});
  }
  size_t size() const { return results_.size(); }

 private:
  struct Entry {
    spec::Profile profile;  // of the run that computed it
    TermResult result;
  };
  std::map<std::string, Entry> results_;
};

}  // namespace brdf::verify
