#include "ikb/solvers/pinv.hpp"

#include <memory>

#include "ikb/solvers/solver_entry.hpp"

#include "svd_pinv.hpp"

namespace ikb {

StepResult Pinv::solve(const Problem& p, JointVec& qdot) {
  if (!p.J.allFinite() || !p.rdot.allFinite()) {
    qdot.setZero(p.dof());
    return {Status::diverged, 1};
  }
  const SvdPseudoInverse pinv(p.J, params_.rank_tol);
  pinv.solve(p.rdot, qdot);  // eq. 2
  if (!qdot.allFinite()) {
    qdot.setZero(p.dof());
    return {Status::diverged, 1};
  }
  return {pinv.cut() ? Status::degraded : Status::ok, 1};
}

const SolverEntry& pinv_entry() {
  static const PinvParams d;
  static const SolverEntry e{
      .name = "pinv", .description = "SVD pseudo-inverse with a rank cut, clamped at the position limits (eq. 2)",
      .takes_bounds = false, .kind = SolverKind::exact, .solves_qp = false,
      .params = {number_param("rank_tol", d.rank_tol, "", "singular values below rank_tol · σ_max are cut",
                              at_least(0).below(1))},
      .make = [](const ParamSet& ps, const SolverContext&) -> std::unique_ptr<Solver> {
        return std::make_unique<Pinv>(PinvParams{ps.number("rank_tol")});
      },
      .step_ns = 2300};
  return e;
}

}  // namespace ikb
