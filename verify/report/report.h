// verify/report/report.h — a conformance run as a human table, as JSON (for machines; deterministic for a seed:
// no timings) and as JUnit XML (one testcase per term × backend, for CI servers).
#pragma once
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "verify/run/conformance_run.h"

namespace brdf::verify {

// One line per term by default: the verdict, the worst backend and its error over in-domain samples, and
// the extreme set's failing results; |details|: a row per backend. Then the reproducers (naming only the
// backends that disagree with the C++; the JSON names every backend).
std::string format_table(const RunResult& r, bool details = false);
std::string format_times(const RunResult& r);  // where the time went
nlohmann::json to_json(const RunResult& r);
std::string to_junit(const RunResult& r);

// Several runs (one per profile): one run renders as above; several as {"runs": [...]} and as one
// <testsuites> element holding each run's <testsuite>.
nlohmann::json to_json(const std::vector<RunResult>& runs);
std::string to_junit(const std::vector<RunResult>& runs);

}  // namespace brdf::verify
