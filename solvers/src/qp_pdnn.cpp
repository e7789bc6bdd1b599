#include "ikb/solvers/qp_pdnn.hpp"

namespace ikb {
namespace {

// Right-hand side of eq. 17 for any matrix types: fixed-size ones in the hot loop (m = 3, 6),
// the dynamic-with-maximum ones for the public rhs().
template <class JacT, class TaskT>
void network_rhs(const JointMat& H, const JacT& J, const JointVec& lower, const JointVec& upper,
                 const TaskT& rdot, double gamma, double B, const JointVec& x, const TaskT& y,
                 JointVec& dx, TaskT& dy) {
  // Mu + q with M = [H −Jᵀ; J 0] (eq. 13), q = (0, −ṙ) (eq. 14)
  const JointVec g1 = H * x - J.transpose() * y;
  const TaskT g2 = J * x - rdot;
  // e = P_Ω(u − (Mu + q)) − u, P_Ω of eqs. 15-16 with Ω = [ξ⁻, ξ⁺] × [−B, B] (eq. 12)
  const JointVec e1 = (x - g1).cwiseMax(lower).cwiseMin(upper) - x;
  const TaskT e2 = (y - g2).cwiseMax(-B).cwiseMin(B) - y;
  // u̇ = γ (I + Mᵀ) e with Mᵀ = [Hᵀ Jᵀ; −J 0] (eq. 17)
  dx.noalias() = gamma * (e1 + H.transpose() * e1 + J.transpose() * e2);
  dy.noalias() = gamma * (e2 - J * e1);
}

}  // namespace

QpPdnn::QpPdnn(const PdnnParams& params) : params_(params) { reset(); }

void QpPdnn::reset() {
  x_.setZero();
  y_.resize(0);
}

void QpPdnn::rhs(const Problem& p, const JointVec& x, const TaskVec& y, JointVec& dx,
                 TaskVec& dy) const {
  dy.resize(y.size());
  network_rhs(p.H, p.J, p.lower, p.upper, p.rdot, params_.gamma, params_.dual_bound, x, y, dx, dy);
}

template <int M>
void QpPdnn::integrate(const Problem& p) {
  using Task = Eigen::Matrix<double, M, 1>;
  const Eigen::Matrix<double, M, kDof> J = p.J;
  const Task rdot = p.rdot;
  Task y = y_;
  const double h = p.dt, g = params_.gamma, B = params_.dual_bound;
  auto f = [&](const JointVec& xs, const Task& ys, JointVec& dx, Task& dy) {
    network_rhs(p.H, J, p.lower, p.upper, rdot, g, B, xs, ys, dx, dy);
  };
  JointVec dx;
  Task dy;
  for (int it = 0; it < params_.iterations; ++it) {
    if (params_.integrator == Integrator::euler) {
      f(x_, y, dx, dy);  // eq. 19: u(t + Δt) = u(t) + Δt u̇(t)
      x_ += h * dx;
      y += h * dy;
    } else {  // classic Runge-Kutta 4 on eq. 17
      JointVec k2x, k3x, k4x;
      Task k2y, k3y, k4y;
      f(x_, y, dx, dy);
      f(x_ + 0.5 * h * dx, y + 0.5 * h * dy, k2x, k2y);
      f(x_ + 0.5 * h * k2x, y + 0.5 * h * k2y, k3x, k3y);
      f(x_ + h * k3x, y + h * k3y, k4x, k4y);
      x_ += (h / 6.0) * (dx + 2.0 * k2x + 2.0 * k3x + k4x);
      y += (h / 6.0) * (dy + 2.0 * k2y + 2.0 * k3y + k4y);
    }
  }
  y_ = y;
}

StepResult QpPdnn::solve(const Problem& p, JointVec& qdot) {
  const int m = p.task_dim();
  if (y_.size() != m) y_.setZero(m);
  switch (m) {  // fixed sizes for the tasks in use; each has its own unrolled loop
    case 3: integrate<3>(p); break;
    case 6: integrate<6>(p); break;
    case 1: integrate<1>(p); break;
    case 2: integrate<2>(p); break;
    case 4: integrate<4>(p); break;
    case 5: integrate<5>(p); break;
    default: break;
  }
  if (!x_.allFinite() || !y_.allFinite()) return {Status::diverged, params_.iterations};
  qdot = x_.cwiseMax(p.lower).cwiseMin(p.upper);
  return {Status::ok, params_.iterations};
}

}  // namespace ikb
