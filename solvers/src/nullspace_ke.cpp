#include "ikb/solvers/nullspace_ke.hpp"

#include <memory>

#include "ikb/solvers/solver_entry.hpp"

#include "svd_pinv.hpp"

namespace ikb {

StepResult NullspaceKe::solve(const Problem& p, JointVec& qdot) {
  if (!p.J.allFinite() || !p.rdot.allFinite()) {
    qdot.setZero(p.dof());
    return {Status::diverged, 1};
  }
  const SvdPseudoInverse pinv(p.J, kRankTol);
  JointVec qdot0;
  pinv.solve(p.rdot, qdot0);  // eq. 2: θ̇₀ = J⁺ṙ
  const JointMat& V = pinv.V();
  const int rank = pinv.rank();
  // ref. [4]: θ̇ = θ̇₀ − k (I − J⁺J) ∇(½θ̇ᵀHθ̇)|θ̇₀, with I − J⁺J = V₀V₀ᵀ, V₀ the columns of V past
  // the rank (orthogonal to the rows of J up to the cut σᵢ).
  JointVec z = V.transpose() * (p.H * qdot0);  // the gradient Hθ̇₀ in the basis V
  z.head(rank).setZero();                       // keep its null-space components only
  qdot.noalias() = qdot0 - params_.gain * (V * z);
  if (!qdot.allFinite()) {
    qdot.setZero(p.dof());
    return {Status::diverged, 1};
  }
  return {pinv.cut() ? Status::degraded : Status::ok, 1};
}

const SolverEntry& nullspace_ke_entry() {
  static const NullspaceParams d;
  static const SolverEntry e{
      .name = "nullspace-ke",
      .description = "pseudo-inverse plus null-space descent of the kinetic energy (ref. [4]), clamped",
      .takes_bounds = false, .kind = SolverKind::exact, .solves_qp = false,
      .params = {number_param("gain", d.gain, "", "null-space gain k", at_least(0))},
      .make = [](const ParamSet& ps, const SolverContext&) -> std::unique_ptr<Solver> {
        return std::make_unique<NullspaceKe>(NullspaceParams{ps.number("gain")});
      },
      .step_ns = 2600};
  return e;
}

}  // namespace ikb
