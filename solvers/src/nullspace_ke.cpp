#include "ikb/solvers/nullspace_ke.hpp"

#include <Eigen/SVD>

namespace ikb {

StepResult NullspaceKe::solve(const Problem& p, JointVec& qdot) {
  if (!p.J.allFinite() || !p.rdot.allFinite()) {
    qdot.setZero();
    return {Status::diverged, 1};
  }
  const Eigen::JacobiSVD<TaskJacobian> svd(p.J, Eigen::ComputeFullU | Eigen::ComputeFullV);
  const auto& s = svd.singularValues();
  const auto& V = svd.matrixV();
  const double keep_above = kRankTol * (s.size() > 0 ? s(0) : 0.0);
  TaskVec c = svd.matrixU().transpose() * p.rdot;
  int rank = 0;  // the kept σᵢ are the leading ones (descending order)
  for (int i = 0; i < c.size(); ++i) {
    if (s(i) > 0.0 && s(i) >= keep_above) {
      c(i) /= s(i);
      rank = i + 1;
    } else {
      c(i) = 0.0;
    }
  }
  // eq. 2: θ̇₀ = J⁺ṙ
  const JointVec qdot0 = V.leftCols(c.size()) * c;
  // ref. [4]: θ̇ = θ̇₀ − k (I − J⁺J) ∇(½θ̇ᵀHθ̇)|θ̇₀, with I − J⁺J = V₀V₀ᵀ, V₀ the columns of V past
  // the rank (orthogonal to the rows of J up to the cut σᵢ).
  JointVec z = V.transpose() * (p.H * qdot0);  // the gradient Hθ̇₀ in the basis V
  z.head(rank).setZero();                       // keep its null-space components only
  qdot.noalias() = qdot0 - params_.gain * (V * z);
  if (!qdot.allFinite()) {
    qdot.setZero();
    return {Status::diverged, 1};
  }
  return {rank < c.size() ? Status::degraded : Status::ok, 1};
}

}  // namespace ikb
