// tests/test_main.cpp — the doctest runner for every brdfgen unit and integration test. ctest runs each
// test case by name (--test-case=NAME, tests/CMakeLists.txt's doctest_discover_tests): a filter that
// matches no test case (a name CMake split at a ';') would run nothing and pass, so it fails here.
#define DOCTEST_CONFIG_IMPLEMENT
#include <doctest/doctest.h>

#include <cstdio>
#include <string_view>

namespace {

unsigned g_passing_filters = 0;

// Records how many test cases passed the filters; reports nothing.
struct FilterCount : doctest::IReporter {
  explicit FilterCount(const doctest::ContextOptions&) {}
  void report_query(const doctest::QueryData&) override {}
  void test_run_start() override {}
  void test_run_end(const doctest::TestRunStats& s) override { g_passing_filters = s.numTestCasesPassingFilters; }
  void test_case_start(const doctest::TestCaseData&) override {}
  void test_case_reenter(const doctest::TestCaseData&) override {}
  void test_case_end(const doctest::CurrentTestCaseStats&) override {}
  void test_case_exception(const doctest::TestCaseException&) override {}
  void subcase_start(const doctest::SubcaseSignature&) override {}
  void subcase_end() override {}
  void log_assert(const doctest::AssertData&) override {}
  void log_message(const doctest::MessageData&) override {}
  void test_case_skipped(const doctest::TestCaseData&) override {}
};
REGISTER_LISTENER("filter_count", 1, FilterCount);

}  // namespace

int main(int argc, char** argv) {
  doctest::Context context(argc, argv);
  const int status = context.run();
  if (context.shouldExit()) return status;
  bool by_name = false;
  for (int i = 1; i < argc; ++i) {
    const std::string_view a(argv[i]);
    by_name = by_name || a.starts_with("--test-case=") || a.starts_with("-tc=");
  }
  if (by_name && g_passing_filters == 0) {
    std::fprintf(stderr, "brdfgen_tests: no test case matches the --test-case filter\n");
    return 1;
  }
  return status;
}
