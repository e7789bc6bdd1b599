// A throw-away built-in solver for the seam test (tests/seams/seams_test.sh): steepest descent on
// ½‖Jθ̇ − ṙ‖² with the exact step, θ̇ = α Jᵀṙ, α = ‖Jᵀṙ‖² / ‖JJᵀṙ‖². It is registered as a
// new solver would be, by one line of the catalog list (probe_list.hpp), and then has to appear
// everywhere the catalog reaches without another edit.
#include <memory>

#include "ikb/solvers/solver_entry.hpp"

namespace ikb {
namespace {

class ProbeDescent final : public Solver {
 public:
  std::string_view name() const override { return "probe-descent"; }
  StepResult solve(const Problem& p, JointVec& qdot) override {
    qdot.noalias() = p.J.transpose() * p.rdot;
    const double g = qdot.squaredNorm();
    const double h = (p.J * qdot).squaredNorm();
    qdot *= h > 0 ? g / h : 0.0;
    if (!qdot.allFinite()) {
      qdot.setZero(p.dof());
      return {Status::diverged, 1};
    }
    return {Status::ok, 1};
  }
};

}  // namespace

const SolverEntry& probe_descent_entry() {
  static const SolverEntry e{
      .name = "probe-descent",
      .description = "seam test only: steepest descent on the task with the exact step, clamped",
      .takes_bounds = false,
      .kind = SolverKind::descent,
      .solves_qp = false,
      .section = "",
      .params = {},
      .make = [](const ParamSet&, const SolverContext&) -> std::unique_ptr<Solver> {
        return std::make_unique<ProbeDescent>();
      }};
  return e;
}

}  // namespace ikb
