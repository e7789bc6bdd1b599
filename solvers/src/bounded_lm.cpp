#include "ikb/solvers/bounded_lm.hpp"

#include <Eigen/Cholesky>
#include <cmath>

namespace ikb {

void BoundedLm::step(const PoseQuery& q, const JointVec& theta, const Eigen::Matrix<double, 6, 1>& e, double lambda,
                     JointVec& theta_new) const {
  const int n = static_cast<int>(theta.size());
  std::array<bool, kMaxDof> fixed{};
  PoseJacobian JF = J_;
  Eigen::Matrix<double, 6, 1> r = e;  // the error left for the free joints
  theta_new = theta;
  for (int pass = 0; pass < n; ++pass) {
    Eigen::Matrix<double, 6, 6> A = JF * JF.transpose();
    A.diagonal().array() += lambda;
    const Eigen::Matrix<double, 6, 1> y = A.ldlt().solve(r);
    JointVec d = JF.transpose() * y;
    bool clipped = false;
    for (int i = 0; i < n; ++i) {
      if (fixed[static_cast<std::size_t>(i)]) continue;
      const double to = theta(i) + d(i);
      const double bound = to < q.lower(i) ? q.lower(i) : to > q.upper(i) ? q.upper(i) : to;
      if (bound == to) continue;
      // on its limit: fixed there, its share of the step taken out of the error
      fixed[static_cast<std::size_t>(i)] = true;
      clipped = true;
      theta_new(i) = bound;
      r -= J_.col(i) * (bound - theta(i));
      JF.col(i).setZero();
    }
    if (!clipped) {
      for (int i = 0; i < n; ++i)
        if (!fixed[static_cast<std::size_t>(i)]) theta_new(i) = theta(i) + d(i);
      return;
    }
  }
  // every pass fixed another joint: the free ones take the last unclipped share (none remain)
}

PoseOutcome BoundedLm::solve(const PoseQuery& q, JointVec& theta) {
  PoseOutcome out;
  std::uint64_t rng = q.seed_rng;
  theta = q.seed.cwiseMax(q.lower).cwiseMin(q.upper);
  JointVec trial;
  for (;;) {
    Frame F = q.chain->jacobian(theta, J_);
    Eigen::Matrix<double, 6, 1> e = pose_error(F, q.target);
    double err = e.squaredNorm(), mu = 1.0;
    for (int it = 0; it < params_.attempt_iterations && mu <= 1e8; ++it) {
      if (q.tolerance.met(e)) {
        out.converged = true;
        return out;
      }
      if (out.iterations >= q.max_iterations || PoseClock::now() >= q.deadline) return out;
      ++out.iterations;
      step(q, theta, e, mu * (err + params_.lambda_min), trial);
      const Frame Fn = q.chain->jacobian(trial, J_new_);
      const Eigen::Matrix<double, 6, 1> en = pose_error(Fn, q.target);
      const double err_new = en.squaredNorm();
      if (err_new < err) {  // accepted
        theta = trial;
        J_.swap(J_new_);
        e = en;
        err = err_new;
        mu = std::max(mu * 0.5, 1e-3);
      } else {
        mu *= 10;
      }
    }
    if (q.tolerance.met(e)) {
      out.converged = true;
      return out;
    }
    if (!params_.restarts || out.iterations >= q.max_iterations || PoseClock::now() >= q.deadline) return out;
    random_posture(q.lower, q.upper, rng, theta);
    ++out.restarts;
  }
}

const PositionSolverEntry& bounded_lm_entry() {
  static const BoundedLmParams d;
  static const PositionSolverEntry e{
      .name = "bounded-lm",
      .description = "Levenberg-Marquardt on the 6-D pose error, joint limits as bounds (active set), random restarts",
      .section = "",
      .params = {number_param("lambda_min", d.lambda_min, "m^2", "damping floor of λ = μ(‖e‖² + λ_min)", above(0)),
                 integer_param("attempt_iterations", d.attempt_iterations, "", "steps of one attempt before a random restart",
                               at_least(1).at_most(100000)),
                 boolean_param("restarts", d.restarts, "restart from random postures (false: one attempt from the seed)")},
      .make = [](const ParamSet& ps, const SolverContext&) -> std::unique_ptr<PositionSolver> {
        return std::make_unique<BoundedLm>(BoundedLmParams{ps.number("lambda_min"),
                                                           static_cast<int>(ps.integer("attempt_iterations")),
                                                           ps.boolean("restarts")});
      }};
  return e;
}

}  // namespace ikb
