#include "ikb/solvers/qp_pdnn.hpp"

#include <memory>

#include "ikb/solvers/solver_entry.hpp"

namespace ikb {
namespace {

// Right-hand side of eq. 17 for any matrix types: fixed-size ones in the hot loop (m = 1..6,
// n = 6 or 7), the dynamic-with-maximum ones for other n and for the public rhs().
template <class HT, class JacT, class BoundT, class JointT, class TaskT>
void network_rhs(const HT& H, const JacT& J, const BoundT& lower, const BoundT& upper,
                 const TaskT& rdot, double gamma, double B, const JointT& x, const TaskT& y,
                 JointT& dx, TaskT& dy) {
  // Mu + q with M = [H −Jᵀ; J 0] (eq. 13), q = (0, −ṙ) (eq. 14)
  const JointT g1 = H * x - J.transpose() * y;
  const TaskT g2 = J * x - rdot;
  // e = P_Ω(u − (Mu + q)) − u, P_Ω of eqs. 15-16 with Ω = [ξ⁻, ξ⁺] × [−B, B] (eq. 12)
  const JointT e1 = (x - g1).cwiseMax(lower).cwiseMin(upper) - x;
  const TaskT e2 = (y - g2).cwiseMax(-B).cwiseMin(B) - y;
  // u̇ = γ (I + Mᵀ) e with Mᵀ = [Hᵀ Jᵀ; −J 0] (eq. 17)
  dx.noalias() = gamma * (e1 + H.transpose() * e1 + J.transpose() * e2);
  dy.noalias() = gamma * (e2 - J * e1);
}

}  // namespace

QpPdnn::QpPdnn(const PdnnParams& params) : params_(params) { reset(); }

void QpPdnn::reset() {
  x_.resize(0);
  y_.resize(0);
}

void QpPdnn::rhs(const Problem& p, const JointVec& x, const TaskVec& y, JointVec& dx,
                 TaskVec& dy) const {
  dx.resize(x.size());
  dy.resize(y.size());
  network_rhs(p.H, p.J, p.lower, p.upper, p.rdot, params_.gamma, params_.dual_bound, x, y, dx, dy);
}

template <int M, int N>
bool QpPdnn::integrate(const Problem& p, JointVec& qdot) {
  using Task = Eigen::Matrix<double, M, 1>;
  constexpr int kN = N == Eigen::Dynamic ? kMaxDof : N;  // storage
  using Joint = Eigen::Matrix<double, N, 1, Eigen::ColMajor, kN, 1>;
  using JointM = Eigen::Matrix<double, N, N, Eigen::ColMajor, kN, kN>;
  using JacM = Eigen::Matrix<double, M, N, M == 1 ? Eigen::RowMajor : Eigen::ColMajor, M, kN>;
  // views of the problem with the sizes fixed at compile time (no copies)
  const int n = p.dof();
  const Eigen::Map<const JacM> J(p.J.data(), M, n);
  const Eigen::Map<const JointM> H(p.H.data(), n, n);
  const Eigen::Map<const Joint> lower(p.lower.data(), n), upper(p.upper.data(), n);
  const Task rdot = p.rdot;
  Joint x = Eigen::Map<const Joint>(x_.data(), n);
  Task y = y_;
  const double h = p.dt, g = params_.gamma, B = params_.dual_bound;
  auto f = [&](const Joint& xs, const Task& ys, Joint& dx, Task& dy) {
    network_rhs(H, J, lower, upper, rdot, g, B, xs, ys, dx, dy);
  };
  Joint dx;
  Task dy;
  for (int it = 0; it < params_.iterations; ++it) {
    if (params_.integrator == Integrator::euler) {
      f(x, y, dx, dy);  // eq. 19: u(t + Δt) = u(t) + Δt u̇(t)
      x += h * dx;
      y += h * dy;
    } else {  // classic Runge-Kutta 4 on eq. 17
      Joint k2x, k3x, k4x;
      Task k2y, k3y, k4y;
      f(x, y, dx, dy);
      f(x + 0.5 * h * dx, y + 0.5 * h * dy, k2x, k2y);
      f(x + 0.5 * h * k2x, y + 0.5 * h * k2y, k3x, k3y);
      f(x + h * k3x, y + h * k3y, k4x, k4y);
      x += (h / 6.0) * (dx + 2.0 * k2x + 2.0 * k3x + k4x);
      y += (h / 6.0) * (dy + 2.0 * k2y + 2.0 * k3y + k4y);
    }
  }
  Eigen::Map<Joint>(x_.data(), n) = x;
  y_ = y;
  if (!x.allFinite() || !y.allFinite()) return false;
  qdot.resize(n);
  Eigen::Map<Joint>(qdot.data(), n) = x.cwiseMax(lower).cwiseMin(upper);
  return true;
}

template <int N>
bool QpPdnn::integrate_task(const Problem& p, int m, JointVec& qdot) {
  switch (m) {  // fixed sizes for the tasks in use
    case 3: return integrate<3, N>(p, qdot);
    case 6: return integrate<6, N>(p, qdot);
    case 1: return integrate<1, N>(p, qdot);
    case 2: return integrate<2, N>(p, qdot);
    case 4: return integrate<4, N>(p, qdot);
    case 5: return integrate<5, N>(p, qdot);
    default: return false;
  }
}

StepResult QpPdnn::solve(const Problem& p, JointVec& qdot) {
  const int m = p.task_dim(), n = p.dof();
  if (y_.size() != m) y_.setZero(m);
  if (x_.size() != n) x_.setZero(n);
  bool finite = false;
  switch (n) {  // fixed sizes for the common arms, each with its own unrolled loop
    case 7: finite = integrate_task<7>(p, m, qdot); break;
    case 6: finite = integrate_task<6>(p, m, qdot); break;
    default: finite = integrate_task<Eigen::Dynamic>(p, m, qdot); break;
  }
  if (!finite) return {Status::diverged, params_.iterations};
  return {Status::ok, params_.iterations};
}

const SolverEntry& qp_pdnn_entry() {
  static const PdnnParams d;
  static const SolverEntry e{
      "qp-pdnn", "min-kinetic-energy QP by Zhang's primal-dual neural network (eqs. 11-19)",
      /*takes_bounds=*/true, SolverKind::exact, /*solves_qp=*/true, "",
      {number_param("gamma", d.gamma, "1/s", "network gain γ of eq. 17", 0, true),
       integer_param("iterations", d.iterations, 1, 100000, "", "network integration steps of length Δt per control step"),
       choice_param("integrator", "euler", {"euler", "rk4"}, "eq. 19 (forward Euler, the paper) or classic Runge-Kutta 4"),
       number_param("dual_bound", d.dual_bound, "", "bound ṙ⁺ of the dual variables in Ω (eq. 12)", 0, true)},
      [](const ParamSet& ps, const SolverContext&) -> std::unique_ptr<Solver> {
        PdnnParams p;
        p.gamma = ps.number("gamma");
        p.iterations = static_cast<int>(ps.integer("iterations"));
        p.integrator = ps.text("integrator") == "rk4" ? Integrator::rk4 : Integrator::euler;
        p.dual_bound = ps.number("dual_bound");
        return std::make_unique<QpPdnn>(p);
      },
      /*check=*/nullptr,
      /*settle_calls=*/100000};  // 100 s of network time at Δt = 1 ms: the fixed point
  return e;
}

}  // namespace ikb
