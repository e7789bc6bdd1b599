// BM_QpSet/<set>: qp-exact and qp-exact-reference (before issue 14) on each set of qp_sets.hpp,
// side by side in one run. One benchmark iteration = two passes of the reference and two of
// qp-exact over the set's problems in order, the first of each untimed (timed_pass), interleaved
// (this shared machine's speed drifts by up to ±25 % between runs a few seconds apart:
// interleaving gives both the same machine), each after reset() (every pass sees the same warm
// starts; Time/CPU is per iteration). Per problem,
// the fastest of the repetition's passes (steady_clock around each solve, the clock's median
// overhead subtracted; the minimum filters out preemption; on this VM the clock moves in ~10 ns
// steps); over the problems: mean_ns, med_ns, p99_ns, p999_ns, ref_med_ns, ref_p99_ns,
// ref_p999_ns, ratio (med_ns / ref_med_ns), tail (p999_ns / med_ns); non_ok (share of qp-exact's
// steps not Status::ok); and, from an untimed pass before: kkt (largest KKT residual of eqs. 5,
// 6, 9 over the ok steps), kkt_fit (the same over the infeasible steps for the compromise's QP,
// ṙ replaced by the fit Jθ̇), dx_ref (largest |θ̇ − θ̇_reference| over the set), n_differ
// (problems with |θ̇ − θ̇_reference| > 1e-6), dres_ref (largest relative excess of ‖Jθ̇ − ṙ‖ over
// the reference's: > 0 where the reference fits ṙ better), solves and ref_solves (mean
// subproblem solves per step), max_iter (share of steps that ran out of active-set changes).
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

// An untimed pass, then a timed one: the timed pass finds the caches and branch predictors as the
// solver's own last pass left them (as when the two ran as separate benchmarks), not as the other
// solver's pass did (which made the first steps of a pass 2-4x slower).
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
  // untimed pass: accuracy against the KKT conditions and the reference
  double kkt = 0, kkt_fit = 0, dx = 0, dres = 0;
  int differ = 0;
  long long iters = 0, ref_iters = 0, capped = 0;
  {
    QpExact exact;
    auto ref = make_qp_exact_reference();
    JointVec x, xr;
    for (const Problem& p : ps) {
      const StepResult r = exact.solve(p, x);
      iters += r.iterations;
      capped += r.status == Status::max_iter;
      ref_iters += ref->solve(p, xr).iterations;
      const double d = (x - xr).cwiseAbs().maxCoeff();
      dx = std::max(dx, d);
      differ += d > 1e-6;
      const double rr = (p.J * xr - p.rdot).norm();
      if (rr > 1e-9) dres = std::max(dres, ((p.J * x - p.rdot).norm() - rr) / rr);
      if (r.status == Status::ok) kkt = std::max(kkt, test::kkt_residual(p, x, exact.multiplier()));
      if (r.status == Status::infeasible) {  // the minimum-energy fit: the QP with ṙ := Jθ̇
        Problem fit = p;
        fit.rdot = p.J * x;
        kkt_fit = std::max(kkt_fit, test::kkt_residual(fit, x, exact.multiplier()));
      }
    }
  }
  Timing ref{make_qp_exact_reference(), std::vector<double>(ps.size(), 1e300)};
  Timing now{std::make_unique<QpExact>(), std::vector<double>(ps.size(), 1e300)};
  JointVec qdot = JointVec::Zero(ps.front().dof());
  const double overhead = clock_overhead_ns();
  for (auto _ : state) {  // one iteration = a pass of each, interleaved: both see the same machine
    timed_pass(ref, ps, qdot, overhead);
    timed_pass(now, ps, qdot, overhead);
  }
  const double n = static_cast<double>(ps.size());
  double sum = 0;
  for (double v : now.best) sum += v;
  state.counters["mean_ns"] = sum / n;
  const double med = quantile(now.best, 0.5), ref_med = quantile(ref.best, 0.5);
  state.counters["med_ns"] = med;
  state.counters["p99_ns"] = quantile(now.best, 0.99);
  state.counters["p999_ns"] = quantile(now.best, 0.999);
  state.counters["ref_med_ns"] = ref_med;
  state.counters["ref_p99_ns"] = quantile(ref.best, 0.99);
  state.counters["ref_p999_ns"] = quantile(ref.best, 0.999);
  state.counters["ratio"] = med / ref_med;
  state.counters["tail"] = state.counters["p999_ns"] / med;
  state.counters["non_ok"] = static_cast<double>(now.non_ok) / static_cast<double>(now.steps);
  state.counters["kkt"] = kkt;
  state.counters["kkt_fit"] = kkt_fit;
  state.counters["dx_ref"] = dx;
  state.counters["n_differ"] = differ;
  state.counters["max_iter"] = static_cast<double>(capped) / n;
  state.counters["solves"] = static_cast<double>(iters) / n;
  state.counters["ref_solves"] = static_cast<double>(ref_iters) / n;
  state.counters["dres_ref"] = dres;
  state.counters["scale"] = set->scale;
}

}  // namespace

void register_qp_set_benchmarks(const std::string& source_dir) {
  for (const char* set : {"paper", "paper-tight", "paper-shuffled", "mass", "mass-tight", "mass-shuffled",
                          "pose", "pose-tight", "pose-shuffled", "infeasible"})
    benchmark::RegisterBenchmark((std::string("BM_QpSet/") + set).c_str(), BM_QpSet, source_dir, std::string(set));
}

}  // namespace ikb::micro
