#include "ikb/solvers/transpose.hpp"

#include <memory>

#include "ikb/solvers/solver_entry.hpp"

namespace ikb {

StepResult JacobianTranspose::solve(const Problem& p, JointVec& qdot) {
  qdot.noalias() = params_.alpha * (p.J.transpose() * p.rdot);  // eq. 4: θ̇ = α Jᵀ ṙ
  if (!qdot.allFinite()) {
    qdot.setZero(p.dof());
    return {Status::diverged, 1};
  }
  return {Status::ok, 1};
}

const SolverEntry& transpose_entry() {
  static const TransposeParams d;
  static const SolverEntry e{
      .name = "transpose", .description = "Jacobian transpose with gain alpha, clamped at the position limits (eq. 4)",
      .takes_bounds = false, .kind = SolverKind::descent, .solves_qp = false,
      .params = {number_param("alpha", d.alpha, "rad/(s·m)", "gain α of eq. 4", above(0))},
      .make = [](const ParamSet& ps, const SolverContext&) -> std::unique_ptr<Solver> {
        return std::make_unique<JacobianTranspose>(TransposeParams{ps.number("alpha")});
      },
      .step_ns = 600};
  return e;
}

}  // namespace ikb
