// verify/run/phase_timer.h — the one way the run times its phases: a scope adds its wall seconds to the
// phase's total (and to any other totals it also counts toward) when it ends.
#pragma once
#include <chrono>
#include <initializer_list>
#include <vector>

namespace brdf::verify {

class PhaseTimer {
 public:
  // Adds the scope's seconds to each of |totals| at its end (or at stop()).
  explicit PhaseTimer(std::initializer_list<double*> totals) : totals_(totals), start_(Clock::now()) {}
  explicit PhaseTimer(double& total) : PhaseTimer({&total}) {}
  PhaseTimer() : PhaseTimer(std::initializer_list<double*>{}) {}
  ~PhaseTimer() { stop(); }
  PhaseTimer(const PhaseTimer&) = delete;
  PhaseTimer& operator=(const PhaseTimer&) = delete;

  // Seconds since the scope began (or until stop()).
  double seconds() const { return stopped_ ? seconds_ : std::chrono::duration<double>(Clock::now() - start_).count(); }
  // Ends the phase early; returns its seconds. Later calls change nothing.
  double stop() {
    if (stopped_) return seconds_;
    seconds_ = seconds();
    stopped_ = true;
    for (double* total : totals_) *total += seconds_;
    return seconds_;
  }

 private:
  using Clock = std::chrono::steady_clock;
  std::vector<double*> totals_;
  Clock::time_point start_;
  double seconds_ = 0;
  bool stopped_ = false;
};

}  // namespace brdf::verify
