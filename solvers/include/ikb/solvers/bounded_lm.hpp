#pragma once
// bounded-lm: ikbench's own position IK for the pose-reaching benchmark. Levenberg-Marquardt on
// the 6-D pose error e (pose_error) with the joint limits as bounds, and random restarts:
//   step   Δθ_F = J_Fᵀ (J_F J_Fᵀ + λ I)⁻¹ e,  λ = μ (‖e‖² + λ_min)  (the error-damped LM of
//          Sugihara 2011, with μ adapted as in Levenberg-Marquardt: ÷2 on a step that lowers
//          ‖e‖, ×10 and retry on one that does not);
//   bounds F = the free joints: a joint that the step would carry past a limit is set on that
//          limit and its column leaves J_F; the rest is solved again against e − J Δθ_fixed
//          (at most n passes: an active-set projection of eq. 10's box at the position level);
//   restart from a posture drawn uniformly within the limits when an attempt has taken
//          `attempt_iterations` steps or μ has grown past 1e8 (a local minimum or a limit
//          face that traps it), until the tolerance, the deadline or max_iterations.
// Restart postures come from the query's seed_rng, so results do not depend on threads.
// 6 × 6 LDLᵀ per pass; everything fixed-size or sized once: solve() allocates nothing.
#include "ikb/solvers/position_solver.hpp"

namespace ikb {

struct BoundedLmParams {
  double lambda_min = 1e-6;    // m², the damping floor λ_min
  int attempt_iterations = 40; // steps of one attempt before a restart
  bool restarts = true;        // false: one attempt from the seed
};

class BoundedLm final : public PositionSolver {
 public:
  explicit BoundedLm(const BoundedLmParams& params) : params_(params) {}
  std::string_view name() const override { return "bounded-lm"; }
  PoseOutcome solve(const PoseQuery& q, JointVec& theta) override;

 private:
  // The bounded step from θ for error e and Jacobian J at damping λ, into theta_new.
  void step(const PoseQuery& q, const JointVec& theta, const Eigen::Matrix<double, 6, 1>& e, double lambda,
            JointVec& theta_new) const;

  BoundedLmParams params_;
  PoseJacobian J_, J_new_;
};

const PositionSolverEntry& bounded_lm_entry();

}  // namespace ikb
