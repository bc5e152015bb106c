// verify/run_cache.h — the term results of earlier runs in this process, so a run of several profiles
// verifies once what they share: a term defined alike in ue4 and ue5 emits the same GLSL, HLSL and C++ in
// both, gets the same inputs (they are seeded by its key) and so gives the same result.
#pragma once
#include <map>
#include <string>

#include "spec/term.h"
#include "verify/conformance_run.h"

namespace brdf::verify {

class RunCache {
 public:
  // |key| names everything the result depends on (see conformance_run.cpp): the term's emitted code, the
  // seed, the sample count, the device and the options that shape the result.
  const TermResult* find(const std::string& key) const {
    auto it = results_.find(key);
    return it == results_.end() ? nullptr : &it->second.result;
  }
  spec::Profile profile_of(const std::string& key) const { return results_.at(key).profile; }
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
