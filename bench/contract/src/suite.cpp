// The whole contract in table order, the timing beside dls and qp-exact, and the printed table.
#include <algorithm>
#include <cfenv>
#include <chrono>
#include <cmath>
#include <cstdio>

#include "ikb/contract/alloc_counter.hpp"
#include "ikb/contract/contract.hpp"

#if defined(__x86_64__) || defined(__i386__)
#include <xmmintrin.h>
#endif

namespace ikb::contract {
namespace {

const SolverEntry& builtin(std::string_view name) {
  for (const auto* e : builtin_solvers())
    if (e->name == name) return *e;
  throw InputError("contract: built-in solver '" + std::string(name) + "' missing");
}

double quantile(std::vector<double>& v, double q) {
  const auto k = static_cast<std::size_t>(q * static_cast<double>(v.size() - 1));
  std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(k), v.end());
  return v[k];
}

}  // namespace

namespace {

constexpr double kSlowBudget = 2.0;  // s of the subject's calls after which the timed loop stops

// The control part of the floating-point environment (the status flags left out: every solve
// raises "inexact"): x87 control word, SSE MXCSR without its flag bits, the C rounding mode.
struct FpControl {
  unsigned short x87 = 0;
  unsigned mxcsr = 0;
  int round = 0;
  bool operator==(const FpControl&) const = default;
};

FpControl fp_control() {
  FpControl c;
#if defined(__x86_64__) || defined(__i386__)
  __asm__ volatile("fnstcw %0" : "=m"(c.x87));
  c.mxcsr = _mm_getcsr() & ~0x3Fu;
#endif
  c.round = std::fegetround();
  return c;
}

std::string fp_change(const FpControl& a, const FpControl& b) {
  std::string out;
  auto add = [&](const std::string& t) { out += (out.empty() ? "" : ", ") + t; };
  if (a.round != b.round)
    add(std::string("rounding mode ") + (b.round == FE_UPWARD ? "upward" : b.round == FE_DOWNWARD ? "downward"
                                         : b.round == FE_TOWARDZERO ? "toward zero" : "to nearest"));
  if ((a.mxcsr ^ b.mxcsr) & 0x8000) add(b.mxcsr & 0x8000 ? "flush-to-zero on" : "flush-to-zero off");
  if ((a.mxcsr ^ b.mxcsr) & 0x0040) add(b.mxcsr & 0x0040 ? "denormals-are-zero on" : "denormals-are-zero off");
  if ((a.mxcsr ^ b.mxcsr) & 0x1F80) add("SSE exception masks");
  if (a.x87 != b.x87 && out.empty()) add("x87 control word");
  return out.empty() ? "MXCSR" : out;
}

}  // namespace

std::vector<StepTiming> step_times(const Subject& s, RobotProblems& robot, int rounds, CallAudit* audit) {
  // A smooth joint path around a regular posture with a circular ṙ, as a run's steps follow.
  std::mt19937_64 rng(700);
  const JointVec q0 = robot.regular_posture(rng);
  std::vector<Problem> path;
  for (int k = 0; k < 1000; ++k) {
    const double t = 1e-3 * k;
    JointVec q = q0;
    for (int i = 0; i < robot.dof(); ++i) q(i) += 0.2 * std::sin(2.0 * t + i);
    path.push_back(robot.at(q, 0.05 * Eigen::Vector3d(std::cos(t), std::sin(t), 0.2)));
  }
  std::vector<Subject> subjects{s, default_subject(builtin("dls"), s.context),
                                default_subject(builtin("qp-exact"), s.context)};
  std::vector<std::unique_ptr<Solver>> solvers;
  solvers.push_back(s.make());  // the subject marks the probe; the two beside it do not
  for (std::size_t j = 1; j < subjects.size(); ++j)
    solvers.push_back(subjects[j].entry->make(subjects[j].params, subjects[j].context));
  std::vector<std::vector<double>> ns(subjects.size());
  JointVec qdot(robot.dof());
  CallAudit seen;
  const FpControl fp = fp_control();
  fenv_t env;
  std::fegetenv(&env);
  using Clock = std::chrono::steady_clock;
  double subject_s = 0;  // a solver far slower than the period: fewer rounds (kSlowBudget s of it)
  for (int r = 0; r < rounds && subject_s < kSlowBudget; ++r) {
    for (std::size_t j = 0; j < solvers.size(); ++j) {  // in turns: the same machine load for all
      solvers[j]->reset();
      for (const auto& p : path) {
        if (j == 0) alloc_counter_start();
        const auto t0 = Clock::now();
        solvers[j]->solve(p, qdot);
        const auto t1 = Clock::now();
        if (j != 0) {
          ns[j].push_back(std::chrono::duration<double, std::nano>(t1 - t0).count());
          continue;
        }
        seen.allocations += alloc_counter_stop();
        ns[j].push_back(std::chrono::duration<double, std::nano>(t1 - t0).count());
        subject_s += ns[j].back() * 1e-9;
        ++seen.calls;
        if (qdot.size() != robot.dof() || !qdot.allFinite()) {
          if (!seen.bad_output++) seen.first_bad = seen.calls;
          qdot.setZero(robot.dof());
        }
        const FpControl now = fp_control();
        if (!(now == fp)) {
          if (!seen.fp_changed++) seen.first_fp = seen.calls, seen.fp_what = fp_change(fp, now);
          std::fesetenv(&env);  // the rest of the loop, and the solvers beside, in the original one
        }
      }
    }
  }
  if (audit) *audit = seen;
  std::vector<StepTiming> out;
  for (std::size_t j = 0; j < subjects.size(); ++j) {
    std::vector<double>& v = ns[j];
    const double worst = v.empty() ? 0 : *std::max_element(v.begin(), v.end());
    out.push_back({subjects[j].entry->name, quantile(v, 0.5), quantile(v, 0.99), worst});
  }
  return out;
}

