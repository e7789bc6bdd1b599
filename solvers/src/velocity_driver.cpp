#include "ikb/solvers/velocity_driver.hpp"

#include <cmath>

namespace ikb {

VelocityDriver::VelocityDriver(std::unique_ptr<Solver> solver, const VelocityDriverParams& params)
    : solver_(std::move(solver)), params_(params) {}

PoseOutcome VelocityDriver::solve(const PoseQuery& q, JointVec& theta) {
  const int n = q.chain->dof();
  if (problem_.dof() != n) problem_ = Problem(n, 6);
  solver_->reset();
  PoseOutcome out;
  theta = q.seed;
  const double dt = params_.dt, cap = params_.step_cap / dt;
  problem_.dt = dt;
  problem_.q_lower = q.lower.cwiseMax(-1e10);  // Problem's "no limit"
  problem_.q_upper = q.upper.cwiseMin(1e10);
  while (out.iterations < q.max_iterations) {
    const Frame F = q.chain->jacobian(theta, J_);
    const Eigen::Matrix<double, 6, 1> e = pose_error(F, q.target);
    if (q.tolerance.met(e)) {
      out.converged = true;
      return out;
    }
    if (PoseClock::now() >= q.deadline) return out;
    problem_.J = J_;
    problem_.rdot = params_.gain * e;
    problem_.theta = theta;
    // eq. 10 with the step cap in place of μp(θ± − θ): ξ± = clip((θ± − θ)/Δt, ±cap)
    problem_.lower = ((q.lower - theta) / dt).cwiseMax(-cap).cwiseMin(0.0);
    problem_.upper = ((q.upper - theta) / dt).cwiseMin(cap).cwiseMax(0.0);
    const StepResult r = solver_->solve(problem_, qdot_);
    ++out.iterations;
    if (r.status == Status::diverged || qdot_.size() != n || !qdot_.allFinite()) return out;
    theta = (theta + dt * qdot_.cwiseMax(-cap).cwiseMin(cap)).cwiseMax(q.lower).cwiseMin(q.upper);
  }
  return out;
}

}  // namespace ikb
