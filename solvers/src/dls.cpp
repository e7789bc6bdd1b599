#include "ikb/solvers/dls.hpp"

#include "ikb/solvers/task_svd.hpp"

namespace ikb {

StepResult Dls::solve(const Problem& p, JointVec& qdot) {
  const TaskSvd svd(p.J);
  const bool near_singular = svd.sigma_min() < params_.threshold;
  // eq. 2 away from singularities, eq. 3 near them
  const double lambda2 = near_singular ? params_.lambda * params_.lambda : 0.0;
  svd.damped_solve(p.rdot, lambda2, qdot);
  if (!qdot.allFinite()) {
    qdot.setZero();
    return {Status::diverged, 1};
  }
  return {near_singular ? Status::degraded : Status::ok, 1};
}

}  // namespace ikb
