#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <random>

#include "ikb/solvers/qp_pdnn.hpp"
#include "test_problems.hpp"

namespace ikb {
namespace {

// Two Euler steps from u = 0 on p; the second checked against eqs. 13-19 written with dense
// matrices.
void expect_euler_step_is_equation_17(const Problem& p) {
  PdnnParams params;  // γ = 50, one Euler step
  QpPdnn net(params);
  const int n = p.dof(), m = p.task_dim();
  JointVec qdot(n);
  net.solve(p, qdot);  // from u = 0
  const JointVec x0 = net.primal();
  const TaskVec y0 = net.dual();
  net.solve(p, qdot);

  Eigen::MatrixXd M = Eigen::MatrixXd::Zero(n + m, n + m);  // eq. 13
  M.topLeftCorner(n, n) = p.H;
  M.topRightCorner(n, m) = -p.J.transpose();
  M.bottomLeftCorner(m, n) = p.J;
  Eigen::VectorXd q = Eigen::VectorXd::Zero(n + m);  // eq. 14
  q.tail(m) = -p.rdot;
  Eigen::VectorXd u(n + m), lo(n + m), hi(n + m);  // eqs. 11-12
  u << x0, y0;
  lo << p.lower, Eigen::VectorXd::Constant(m, -1e10);
  hi << p.upper, Eigen::VectorXd::Constant(m, 1e10);
  const Eigen::VectorXd proj = (u - (M * u + q)).cwiseMax(lo).cwiseMin(hi);  // eqs. 15-16
  const Eigen::VectorXd udot =
      50.0 * (Eigen::MatrixXd::Identity(n + m, n + m) + M.transpose()) * (proj - u);  // eq. 17
  const Eigen::VectorXd expected = u + p.dt * udot;  // eq. 19
  EXPECT_LT((net.primal() - expected.head(n)).norm(), 1e-14) << "n = " << n << ", m = " << m;
  EXPECT_LT((net.dual() - expected.tail(m)).norm(), 1e-14) << "n = " << n << ", m = " << m;
  EXPECT_EQ(net.primal().size(), n);
}

// p with n joints (the first min(n, 7) of a random 7-joint problem, more repeated), and with a
// dense, non-symmetric H when `dense` (the network does not assume symmetry).
Problem resized(const Problem& p7, int n, bool dense, std::mt19937_64& rng) {
  Problem p(n, p7.task_dim());
  std::uniform_real_distribution<double> u(-0.2, 0.2);
  for (int i = 0; i < n; ++i) {
    p.J.col(i) = p7.J.col(i % 7);
    p.lower(i) = p7.lower(i % 7);
    p.upper(i) = p7.upper(i % 7);
    p.H(i, i) = p7.H(i % 7, i % 7);
  }
  if (dense)
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j)
        if (i != j) p.H(i, j) = u(rng);
  p.rdot = p7.rdot;
  p.dt = p7.dt;
  return p;
}

TEST(QpPdnn, OneEulerStepIsEquation17WithTheExplicitMatrices) {
  std::mt19937_64 rng(7);
  for (int m : {3, 6, 2})  // fixed-size paths (3, 6) and the run-time one
    for (int n : {7, 6, 9})  // fixed-size paths (7, 6) and the run-time one
      for (bool dense : {false, true}) {  // the diagonal-H path and the dense one
        const Problem p7 = test::random_problem(rng, m);
        expect_euler_step_is_equation_17(resized(p7, n, dense, rng));
      }
}

TEST(QpPdnn, FixedPointSatisfiesTheKktConditionsOnRandomProblems) {
  std::mt19937_64 rng(42);
  int with_active = 0;
  for (int trial = 0; trial < 200; ++trial) {
    Problem p = test::random_problem(rng, trial % 2 ? 3 : 6);
    PdnnParams params;
    params.iterations = 2000;
    QpPdnn net(params);
    JointVec qdot(kLwrDof), dx(kLwrDof);
    TaskVec dy;
    for (int round = 0; round < 5000; ++round) {  // integrate until u̇ ≈ 0 (ill-conditioned ones take ~1e6 steps)
      net.solve(p, qdot);
      net.rhs(p, net.primal(), net.dual(), dx, dy);
      if (std::max(dx.cwiseAbs().maxCoeff(), dy.cwiseAbs().maxCoeff()) < 1e-10) break;
    }
    ASSERT_LT(test::kkt_residual(p, net.primal(), net.dual()), 1e-8) << "trial " << trial;
    EXPECT_LT((qdot - net.primal()).cwiseAbs().maxCoeff(), 1e-9);  // at the fixed point u ∈ Ω
    const bool active = ((qdot - p.lower).array() < 1e-9).any() || ((p.upper - qdot).array() < 1e-9).any();
    with_active += active;
  }
  EXPECT_GT(with_active, 40);  // the suite exercises the bounds, not only free problems
}

TEST(QpPdnn, OutputNeverLeavesTheBoundsAndResetForgetsTheState) {
  std::mt19937_64 rng(3);
  QpPdnn net;
  JointVec qdot(kLwrDof);
  for (int i = 0; i < 500; ++i) {
    Problem p = test::random_problem(rng);
    p.rdot *= 50.0;  // far outside what the bounds allow
    net.solve(p, qdot);
    ASSERT_TRUE((qdot.array() >= p.lower.array()).all() && (qdot.array() <= p.upper.array()).all());
  }
  net.reset();
  EXPECT_EQ(net.primal().norm(), 0.0);
  EXPECT_EQ(net.dual().size(), 0);
}

TEST(QpPdnn, Rk4ReachesTheSameFixedPoint) {
  std::mt19937_64 rng(11);
  Problem p = test::random_problem(rng);
  PdnnParams e, r;
  e.iterations = r.iterations = 20000;
  r.integrator = Integrator::rk4;
  QpPdnn euler(e), rk4(r);
  JointVec a(kLwrDof), b(kLwrDof);
  euler.solve(p, a);
  rk4.solve(p, b);
  EXPECT_LT((a - b).cwiseAbs().maxCoeff(), 1e-8);
}

TEST(QpPdnn, ReportsDivergenceInsteadOfReturningNaN) {
  std::mt19937_64 rng(5);
  Problem p = test::random_problem(rng);
  PdnnParams params;
  params.gamma = 1e7;  // γΔt far beyond Euler's stability limit
  params.iterations = 200;
  QpPdnn net(params);
  JointVec qdot = JointVec::Zero(kLwrDof);
  StepResult res = net.solve(p, qdot);
  EXPECT_EQ(res.status, Status::diverged);
  EXPECT_TRUE(qdot.allFinite());
}

}  // namespace
}  // namespace ikb