std::vector<Check> every_call_checks(const Subject& s, RobotProblems& robot, double period_s) {
  CallAudit a;
  const auto t = step_times(s, robot, 5, &a);
  const double calls = static_cast<double>(a.calls);
  std::vector<Check> out;
  out.push_back(make("output on every call", a.bad_output == 0,
                     a.bad_output ? fmt("not n finite values on %.0f", static_cast<double>(a.bad_output)) +
                                        fmt(" of %.0f timed calls", calls) +
                                        fmt(" (first: call %.0f)", static_cast<double>(a.first_bad))
                                  : fmt("n finite values on all %.0f timed calls", calls),
                     "every call"));
  out.push_back(make("heap allocations, every call", a.allocations == 0,
                     fmt("%.0f", static_cast<double>(a.allocations)) + fmt(" in %.0f timed calls", calls), "0"));
  out.push_back(make("FP environment", a.fp_changed == 0,
                     a.fp_changed ? a.fp_what + fmt(" changed by %.0f", static_cast<double>(a.fp_changed)) +
                                        fmt(" of %.0f calls", calls) +
                                        fmt(" (first: call %.0f)", static_cast<double>(a.first_fp))
                                  : fmt("unchanged over %.0f calls", calls),
                     "rounding mode, MXCSR and x87 control as before each call"));
  out.push_back(make("time per call", t[0].p99_ns < period_s * 1e9,
                     fmt("p99 %.0f ns", t[0].p99_ns) + fmt(", max %.0f ns", t[0].max_ns),
                     fmt("p99 < %.3g ms (the control period)", period_s * 1e3)));
  char buf[256];
  std::snprintf(buf, sizeof buf, "median %.0f ns, p99 %.0f ns", t[0].median_ns, t[0].p99_ns);
  std::string beside;
  for (std::size_t j = 1; j < t.size(); ++j) {
    char b[96];
    std::snprintf(b, sizeof b, "%s%s %.0f / %.0f ns", j > 1 ? ", " : "", t[j].solver.c_str(), t[j].median_ns,
                  t[j].p99_ns);
    beside += b;
  }
  out.push_back({"time per step", Outcome::info, buf, "none (same run: " + beside + ")"});
  return out;
}

std::vector<NamedCheck> contract_checks(double period_s) {
  auto one = [](Check (*f)(const Subject&, RobotProblems&)) {
    return [f](const Subject& s, RobotProblems& r) { return std::vector<Check>{f(s, r)}; };
  };
  return {{"task (position)", one(task_position)},
          {"task (pose)", one(task_pose)},
          {"bounds", one(bounds)},
          {"singular J", one(singular)},
          {"determinism", one(determinism)},
          {"heap allocations", one(allocations)},
          {"KKT vs qp-exact", one(kkt)},
          {"timed loop", [period_s](const Subject& s, RobotProblems& r) { return every_call_checks(s, r, period_s); }}};
}

std::vector<Check> run_contract(const Subject& s, RobotProblems& robot, double period_s) {
  std::vector<Check> out;
  for (const NamedCheck& c : contract_checks(period_s)) {
    const std::vector<Check> rows = c.run(s, robot);
    out.insert(out.end(), rows.begin(), rows.end());
  }
  return out;
}

const char* outcome_name(Outcome o) {
  switch (o) {
    case Outcome::pass: return "pass";
    case Outcome::fail: return "FAIL";
    case Outcome::skip: return "skip";
    case Outcome::info: return "info";
  }
  return "?";
}

bool passed(const std::vector<Check>& checks) {
  return std::none_of(checks.begin(), checks.end(), [](const Check& c) { return c.outcome == Outcome::fail; });
}

std::string contract_table(const std::vector<Check>& checks) {
  // Columns: UTF-8 code points, less the combining marks U+0300..U+036F (the dot of θ̇).
  auto width = [](const std::string& t) {
    std::size_t w = 0;
    for (std::size_t i = 0; i < t.size(); ++i) {
      const auto c = static_cast<unsigned char>(t[i]);
      const auto next = i + 1 < t.size() ? static_cast<unsigned char>(t[i + 1]) : 0;
      w += (c & 0xC0) != 0x80 && c != 0xCC && !(c == 0xCD && next < 0xB0);
    }
    return w;
  };
  std::size_t w0 = 5, w2 = 8;
  for (const auto& c : checks) w0 = std::max(w0, width(c.name)), w2 = std::max(w2, width(c.figure));
  auto row = [&](const std::string& a, const std::string& b, const std::string& c, const std::string& d) {
    return a + std::string(w0 - width(a) + 2, ' ') + b + std::string(8 - width(b), ' ') + c +
           std::string(w2 - width(c) + 2, ' ') + d + "\n";
  };
  std::string out = row("check", "result", "measured", "threshold");
  for (const auto& c : checks) out += row(c.name, outcome_name(c.outcome), c.figure, c.threshold);
  return out;
}

}  // namespace ikb::contract
