#pragma once
// The velocity-level IK problem of one control step (paper eqs. 5, 6, 9):
//   min ½ θ̇ᵀ H θ̇   s.t.   J θ̇ = ṙ,   ξ⁻ ≤ θ̇ ≤ ξ⁺.
// Built by the caller (the scenario runner, a test, a benchmark); solvers only read it.
#include "ikb/solvers/types.hpp"

namespace ikb {

struct Problem {
  TaskJacobian J;     // m × n task Jacobian at θ (eq. 1)
  TaskVec rdot;       // commanded task velocity ṙ (eq. 30)
  JointVec lower;     // ξ⁻ (eq. 10)
  JointVec upper;     // ξ⁺ (eq. 10)
  JointMat H = JointMat::Identity();  // weight of the kinetic energy (eq. 5)
  double dt = 1e-3;   // control period Δt, s

  int task_dim() const { return static_cast<int>(J.rows()); }
};

}  // namespace ikb
