#include "ikb/solvers/qp_pdnn.hpp"

namespace ikb {

QpPdnn::QpPdnn(const PdnnParams& params) : params_(params) { reset(); }

void QpPdnn::reset() {
  x_.setZero();
  y_.resize(0);
}

void QpPdnn::rhs(const Problem& p, const JointVec& x, const TaskVec& y, JointVec& dx,
                 TaskVec& dy) const {
  const double B = params_.dual_bound;
  // Mu + q with M = [H −Jᵀ; J 0] (eq. 13), q = (0, −ṙ) (eq. 14)
  const JointVec g1 = p.H * x - p.J.transpose() * y;
  const TaskVec g2 = p.J * x - p.rdot;
  // e = P_Ω(u − (Mu + q)) − u, P_Ω of eqs. 15-16 with Ω = [ξ⁻, ξ⁺] × [−B, B] (eq. 12)
  const JointVec e1 = (x - g1).cwiseMax(p.lower).cwiseMin(p.upper) - x;
  const TaskVec e2 = (y - g2).cwiseMax(-B).cwiseMin(B) - y;
  // u̇ = γ (I + Mᵀ) e with Mᵀ = [Hᵀ Jᵀ; −J 0] (eq. 17)
  dx.noalias() = params_.gamma * (e1 + p.H.transpose() * e1 + p.J.transpose() * e2);
  dy.noalias() = params_.gamma * (e2 - p.J * e1);
}

StepResult QpPdnn::solve(const Problem& p, JointVec& qdot) {
  const int m = p.task_dim();
  if (y_.size() != m) y_.setZero(m);
  const double h = p.dt;
  JointVec dx;
  TaskVec dy(m);
  for (int it = 0; it < params_.iterations; ++it) {
    if (params_.integrator == Integrator::euler) {
      rhs(p, x_, y_, dx, dy);  // eq. 19: u(t + Δt) = u(t) + Δt u̇(t)
      x_ += h * dx;
      y_ += h * dy;
    } else {
      JointVec k1x, k2x, k3x, k4x;
      TaskVec k1y(m), k2y(m), k3y(m), k4y(m);
      rhs(p, x_, y_, k1x, k1y);
      rhs(p, x_ + 0.5 * h * k1x, y_ + 0.5 * h * k1y, k2x, k2y);
      rhs(p, x_ + 0.5 * h * k2x, y_ + 0.5 * h * k2y, k3x, k3y);
      rhs(p, x_ + h * k3x, y_ + h * k3y, k4x, k4y);
      x_ += (h / 6.0) * (k1x + 2.0 * k2x + 2.0 * k3x + k4x);
      y_ += (h / 6.0) * (k1y + 2.0 * k2y + 2.0 * k3y + k4y);
    }
  }
  if (!x_.allFinite() || !y_.allFinite()) return {Status::diverged, params_.iterations};
  qdot = x_.cwiseMax(p.lower).cwiseMin(p.upper);
  return {Status::ok, params_.iterations};
}

}  // namespace ikb
