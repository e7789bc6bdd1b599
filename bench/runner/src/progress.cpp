#include "ikb/runner/progress.hpp"

#include <chrono>
#include <cstdio>
#include <memory>

namespace ikb {

StepHook progress_hook(const Scenario& sc, const std::string& solver) {
  // pose reaching has queries, not steps: given a hook at all, run_pose_reaching prints its own
  if (sc.task == Task::pose_reaching) return [](const StepView&) {};
  const double steps = (sc.approach_duration + sc.duration) / sc.dt;
  if (steps < static_cast<double>(kProgressSteps)) return {};
  struct State {
    std::string solver;
    double t0, span;
    Progress progress{std::chrono::seconds(5), true};
    long long calls = 0;
  };
  auto st = std::make_shared<State>(State{solver, -sc.approach_duration, sc.approach_duration + sc.duration});
  return [st](const StepView& v) {
    if ((++st->calls & 0x3ff) != 0) return;  // the clock every 1024 steps
    if (!st->progress.due()) return;
    const double done = (v.t - st->t0) / st->span;
    const double elapsed = st->progress.elapsed();
    const double rate = elapsed > 0 ? (v.t - st->t0) / elapsed : 0.0;  // simulated s per wall s
    std::fprintf(stderr, "run %s: t = %.1f of %.1f s (%.0f %%), %.1f simulated s/s, %.0f s elapsed, ETA %.0f s\n",
                 st->solver.c_str(), v.t, st->t0 + st->span, 100 * done, rate, elapsed, Progress::eta(elapsed, done));
  };
}

}  // namespace ikb
