// BM_QpSet/<set>: qp-exact on each set of qp_sets.hpp. One benchmark iteration = two passes over
// the set's problems in order, the first untimed (timed_pass), each after reset() (every pass sees
// the same warm starts; Time/CPU is per iteration). Per problem, the fastest of the repetition's
// passes (steady_clock around each solve, the clock's median overhead subtracted; the minimum
// filters out preemption; on this VM the clock moves in ~10 ns steps); over the problems: mean_ns,
// med_ns, p99_ns, p99_med (p99_ns / med_ns), p999_ns, tail (p999_ns / med_ns); non_ok (share of the steps not Status::ok);
// and, from an untimed pass before: kkt (largest KKT residual of eqs. 5, 6, 9 over the ok steps),
// kkt_fit (the same over the infeasible steps for the compromise's QP, ṙ replaced by the fit Jθ̇),
// solves (mean subproblem solves per step), max_iter (share of steps that ran out of active-set
// changes). To time another revision's qp-exact beside this one on the same sets:
//   bash scripts/bench_old.sh REV --benchmark_filter=BM_QpSet/
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <string>
#include <vector>

#include "ikb/solvers/qp_exact.hpp"
#include "qp_sets.hpp"
#include "test_problems.hpp"

namespace ikb::micro {
namespace {

using Clock = std::chrono::steady_clock;

const std::vector<QpSet>& qp_sets(const std::string& source_dir) {
  static const std::vector<QpSet> sets = build_qp_sets(source_dir);
  return sets;
}

double clock_overhead_ns() {
  std::vector<double> d(1001);
  for (double& v : d) {
    const auto a = Clock::now();
    const auto b = Clock::now();
    v = std::chrono::duration<double, std::nano>(b - a).count();
  }
  std::nth_element(d.begin(), d.begin() + 500, d.end());
  return d[500];
}

double quantile(std::vector<double>& v, double q) {
  const auto k = static_cast<std::size_t>(q * static_cast<double>(v.size() - 1));
  std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(k), v.end());
  return v[k];
}

// Per-problem best times of one solver over the passes, and its step counts.
struct Timing {
  std::unique_ptr<Solver> solver;
  std::vector<double> best;
  long long non_ok = 0, steps = 0;
};

// An untimed pass, then a timed one: the timed pass finds the caches and branch predictors warm.
void timed_pass(Timing& t, const std::vector<Problem>& ps, JointVec& qdot, double overhead) {
  for (const bool timed : {false, true}) {
    t.solver->reset();  // every pass sees the same warm starts
    for (std::size_t i = 0; i < ps.size(); ++i) {
      const auto a = Clock::now();
      const StepResult r = t.solver->solve(ps[i], qdot);
      const auto b = Clock::now();
      benchmark::DoNotOptimize(qdot.data());
      if (!timed) continue;
      t.best[i] = std::min(t.best[i], std::chrono::duration<double, std::nano>(b - a).count() - overhead);
      t.non_ok += r.status != Status::ok;
      ++t.steps;
    }
  }
}

void BM_QpSet(benchmark::State& state, const std::string& source_dir, const std::string& set_name) {
  const QpSet* set = nullptr;
  for (const QpSet& s : qp_sets(source_dir))
    if (s.name == set_name) set = &s;
  const std::vector<Problem>& ps = set->problems;
  // untimed pass: accuracy against the KKT conditions
  double kkt = 0, kkt_fit = 0;
  long long iters = 0, capped = 0;
  {
    QpExact exact;
    JointVec x;
    for (const Problem& p : ps) {
      const StepResult r = exact.solve(p, x);
      iters += r.iterations;
      capped += r.status == Status::max_iter;
      if (r.status == Status::ok) kkt = std::max(kkt, test::kkt_residual(p, x, exact.multiplier()));
      if (r.status == Status::infeasible) {  // the minimum-energy fit: the QP with ṙ := Jθ̇
        Problem fit = p;
        fit.rdot = p.J * x;
        kkt_fit = std::max(kkt_fit, test::kkt_residual(fit, x, exact.multiplier()));
      }
    }
  }
  Timing now{std::make_unique<QpExact>(), std::vector<double>(ps.size(), 1e300)};
  JointVec qdot = JointVec::Zero(ps.front().dof());
  const double overhead = clock_overhead_ns();
  for (auto _ : state) timed_pass(now, ps, qdot, overhead);
  const double n = static_cast<double>(ps.size());
  double sum = 0;
  for (double v : now.best) sum += v;
  state.counters["mean_ns"] = sum / n;
  const double med = quantile(now.best, 0.5);
  state.counters["med_ns"] = med;
  state.counters["p99_ns"] = quantile(now.best, 0.99);
  state.counters["p99_med"] = state.counters["p99_ns"] / med;  // beside the cost gate's count-based tail
  state.counters["p999_ns"] = quantile(now.best, 0.999);
  state.counters["tail"] = state.counters["p999_ns"] / med;
  state.counters["non_ok"] = static_cast<double>(now.non_ok) / static_cast<double>(now.steps);
  state.counters["kkt"] = kkt;
  state.counters["kkt_fit"] = kkt_fit;
  state.counters["max_iter"] = static_cast<double>(capped) / n;
  state.counters["solves"] = static_cast<double>(iters) / n;
  state.counters["scale"] = set->scale;
}

}  // namespace

void register_qp_set_benchmarks(const std::string& source_dir) {
  for (const char* set : {"paper", "paper-tight", "paper-shuffled", "mass", "mass-tight", "mass-shuffled",
                          "pose", "pose-tight", "pose-shuffled", "infeasible"})
    benchmark::RegisterBenchmark((std::string("BM_QpSet/") + set).c_str(), BM_QpSet, source_dir, std::string(set));
}

}  // namespace ikb::micro
