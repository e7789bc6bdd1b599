#include "ikb/solvers/transpose.hpp"

namespace ikb {

StepResult JacobianTranspose::solve(const Problem& p, JointVec& qdot) {
  qdot.noalias() = params_.alpha * (p.J.transpose() * p.rdot);  // eq. 4: θ̇ = α Jᵀ ṙ
  if (!qdot.allFinite()) {
    qdot.setZero();
    return {Status::diverged, 1};
  }
  return {Status::ok, 1};
}

}  // namespace ikb
