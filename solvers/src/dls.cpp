#include "ikb/solvers/dls.hpp"

#include <memory>

#include "ikb/solvers/solver_entry.hpp"

#include "ikb/solvers/task_svd.hpp"

namespace ikb {

StepResult Dls::solve(const Problem& p, JointVec& qdot) {
  const TaskSvd svd(p.J);
  const bool near_singular = svd.sigma_min() < params_.threshold;
  // eq. 2 away from singularities, eq. 3 near them
  const double lambda2 = near_singular ? params_.lambda * params_.lambda : 0.0;
  svd.damped_solve(p.rdot, lambda2, qdot);
  if (!qdot.allFinite()) {
    qdot.setZero(p.dof());
    return {Status::diverged, 1};
  }
  return {near_singular ? Status::degraded : Status::ok, 1};
}

const SolverEntry& dls_entry() {
  static const DlsParams d;
  static const SolverEntry e{
      .name = "dls", .description = "damped least squares, clamped at the position limits (eq. 3)",
      .takes_bounds = false, .kind = SolverKind::damped, .solves_qp = false,
      .params = {number_param("lambda", d.lambda, "", "damping λ of eq. 3, applied when σ_min < threshold", above(0)),
                 number_param("threshold", d.threshold, "", "σ_min of J below which J counts as near singular", at_least(0))},
      .make = [](const ParamSet& ps, const SolverContext&) -> std::unique_ptr<Solver> {
        return std::make_unique<Dls>(DlsParams{ps.number("lambda"), ps.number("threshold")});
      },
      .step_ns = 850};
  return e;
}

}  // namespace ikb
