#pragma once
// Singular values and left singular vectors of an m × n task Jacobian through the symmetric
// eigen-decomposition of JJᵀ = U Σ² Uᵀ (m ≤ 6, fixed-size, no heap). Shared by the
// pseudo-inverse family: θ̇ = Jᵀ U diag(wᵢ) Uᵀ ṙ with wᵢ = 1/(σᵢ² + λ²) equals
// Σ σᵢ/(σᵢ² + λ²) vᵢuᵢᵀ ṙ, the damped pseudo-inverse (λ = 0: J⁺ṙ, eq. 2).
// The position task (m = 3) is decomposed as a fixed 3 × 3 matrix (the same tridiagonal QR
// algorithm as the dynamic-size solver, unrolled: ~3× fewer instructions, equal to rounding).
#include <Eigen/Eigenvalues>

#include "ikb/core/types.hpp"

namespace ikb {

class TaskSvd {
 public:
  explicit TaskSvd(const TaskJacobian& J) : J_(J) {
    if (J.rows() == 3) {
      const Eigen::Matrix3d A = J * J.transpose();
      const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(A);
      values_ = eig.eigenvalues();
      U_ = eig.eigenvectors();
    } else {
      const Eigen::SelfAdjointEigenSolver<TaskMat> eig(J * J.transpose());
      values_ = eig.eigenvalues();
      U_ = eig.eigenvectors();
    }
  }

  // Singular values σᵢ, ascending.
  TaskVec sigma() const { return values_.cwiseMax(0.0).cwiseSqrt(); }
  double sigma_min() const { return std::sqrt(std::max(values_(0), 0.0)); }

  // θ̇ = Jᵀ U diag(1/(σᵢ² + λ²)) Uᵀ ṙ; directions with σᵢ² + λ² == 0 get weight 0.
  void damped_solve(const TaskVec& rdot, double lambda2, JointVec& qdot) const {
    TaskVec c = U_.transpose() * rdot;
    for (int i = 0; i < c.size(); ++i) {
      const double s2 = std::max(values_(i), 0.0) + lambda2;
      c(i) = s2 > 0.0 ? c(i) / s2 : 0.0;
    }
    qdot.noalias() = J_.transpose() * (U_ * c);
  }

 private:
  const TaskJacobian& J_;
  TaskVec values_;  // σᵢ², ascending
  TaskMat U_;       // uᵢ, by column
};

}  // namespace ikb
