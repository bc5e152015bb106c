// verify/run/stages/reproducer_lines.h — the reproducer lines of one term: the command that reruns it, a
// sample's inputs, and per result component every backend's output, the exact value and the allowed
// interval. Each line comes twice: with every backend (the JSON's) and with only the GPU variants whose
// bits differ from the C++ (the text's).
#pragma once
#include <string>

#include "gen/ir/float_evaluator.h"
#include "verify/run/stages/cpp_run.h"

namespace brdf::verify {

struct Line {
  std::string full, brief;
};

class ReproducerLines {
 public:
  ReproducerLines(TermState& state, CompiledCpp& cpp) : s_(state), cpp_(cpp) {}

  // Sample |i| of the batch, as |backend|'s; |cpp_column| is what the cpp column shows (the C++, or for
  // the C++ itself the IEEE value it is held to).
  Line sample(const std::string& backend, size_t i, const Streams& cpp_column) const;
  // Every checked backend, the C++, the exact value and the interval computed again at |inputs| (a shrunk
  // sample).
  Line shrunk(const std::string& backend, const std::vector<float>& inputs);
  // Exact-op mode: at |inputs|, both exact-op GPU results, the exact-op C++, the IR's evaluation of the
  // rewritten term in the run's precision (precision_rules.h, ieee_streams) and the exact value, each
  // computed again.
  std::string exact_op(const std::string& backend, const std::string& label, const std::vector<float>& inputs);

 private:
  std::string head(const std::string& backend, const std::string& label, const std::vector<float>& inputs) const;
  // |gpu_out| holds each checked variant's result components in turn.
  Line format(const std::string& backend, const std::string& label, const std::vector<float>& inputs,
              const std::vector<float>& gpu_out, const std::vector<float>& cpp_out, const std::vector<float>& exact_out,
              const std::vector<FloatInterval>& allowed) const;

  TermState& s_;
  CompiledCpp& cpp_;
};

}  // namespace brdf::verify
