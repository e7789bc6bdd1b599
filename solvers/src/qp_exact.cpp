// qp-exact: the paper's QP, eqs. 5, 6, 9 with ξ± of eq. 10, by a dual active-set method with a
// primal fallback (see qp_exact.hpp for the method, the infeasibility compromise and the
// statuses; qp_kkt.hpp for the subproblem's factorisations; qp_exact_primal.hpp for the fallback).
#include "ikb/solvers/qp_exact.hpp"

#include <memory>

#include "ikb/solvers/solver_entry.hpp"

#include <algorithm>
#include <cmath>

#include "qp_dual.hpp"
#include "qp_exact_primal.hpp"
#include "qp_kkt.hpp"

namespace ikb {
namespace {

static_assert(QpExact::kMaxJoints == qp::kMaxJoints);
using qp::bound_of;
using qp::Dual;
using qp::kFree;
using qp::kLower;
using qp::kUpper;
using qp::locked;

// KKT residual of eqs. 5, 6, 9 at (θ̇, λ) with the active set: equality, bounds, stationarity
// on the free joints, sign of μ± on the fixed ones.
template <class K>
double kkt_residual(const Problem& p, const K& kkt, const std::int8_t* st, const double* x,
                    const double* lam) {
  double r = kkt.task_residual(x, p.rdot.data());
  for (int i = 0; i < kkt.n(); ++i) {
    r = std::max({r, p.lower(i) - x[i], x[i] - p.upper(i)});
    const double g = kkt.mu(i, x, lam);
    r = std::max(r, st[i] == kLower ? -g : st[i] == kUpper ? g : std::abs(g));
  }
  return r;
}

}  // namespace

QpExact::QpExact(const QpExactParams& params) : params_(params) { reset(); }

void QpExact::reset() {
  active_.fill(kFree);
  active_m_ = active_n_ = -1;
  infeasible_last_ = false;
  warm_worth_ = 1.0;
  lambda_.resize(0);
  changes_ = 0;
}

StepResult QpExact::solve(const Problem& p, JointVec& qdot) {
  const int n = static_cast<int>(p.lower.size()), m = p.task_dim();
  if (n == 7 && m == 3) return solve_sized<7, 3>(p, qdot);  // the paper's arm and position task
  if (n == 7 && m == 6) return solve_sized<7, 6>(p, qdot);  // pose task
  return solve_sized<0, 0>(p, qdot);
}

template <int N, int M>
StepResult QpExact::solve_sized(const Problem& p, JointVec& qdot) {
  const int n = N > 0 ? N : static_cast<int>(p.lower.size()), m = M > 0 ? M : p.task_dim();
  changes_ = 0;
  lambda_.setZero(m);
  auto zero_clamped = [&] {
    qdot.setZero(n);
    qdot = qdot.cwiseMax(p.lower).cwiseMin(p.upper);
    if (!qdot.allFinite()) qdot.setZero(n);
  };
  qp::Kkt<N, M> kkt;
  if (const auto in = kkt.init(p); in != qp::Kkt<N, M>::Init::ok) {
    zero_clamped();
    active_m_ = -1;
    // non-finite input; or H not positive definite: eqs. 5, 6, 9 are not a convex QP
    return {in == qp::Kkt<N, M>::Init::non_finite ? Status::diverged : Status::degraded, 0};
  }
  // Tolerances: bound snapping, multiplier sign, consistency of the equality.
  const double rscale = 1.0 + kkt.target_max();
  const qp::Tolerances tol{1e-12 * (1.0 + kkt.bound_max()), 0.1 * params_.kkt_tol, 1e-11 * rscale, 1e-11 * rscale};
  const int budget = params_.max_iter;

  std::int8_t st[qp::kMaxJoints];
  double x[qp::kMaxJoints], lam[6];
  qp::Counters count;
  auto start_from = [&](bool warm) {
    for (int i = 0; i < n; ++i) st[i] = locked(p, i) ? std::int8_t{kLower} : warm ? active_[static_cast<std::size_t>(i)] : std::int8_t{kFree};
  };
  // Warm start from the previous step's active set while that pays: while at least half of the
  // recent steps (running average, weight 1/4) that followed a step with a fixed joint ended on
  // its active set. On a trajectory nearly all do; on unrelated consecutive problems a warm start
  // is mostly a wasted solve, and the cold start A = ∅ is taken.
  const bool can_warm = params_.warm_start && active_m_ == m && active_n_ == n;
  const bool warm = can_warm && warm_worth_ >= 0.5;
  bool solved = false, have_x = false, fallback = false;
  double resid = 0.0;
  if (can_warm && infeasible_last_) {
    // The last step was infeasible: straight to the bounded least squares, from its active set
    // and solution (fixed joints at their bound, free ones where they were, clamped); on a
    // trajectory BVLS then starts next to its optimum.
    start_from(true);
    for (int i = 0; i < n; ++i) x[i] = st[i] == kFree ? last_x_[static_cast<std::size_t>(i)] : bound_of(p, i, st[i]);
    have_x = fallback = true;
  } else {
    start_from(warm);
    Dual<qp::Kkt<N, M>> dual{p, kkt, tol, n, m, st, x, lam, p.rdot.data()};
    bool ok = dual.start();
    ++count.solves;
    have_x = true;
    bool any_fixed = false;
    for (int i = 0; i < n; ++i) any_fixed = any_fixed || (st[i] != kFree && !locked(p, i));
    if (!ok && warm && any_fixed) {  // the cold-start fallback
      start_from(false);
      ok = dual.start();
      ++count.solves;
    }
    solved = ok && dual.run(budget, count);
    fallback = !solved;
    if (solved) resid = dual.residual();
  }
  qp::PrimalOutcome primal;
  if (fallback) {
    if (!have_x) std::fill(x, x + n, 0.0);  // BVLS then starts from 0 clamped into the box
    qp::Kkt<N, M> lsq;
    lsq.init_identity(p);
    qp::Counters own;  // the fallback's own budget (anti-cycling rule)
    primal = qp::primal_path(p, kkt, lsq, tol, budget, own, x, lam, st);
    count.solves += own.solves;
    count.changes += own.changes;
  }
  changes_ = count.changes;
  bool finite = true;
  for (int i = 0; i < n; ++i) finite = finite && std::isfinite(x[i]);
  if (!finite) {
    zero_clamped();
    active_m_ = -1;
    return {Status::diverged, count.solves};
  }
  qdot.resize(n);
  for (int i = 0; i < n; ++i) qdot(i) = std::min(std::max(x[i], p.lower(i)), p.upper(i));
  for (int k = 0; k < m; ++k) lambda_(k) = lam[k];
  if (can_warm) {  // the warm start's worth: did this step end on the last one's active set?
    bool fixed = false, same = true;
    for (int i = 0; i < n; ++i) {
      fixed = fixed || (active_[static_cast<std::size_t>(i)] != kFree && !locked(p, i));
      same = same && active_[static_cast<std::size_t>(i)] == st[i];
    }
    if (fixed) warm_worth_ += 0.25 * ((same ? 1.0 : 0.0) - warm_worth_);  // else warm = cold
  }
  std::copy(st, st + n, active_.begin());
  active_m_ = m;
  active_n_ = n;
  infeasible_last_ = fallback && !primal.feasible;
  std::copy(x, x + n, last_x_.begin());
  if (infeasible_last_) return {Status::infeasible, count.solves};
  if (fallback && (primal.capped || !primal.optimal)) return {Status::max_iter, count.solves};
  if (fallback) resid = kkt_residual(p, kkt, st, qdot.data(), lam);
  if (!(resid <= params_.kkt_tol)) return {Status::degraded, count.solves};
  return {Status::ok, count.solves};
}

const SolverEntry& qp_exact_entry() {
  static const QpExactParams d;
  static const SolverEntry e{
      .name = "qp-exact",
      .description = "min-kinetic-energy QP solved exactly by a warm-started active-set method (eqs. 5, 6, 9)",
      .takes_bounds = true, .kind = SolverKind::exact, .solves_qp = true,
      .params = {integer_param("max_iter", d.max_iter, "", "active-set changes per control step", at_least(1).at_most(10000)),
                 number_param("kkt_tol", d.kkt_tol, "", "KKT residual accepted as solved", above(0)),
                 boolean_param("warm_start", d.warm_start, "start from the previous step's active set")},
      .make = [](const ParamSet& ps, const SolverContext&) -> std::unique_ptr<Solver> {
        QpExactParams p;
        p.max_iter = static_cast<int>(ps.integer("max_iter"));
        p.kkt_tol = ps.number("kkt_tol");
        p.warm_start = ps.boolean("warm_start");
        return std::make_unique<QpExact>(p);
      },
      .step_ns = 550};
  return e;
}

}  // namespace ikb
