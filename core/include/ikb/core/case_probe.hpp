#pragma once
// Where a case is, for the process that watches it (ikb/runner/isolation.hpp): the run loops and
// the solver contract mark each solve in the probe of their process, a block of memory shared
// with the parent. Outside a worker of run_isolated there is no probe and the marks cost one test
// of a null pointer.
#include <atomic>
#include <chrono>
#include <cstdint>

namespace ikb {

struct CaseProbe {
  enum Phase : int { setup = 0, solving = 1, looping = 2 };
  std::atomic<std::uint64_t> case_index{0};
  std::atomic<std::int64_t> case_started_ns{0};   // steady_clock of the case's start
  std::atomic<std::int64_t> solve_started_ns{0};  // of the solve in progress
  std::atomic<std::uint64_t> solves{0};           // solves begun in this case (steps, queries)
  std::atomic<double> t{0};                       // the time of the step being solved, s
  std::atomic<int> phase{setup};
};

// This process's probe; nullptr unless it is a worker of run_isolated.
CaseProbe* case_probe();
void set_case_probe(CaseProbe* probe);

// The marks around one solve (run_common.hpp, run_pose_reaching.cpp); `now_ns` the steady_clock
// time the caller takes anyway.
inline void probe_solve_begins(double t, std::int64_t now_ns) {
  if (CaseProbe* p = case_probe()) {
    p->solve_started_ns.store(now_ns, std::memory_order_relaxed);
    p->t.store(t, std::memory_order_relaxed);
    p->solves.store(p->solves.load(std::memory_order_relaxed) + 1, std::memory_order_relaxed);  // one writer
    p->phase.store(CaseProbe::solving, std::memory_order_release);
  }
}
// The same, reading the clock only when there is a probe (callers that do not time the solve).
inline void probe_solve_begins_now(double t) {
  if (case_probe())
    probe_solve_begins(t, std::chrono::duration_cast<std::chrono::nanoseconds>(
                              std::chrono::steady_clock::now().time_since_epoch()).count());
}
inline void probe_solve_ends() {
  if (CaseProbe* p = case_probe()) p->phase.store(CaseProbe::looping, std::memory_order_release);
}

}  // namespace ikb
