#include "ikb/solvers/pinv.hpp"

#include "svd_pinv.hpp"

namespace ikb {

StepResult Pinv::solve(const Problem& p, JointVec& qdot) {
  if (!p.J.allFinite() || !p.rdot.allFinite()) {
    qdot.setZero();
    return {Status::diverged, 1};
  }
  const SvdPseudoInverse pinv(p.J, params_.rank_tol);
  pinv.solve(p.rdot, qdot);  // eq. 2
  if (!qdot.allFinite()) {
    qdot.setZero();
    return {Status::diverged, 1};
  }
  return {pinv.cut() ? Status::degraded : Status::ok, 1};
}

}  // namespace ikb
