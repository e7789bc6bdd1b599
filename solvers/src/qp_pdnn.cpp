#include "ikb/solvers/qp_pdnn.hpp"

#include <algorithm>
#include <bit>
#include <cstdint>
#include <memory>
#if defined(__SSE2__)
#include <emmintrin.h>
#endif

#include "ikb/solvers/solver_entry.hpp"

namespace ikb {
namespace {

// Right-hand side of eq. 17 for any matrix types: fixed-size ones in the hot loop (m = 1..6,
// n = 6 or 7), the dynamic-with-maximum ones for other n and for the public rhs(). H and Hᵀ
// are given apart: a diagonal H (the paper's weighting) comes as its diagonal.
template <class HT, class HtT, class JacT, class BoundT, class JointT, class TaskT>
void network_rhs(const HT& H, const HtT& Ht, const JacT& J, const BoundT& lower, const BoundT& upper,
                 const TaskT& rdot, double gamma, double B, const JointT& x, const TaskT& y,
                 JointT& dx, TaskT& dy) {
  // Mu + q with M = [H −Jᵀ; J 0] (eq. 13), q = (0, −ṙ) (eq. 14)
  const JointT g1 = H * x - J.transpose() * y;
  const TaskT g2 = J * x - rdot;
  // e = P_Ω(u − (Mu + q)) − u, P_Ω of eqs. 15-16 with Ω = [ξ⁻, ξ⁺] × [−B, B] (eq. 12)
  const JointT e1 = (x - g1).cwiseMax(lower).cwiseMin(upper) - x;
  const TaskT e2 = (y - g2).cwiseMax(-B).cwiseMin(B) - y;
  // u̇ = γ (I + Mᵀ) e with Mᵀ = [Hᵀ Jᵀ; −J 0] (eq. 17)
  dx.noalias() = gamma * (e1 + Ht * e1 + J.transpose() * e2);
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
  network_rhs(p.H, p.H.transpose(), p.J, p.lower, p.upper, p.rdot, params_.gamma, params_.dual_bound, x, y, dx, dy);
}

// Off-diagonal entries of H all exactly zero (checked along the n − 1 runs of n entries between
// consecutive diagonal entries of the column-major storage, OR-ed lane by lane so that a fixed n
// vectorises along the run).
template <int N>
bool is_diagonal(const JointMat& H) {
  const int n = N > 0 ? N : static_cast<int>(H.rows());
  const double* h = H.data();
  std::uint64_t lanes[N > 0 ? N : kMaxDof] = {};  // −0 counts as nonzero (then the dense path, same result)
  for (int c = 0; c + 1 < n; ++c)
    for (int k = 0; k < n; ++k) lanes[k] |= std::bit_cast<std::uint64_t>(h[c * (n + 1) + 1 + k]);
  std::uint64_t bits = 0;
  for (int k = 0; k < n; ++k) bits |= lanes[k];
  return bits == 0;
}

template <int M, int N>
bool QpPdnn::integrate(const Problem& p, JointVec& qdot) {
  return is_diagonal<N == Eigen::Dynamic ? 0 : N>(p.H) ? integrate_h<M, N, true>(p, qdot)
                                                       : integrate_h<M, N, false>(p, qdot);
}

// flatten: every Eigen kernel of the loop inlined into it (GCC otherwise leaves the fixed-size
// assignment loops and products out of line, a call and the operands through memory for each).
template <int M, int N, bool Diag>
__attribute__((flatten)) bool QpPdnn::integrate_h(const Problem& p, JointVec& qdot) {
  // The problem copied into fixed-size storage, joints zero-padded to an even count P so that
  // Eigen vectorises every joint-space operation in pairs (the padding stays 0: ξ± = 0, zero rows
  // and columns of H and J).
  constexpr int P = N == Eigen::Dynamic ? Eigen::Dynamic : (N + 1) / 2 * 2;
  constexpr int kP = N == Eigen::Dynamic ? kMaxDof : P;  // storage
  using Task = Eigen::Matrix<double, M, 1>;
  using Joint = Eigen::Matrix<double, P, 1, Eigen::ColMajor, kP, 1>;
  using JointM = Eigen::Matrix<double, P, P, Eigen::ColMajor, kP, kP>;
  using JacT = Eigen::Matrix<double, P, M, M == 1 ? Eigen::ColMajor : Eigen::ColMajor, kP, M>;  // Jᵀ
  const int n = N == Eigen::Dynamic ? p.dof() : N, np = N == Eigen::Dynamic ? n : P;
  JacT Jt;
  Joint lower, upper, x, hdiag;
  JointM Hfull;
  if constexpr (N == Eigen::Dynamic) {
    Jt.resize(np, M);
    lower.resize(np), upper.resize(np), x.resize(np), hdiag.resize(np);
    if (!Diag) Hfull.resize(np, np);
  }
  if constexpr (N != Eigen::Dynamic) {  // fixed-size copies: unrolled, vectorised where contiguous
    using Col = Eigen::Map<const Eigen::Matrix<double, N, 1>>;
    using Sq = Eigen::Map<const Eigen::Matrix<double, N, N>>;
#if defined(__SSE2__)
    // Jᵀ a pair of joints at a time, each packet made from two loads and stored whole, so that the
    // loop's packet loads are forwarded from the stores (scalar stores would stall them)
    const double* J = p.J.data();  // column-major m × n, leading dimension M
    for (int k = 0; k < M; ++k) {
      for (int i = 0; i + 1 < N; i += 2)
        _mm_store_pd(&Jt(i, k), _mm_loadh_pd(_mm_load_sd(J + i * M + k), J + (i + 1) * M + k));
      if constexpr (N % 2 == 1) _mm_store_pd(&Jt(N - 1, k), _mm_load_sd(J + (N - 1) * M + k));
    }
#else
    Jt.template topRows<N>() = Eigen::Map<const Eigen::Matrix<double, M, N>>(p.J.data()).transpose();
    Jt.template bottomRows<P - N>().setZero();
#endif
    lower.template head<N>() = Col(p.lower.data());
    upper.template head<N>() = Col(p.upper.data());
    x.template head<N>() = Col(x_.data());
    if constexpr (Diag) hdiag.template head<N>() = Sq(p.H.data()).diagonal();
    else Hfull.template topLeftCorner<N, N>() = Sq(p.H.data());
    if constexpr (P > N) {  // the padding (of Jᵀ: above)
      lower.template tail<P - N>().setZero();
      upper.template tail<P - N>().setZero();
      x.template tail<P - N>().setZero();
      if constexpr (Diag) {
        hdiag.template tail<P - N>().setZero();
      } else {
        Hfull.template bottomRows<P - N>().setZero();
        Hfull.template topRightCorner<N, P - N>().setZero();
      }
    }
  } else {
    for (int i = 0; i < n; ++i) {
      for (int k = 0; k < M; ++k) Jt(i, k) = p.J(k, i);
      lower(i) = p.lower(i);
      upper(i) = p.upper(i);
      x(i) = x_(i);
      if (Diag) hdiag(i) = p.H(i, i);
    }
    if constexpr (!Diag)
      for (int j = 0; j < n; ++j)
        for (int i = 0; i < n; ++i) Hfull(i, j) = p.H(i, j);
  }
  const Task rdot = p.rdot;
  Task y = y_;
  const double h = p.dt, g = params_.gamma, B = params_.dual_bound;
  auto f = [&](const Joint& xs, const Task& ys, Joint& dx, Task& dy) {
    if constexpr (Diag) network_rhs(hdiag.asDiagonal(), hdiag.asDiagonal(), Jt.transpose(), lower, upper, rdot, g, B, xs, ys, dx, dy);
    else network_rhs(Hfull, Hfull.transpose(), Jt.transpose(), lower, upper, rdot, g, B, xs, ys, dx, dy);
  };
  Joint dx(np);
  Task dy;
  for (int it = 0; it < params_.iterations; ++it) {
    if (params_.integrator == Integrator::euler) {
      f(x, y, dx, dy);  // eq. 19: u(t + Δt) = u(t) + Δt u̇(t)
      x += h * dx;
      y += h * dy;
    } else {  // classic Runge-Kutta 4 on eq. 17
      Joint k2x(np), k3x(np), k4x(np);
      Task k2y, k3y, k4y;
      f(x, y, dx, dy);
      f(x + 0.5 * h * dx, y + 0.5 * h * dy, k2x, k2y);
      f(x + 0.5 * h * k2x, y + 0.5 * h * k2y, k3x, k3y);
      f(x + h * k3x, y + h * k3y, k4x, k4y);
      x += (h / 6.0) * (dx + 2.0 * k2x + 2.0 * k3x + k4x);
      y += (h / 6.0) * (dy + 2.0 * k2y + 2.0 * k3y + k4y);
    }
  }
  // stays 0 unless the state is NaN or ±∞ (the padding stays 0)
  const double probe = (x * 0.0).sum() + (y * 0.0).sum();
  if constexpr (N != Eigen::Dynamic) x_.template head<N>() = x.template head<N>();
  else x_ = x;
  y_ = y;
  if (!(probe == 0.0)) return false;
  qdot.resize(n);
  for (int i = 0; i < n; ++i) qdot(i) = std::min(std::max(x(i), p.lower(i)), p.upper(i));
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
      .name = "qp-pdnn", .description = "min-kinetic-energy QP by Zhang's primal-dual neural network (eqs. 11-19)",
      .takes_bounds = true, .kind = SolverKind::exact, .solves_qp = true,
      .params = {number_param("gamma", d.gamma, "1/s", "network gain γ of eq. 17", above(0)),
                 integer_param("iterations", d.iterations, "", "network integration steps of length Δt per control step",
                               at_least(1).at_most(100000)),
                 choice_param("integrator", "euler", {"euler", "rk4"}, "eq. 19 (forward Euler, the paper) or classic Runge-Kutta 4"),
                 number_param("dual_bound", d.dual_bound, "", "bound ṙ⁺ of the dual variables in Ω (eq. 12)", above(0))},
      .make = [](const ParamSet& ps, const SolverContext&) -> std::unique_ptr<Solver> {
        PdnnParams p;
        p.gamma = ps.number("gamma");
        p.iterations = static_cast<int>(ps.integer("iterations"));
        p.integrator = ps.text("integrator") == "rk4" ? Integrator::rk4 : Integrator::euler;
        p.dual_bound = ps.number("dual_bound");
        return std::make_unique<QpPdnn>(p);
      },
      .settle_calls = 10000000,  // up to 10⁴ s of network time at Δt = 1 ms (contract: until θ̇ settles)
      .step_ns = 400};
  return e;
}

}  // namespace ikb
