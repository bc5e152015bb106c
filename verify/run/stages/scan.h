// verify/run/stages/scan.h — the scan stage: every backend's batch of one term held to its check and
// measured against the C++ and the exact value, all batches at once on every core.
#pragma once
#include "verify/run/stages/term_state.h"

namespace brdf::verify {

struct TermScans {
  ScanReference ref;                 // what every GPU result of the interval and budget checks is held to
  ScanReference own_ref;             // the same with the C++ replaced by its operations' IEEE values: the C++'s
  ScanReference exact_ref;           // the same with the exact-op C++: the exact-op GPU results'
  std::vector<ScanResult> variants;  // per variant; empty for one not run
  ScanResult cpp;                    // the C++ (the ieee check), with its statistics
  // The exact-op C++'s distances to the exact value where it calls a software helper: not measured (a
  // pass over every sample per term; exact-op mode is about the bits, not the error), so empty.
  ScanResult cpp_exact_op;
  std::vector<char> like_exact_cpp;  // per exact-op variant: its batch is the exact-op C++'s bit for bit
  bool exact_helpers = false;        // (the term's exact-op form calls a software helper)
  // The exact-op C++'s statistics: its own where it calls a helper, else the C++'s (the same computation).
  const ScanResult& exact_op_cpp() const { return exact_helpers ? cpp_exact_op : cpp; }
};

// Derives state's bounds (derive_bounds) and scans. The checks of a variant with an earlier one's results
// under the same check are that variant's: they are a function of the results alone. The statistics are
// one pass per distinct batch whatever its checks, and none for a batch equal to the C++ bit for bit: its
// distances to the exact value are the C++'s, and to the C++ all 0. Exact-op batches are held to the
// exact-op C++ and measured against it; one equal to it bit for bit has no failing sample.
TermScans scan_term(TermState& state);

}  // namespace brdf::verify
