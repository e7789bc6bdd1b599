#include "ikb/solvers/bounds.hpp"

namespace ikb {

void velocity_bounds(const JointVec& theta, const JointLimits& limits, double mu_p,
                     JointVec& lower, JointVec& upper) {
  const JointVec& v = limits.velocity;
  // eq. 10. Inside the limits the outer clamps change nothing (μp(θ⁻ − θ) ≤ 0 ≤ θ̇⁺ and
  // μp(θ⁺ − θ) ≥ 0 ≥ θ̇⁻); beyond one they keep the restoring velocity within ±θ̇⁺.
  lower = (mu_p * (limits.lower - theta)).cwiseMax(-v).cwiseMin(v);
  upper = (mu_p * (limits.upper - theta)).cwiseMin(v).cwiseMax(-v);
  lower = lower.cwiseMin(upper);
}

}  // namespace ikb
