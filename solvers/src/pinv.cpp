#include "ikb/solvers/pinv.hpp"

#include <Eigen/SVD>

namespace ikb {

StepResult Pinv::solve(const Problem& p, JointVec& qdot) {
  if (!p.J.allFinite() || !p.rdot.allFinite()) {
    qdot.setZero();
    return {Status::diverged, 1};
  }
  // J = U Σ Vᵀ; full U (m × m) and V (7 × 7) because thin factors need a dynamic column count.
  const Eigen::JacobiSVD<TaskJacobian> svd(p.J, Eigen::ComputeFullU | Eigen::ComputeFullV);
  const auto& s = svd.singularValues();  // descending, min(m, 7) = m of them
  const double keep_above = params_.rank_tol * (s.size() > 0 ? s(0) : 0.0);
  // eq. 2: θ̇ = J⁺ṙ = Σ_{σᵢ kept} vᵢ uᵢᵀṙ / σᵢ
  TaskVec c = svd.matrixU().transpose() * p.rdot;
  bool cut = false;
  for (int i = 0; i < c.size(); ++i) {
    if (s(i) > 0.0 && s(i) >= keep_above) {
      c(i) /= s(i);
    } else {
      c(i) = 0.0;
      cut = true;
    }
  }
  qdot.noalias() = svd.matrixV().leftCols(c.size()) * c;
  if (!qdot.allFinite()) {
    qdot.setZero();
    return {Status::diverged, 1};
  }
  return {cut ? Status::degraded : Status::ok, 1};
}

}  // namespace ikb
