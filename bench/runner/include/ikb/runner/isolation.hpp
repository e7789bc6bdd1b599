#pragma once
// Cases in child processes: a pool of forked workers, so that a solver that crashes, aborts,
// exits or hangs takes down its own case and nothing else. The parent forks `jobs` workers after
// set-up (models compiled, plug-ins loaded: the children share them copy-on-write), hands each
// the next case when it is idle, and watches them:
//   * a worker that dies (a signal, abort, exit, _exit) during case i: failed(i, reason), with
//     where it was from its CaseProbe ("crashed: SIGSEGV in solve at step 2001 (t = 0.001 s)");
//   * a case running longer than case_timeout_s, or one solve longer than step_timeout_s: the
//     worker is killed (SIGKILL) and failed(i, "timeout: ...");
//   * then a new worker takes its place for the remaining cases.
// Each case starts in the floating-point environment the parent had (a solver that changes the
// rounding mode or the flush-to-zero flags changes its own case only). The parent is single-
// threaded while the pool runs; the workers call work(i) one case at a time. work(i) runs in the
// child, whose memory the parent never sees: it records its result in a file, or returns it as
// bytes that done(i, bytes) receives in the parent (encode_summary). An exception escaping work(i) in the child stops the pool and is rethrown in the parent
// as an InputError with its message (e.g. an output file that cannot be written).
#include <cstddef>
#include <functional>
#include <string>

#include "ikb/runner/run.hpp"

namespace ikb {

struct IsolationOptions {
  unsigned jobs = 0;             // workers (0: the number of cores); never more than the cases
  double case_timeout_s = 0;     // 0: no limit
  double step_timeout_s = 0;     // one solve; 0: no limit
};

// Defaults no legitimate run reaches: an hour per case, ten seconds per solve.
inline constexpr double kDefaultCaseTimeout = 3600;
inline constexpr double kDefaultStepTimeout = 10;

// done(i, bytes) follows every case, failed ones too (after failed(i, reason), with no bytes).
void run_isolated(std::size_t n, const IsolationOptions& options, const std::function<std::string(std::size_t)>& work,
                  const std::function<void(std::size_t, const std::string&)>& failed,
                  const std::function<void(std::size_t, const std::string&)>& done);

// A run's summary as bytes from a worker to the parent, and back (exact: doubles bit for bit).
std::string encode_summary(const Summary& summary);
Summary decode_summary(const std::string& bytes);

// Kills (SIGKILL) and reaps the running workers; async-signal-safe: the signal handler that
// removes a dying command's temporary folders calls it first (publish.cpp). Workers also die with
// their parent (PR_SET_PDEATHSIG).
void kill_case_workers();

// "SIGSEGV" for SIGSEGV, "signal 64" for one without a name.
std::string signal_name(int sig);

}  // namespace ikb
