#pragma once
// KKT residual of the velocity QP (eqs. 5, 6, 9): min ½θ̇ᵀHθ̇ s.t. Jθ̇ = ṙ, ξ⁻ ≤ θ̇ ≤ ξ⁺.
#include <algorithm>
#include <cmath>

#include "ikb/solvers/problem.hpp"

namespace ikb::contract {

// At (θ̇, λ), λ the multiplier of the equality (Lagrangian ½θ̇ᵀHθ̇ − λᵀ(Jθ̇ − ṙ)): the largest
// violation of the equality, of the bounds, and of stationarity g = Hθ̇ − Jᵀλ = μ⁻ − μ⁺ (0 on
// free joints, ≥ 0 at ξ⁻, ≤ 0 at ξ⁺).
inline double kkt_residual(const Problem& p, const JointVec& x, const TaskVec& lambda) {
  double r = (p.J * x - p.rdot).cwiseAbs().maxCoeff();
  r = std::max(r, (p.lower - x).cwiseMax(0.0).maxCoeff());
  r = std::max(r, (x - p.upper).cwiseMax(0.0).maxCoeff());
  const JointVec g = p.H * x - p.J.transpose() * lambda;
  const double tol = 1e-9;
  for (int i = 0; i < p.dof(); ++i) {
    if (x(i) <= p.lower(i) + tol) r = std::max(r, -g(i));
    else if (x(i) >= p.upper(i) - tol) r = std::max(r, g(i));
    else r = std::max(r, std::abs(g(i)));
  }
  return r;
}

}  // namespace ikb::contract
