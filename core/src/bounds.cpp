#include "ikb/core/bounds.hpp"

#include <algorithm>

namespace ikb {

void velocity_bounds(const JointVec& theta, const JointLimits& limits, double mu_p,
                     JointVec& lower, JointVec& upper) {
  // eq. 10. Inside the limits the outer clamps change nothing (μp(θ⁻ − θ) ≤ 0 ≤ θ̇⁺ and
  // μp(θ⁺ − θ) ≥ 0 ≥ θ̇⁻); beyond one they keep the restoring velocity within ±θ̇⁺.
  // A plain loop: the same operations per joint as the Eigen expressions, without their cost.
  const int n = static_cast<int>(theta.size());
  lower.resize(n);
  upper.resize(n);
  const double *q = theta.data(), *v = limits.velocity.data(), *ql = limits.lower.data(),
               *qu = limits.upper.data();
  double *lo = lower.data(), *up = upper.data();
  for (int i = 0; i < n; ++i) {
    const double l = std::min(std::max(mu_p * (ql[i] - q[i]), -v[i]), v[i]);
    const double u = std::max(std::min(mu_p * (qu[i] - q[i]), v[i]), -v[i]);
    lo[i] = std::min(l, u);
    up[i] = u;
  }
}

}  // namespace ikb

namespace ikb {

void acceleration_bounds(const JointVec& theta, const JointVec& qdot, const JointLimits& limits,
                         const JointVec& accel_limit, double mu_p, double eta_p, double mu_v,
                         JointVec& lower, JointVec& upper) {
  const JointVec& a = accel_limit;
  // eq. 26
  lower = (mu_p * (eta_p * limits.lower - theta))
              .cwiseMax(mu_v * (-limits.velocity - qdot))
              .cwiseMax(-a)
              .cwiseMin(a);
  upper = (mu_p * (eta_p * limits.upper - theta))
              .cwiseMin(mu_v * (limits.velocity - qdot))
              .cwiseMin(a)
              .cwiseMax(-a);
  lower = lower.cwiseMin(upper);
}

}  // namespace ikb
