// verify/run/stages/term_report.h — the report stage of one term: its result's header (key, sample counts
// per input class) and how far legal rewriting moved its results (as shipped against pinned, same language,
// emitted SPIR-V, same device). The verdicts come from the judge stage (judge.h); the run's text, JSON and
// JUnit from verify/report/.
#pragma once
#include "verify/run/stages/term_state.h"

namespace brdf::verify {

TermResult start_term_result(const TermState& state);
void add_rewrite_distances(const TermState& state, TermResult& tr);

}  // namespace brdf::verify
