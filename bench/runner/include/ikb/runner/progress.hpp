#pragma once
// Progress on stderr. Progress: the one reporter of every long piece of work (a run's steps, a
// pose-reaching run's queries, a sweep's cases): the wall time since the start, when a line is
// due, and the ETA; each caller words its own line. progress_hook: one long run's line, soon
// after the start, then every 5 s of wall time, with the simulated time reached, the rate
// (simulated seconds per wall-clock second) and an ETA. Short runs (fewer than kProgressSteps
// control steps) print nothing.
#include <chrono>
#include <string>

#include "ikb/runner/run.hpp"
#include "ikb/runner/scenario.hpp"

namespace ikb {

inline constexpr long long kProgressSteps = 1'000'000;

class Progress {
 public:
  using Clock = std::chrono::steady_clock;
  // A line is due at most once per `every` (zero: at every call): the first at the first call
  // (`first_at_once`) or `every` after the start.
  explicit Progress(Clock::duration every = std::chrono::seconds(5), bool first_at_once = false)
      : every_(every), start_(Clock::now()), last_(first_at_once ? start_ - every : start_) {}
  // Whether a line is due now; if so, the next one is `every` from now.
  bool due() {
    const Clock::time_point now = Clock::now();
    if (now - last_ < every_) return false;
    last_ = now;
    return true;
  }
  double elapsed() const { return std::chrono::duration<double>(Clock::now() - start_).count(); }
  // The wall time still to go at this pace with the fraction `done` of the work behind (0 before any).
  static double eta(double elapsed, double done) { return done > 0 ? elapsed * (1 - done) / done : 0.0; }

 private:
  Clock::duration every_;
  Clock::time_point start_, last_;
};

// A step hook for run(); empty (no hook, no cost) for short runs. It allocates nothing per step.
StepHook progress_hook(const Scenario& scenario, const std::string& solver);

}  // namespace ikb
