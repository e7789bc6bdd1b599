#pragma once
// Any velocity Solver as a position solver: the control loop run on a fixed target. Each
// iteration builds the Problem of eqs. 5-10 at θ with the 6-D pose error e as the task,
// ṙ = gain·e (eq. 30 with ṙ_d = 0), ξ± = eq. 10 with the step cap (|Δθᵢ| ≤ step_cap per
// iteration) in place of μp, H = I, and integrates θ ← θ + dt·θ̇ (eq. 32), clamped at the limits.
// gain·dt = 1 makes an exact solver's step a Gauss-Newton step on the pose. Stops on the
// tolerance, the deadline or max_iterations; no restarts. Allocates nothing in solve().
#include <memory>

#include "ikb/solvers/position_solver.hpp"
#include "ikb/solvers/problem.hpp"

namespace ikb {

struct VelocityDriverParams {
  double dt = 1e-3;      // s, the control period the velocity solver is given
  double gain = 1000.0;  // 1/s, ṙ = gain·e (gain·dt = 1: a full step)
  double step_cap = 0.5; // rad, the largest |Δθᵢ| of one iteration
};

class VelocityDriver final : public PositionSolver {
 public:
  VelocityDriver(std::unique_ptr<Solver> solver, const VelocityDriverParams& params);
  std::string_view name() const override { return solver_->name(); }
  PoseOutcome solve(const PoseQuery& q, JointVec& theta) override;

 private:
  std::unique_ptr<Solver> solver_;
  VelocityDriverParams params_;
  Problem problem_;
  PoseJacobian J_;
  JointVec qdot_;
};

}  // namespace ikb
