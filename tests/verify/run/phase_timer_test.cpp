// tests/verify/run/phase_timer_test.cpp — verify/run/phase_timer.h: a phase's seconds go to each of its
// totals once, at stop() or at the end of the scope, whichever is first.
#include "verify/run/phase_timer.h"

#include <doctest/doctest.h>

#include <chrono>
#include <thread>

using namespace brdf::verify;

TEST_CASE("phase_timer: a scope adds its seconds to every total once") {
  double a = 1.0, b = 0.0;
  double measured = 0;
  {
    PhaseTimer timer({&a, &b});
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
    CHECK(a == 1.0);  // nothing before the end
    measured = timer.stop();
    CHECK(measured >= 0.020);
    CHECK(a == 1.0 + measured);
    CHECK(b == measured);
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
    CHECK(timer.stop() == measured);  // a second stop changes nothing
    CHECK(timer.seconds() == measured);
  }
  CHECK(a == 1.0 + measured);  // nor does the end of the scope after a stop
  CHECK(b == measured);
  double c = 0;
  { PhaseTimer timer(c); }
  CHECK(c >= 0.0);
  CHECK(c < 1.0);
}
