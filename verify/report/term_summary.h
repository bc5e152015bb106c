// verify/report/term_summary.h — a term's stability findings (verify/stability/sweep.h) as a short paragraph
// for people (issue 13 item 4): where it breaks (which parameters at which end of their domains), how badly
// (the value, the exact value, ULPs and bits), why (ill-conditioned: the exact function is that sensitive;
// unstable: the error is far above what its condition number explains), and what to use instead (the
// finding's stable variant, or that the spec has none). The HTML and Markdown reports show one per term.
#pragma once
#include <string>
#include <vector>

#include "verify/stability/sweep.h"

namespace brdf::verify {

// Where a region lies, in words: "NoH at its high end with Roughness at its low end", "DiffuseColor with a
// component at its low end", or "no parameter at an end of its domain".
std::string region_phrase(const Finding& f);

// The paragraph for one term's findings (all of one term, most severe first, as sweep_term gives them); the
// out-of-domain regions are left out (a renderer does not pass such inputs). At most |detailed| regions are
// described, the rest counted. Empty when no region is in domain.
std::string term_summary(const std::vector<Finding>& findings, size_t detailed = 2);

}  // namespace brdf::verify
