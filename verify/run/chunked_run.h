// verify/run/chunked_run.h — a conformance run of any sample count in bounded memory: the random samples
// are streamed in chunks of VerifyOptions::chunk_samples (each chunk a run of its own over the same terms,
// the extreme set in the last one), and the results are merged: counts added, histograms merged (so the
// percentiles are those of the whole set), maxima kept, the first failing samples' reproducers and the
// worst samples kept. Sample i of the whole set is sample i of an unchunked run, so a chunked run reports
// what one run over every sample would: the same JSON.
#pragma once
#include "verify/run/conformance_run.h"

namespace brdf::verify {

// Adds |chunk|, a later chunk of the same terms, to |total|; |first_sample| is the chunk's first random
// sample in the whole set. Summaries are left stale until finish_merge().
void merge_chunk(RunResult& total, RunResult chunk, uint64_t first_sample, size_t max_failures);
// Recomputes the summaries of |total| from its merged histograms.
void finish_merge(RunResult& total);

}  // namespace brdf::verify
