#pragma once
// The minimum-norm θ̇ = J⁺ṙ (SVD, σ < 1e-6 σ_max cut) that the test plug-ins' solvers compute
// when they are not breaking their contract.
#include <Eigen/SVD>

#include "ikb/solvers/plugin.hpp"

namespace ikb_test {

// Whether J has lost rank (σ_min < 1e-6 σ_max).
inline bool min_norm(const ikb::Problem& p, ikb::JointVec& qdot, double scale = 1.0) {
  Eigen::JacobiSVD<ikb::TaskJacobian> svd(p.J, Eigen::ComputeFullU | Eigen::ComputeFullV);
  svd.setThreshold(1e-6);
  const auto& s = svd.singularValues();
  qdot = scale * svd.solve(p.rdot);
  return s(s.size() - 1) < 1e-6 * s(0);
}

}  // namespace ikb_test
