// qp-exact: KKT conditions of eqs. 5, 6, 9 on random problems, warm start, the infeasible
// compromise against a brute-force bounded least-squares fit, PDNN convergence to it, and a
// rank-deficient J.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "ikb/runner/scenario.hpp"
#include "ikb/sim/robot_model.hpp"
#include "ikb/solvers/qp_exact.hpp"
#include "ikb/solvers/qp_pdnn.hpp"
#include "problem_recorder.hpp"
#include "test_problems.hpp"

namespace ikb {
namespace {

bool has_active_bound(const Problem& p, const JointVec& x) {
  return ((x - p.lower).array() < 1e-9).any() || ((p.upper - x).array() < 1e-9).any();
}

bool inside(const Problem& p, const JointVec& x) {
  return (x.array() >= p.lower.array()).all() && (x.array() <= p.upper.array()).all();
}

// Reference bounded least-squares fit, computed by brute force over all 3^7 faces of the box:
// on each face (joints at ξ⁻, at ξ⁺ or free) the minimum-energy least-squares solution of
// J_F θ̇_F = ṙ − J_A ξ_A (H diagonal: θ̇_F = D⁻¹(J_F D⁻¹)⁺b, D = H_FF^½, by SVD); kept if inside
// the box; the smallest residual wins, ties by the smaller ½θ̇ᵀHθ̇.
JointVec brute_force_fit(const Problem& p) {
  const int m = p.task_dim();
  JointVec best = JointVec::Zero(kLwrDof);
  double best_res = 1e300, best_ke = 1e300;
  int code[kLwrDof];
  for (int c = 0; c < 2187; ++c) {
    int v = c;
    std::vector<int> free;
    JointVec x(kLwrDof);
    for (int i = 0; i < kLwrDof; ++i) {
      code[i] = v % 3;
      v /= 3;
      if (code[i] == 0) free.push_back(i);
      else x(i) = code[i] == 1 ? p.lower(i) : p.upper(i);
    }
    Eigen::VectorXd b = p.rdot;
    for (int i = 0; i < kLwrDof; ++i)
      if (code[i] != 0) b -= p.J.col(i) * x(i);
    if (!free.empty()) {
      Eigen::MatrixXd A(m, free.size());
      for (size_t a = 0; a < free.size(); ++a)
        A.col(a) = p.J.col(free[a]) / std::sqrt(p.H(free[a], free[a]));
      Eigen::JacobiSVD<Eigen::MatrixXd> svd(A, Eigen::ComputeThinU | Eigen::ComputeThinV);
      svd.setThreshold(1e-10);
      const Eigen::VectorXd z = svd.solve(b);
      for (size_t a = 0; a < free.size(); ++a) x(free[a]) = z(a) / std::sqrt(p.H(free[a], free[a]));
    }
    if ((x.array() < p.lower.array() - 1e-12).any() || (x.array() > p.upper.array() + 1e-12).any())
      continue;
    const double res = (p.J * x - p.rdot).squaredNorm();
    const double ke = 0.5 * x.dot(p.H * x);
    if (res < best_res - 1e-11 || (res <= best_res + 1e-11 && ke < best_ke)) {
      best = x;
      best_ke = ke;
      best_res = std::min(res, best_res);
    }
  }
  return best;
}

TEST(QpExact, MeetsTheKktConditionsOnRandomFeasibleProblems) {
  std::mt19937_64 rng(2024);
  QpExact cold;                      // reset before every problem
  QpExact warm;                      // warm-started from the previous, unrelated problem
  int total = 0, with_active = 0;
  for (int m : {3, 6}) {
    for (int trial = 0; trial < 600; ++trial) {
      Problem p = test::random_problem(rng, m, 0.6);
      if (trial % 3 == 0) {          // a dense SPD H for a third of them
        Eigen::Matrix<double, kLwrDof, kLwrDof> A;
        std::uniform_real_distribution<double> u(-1.0, 1.0);
        for (int i = 0; i < kLwrDof; ++i)
          for (int j = 0; j < kLwrDof; ++j) A(i, j) = u(rng);
        p.H = A * A.transpose() + 0.1 * JointMat::Identity(kLwrDof, kLwrDof);
      }
      JointVec x(kLwrDof), xw(kLwrDof);
      cold.reset();
      const StepResult r = cold.solve(p, x);
      ASSERT_EQ(r.status, Status::ok) << "m " << m << " trial " << trial;
      ASSERT_LE(test::kkt_residual(p, x, cold.multiplier()), 1e-10) << "m " << m << " trial " << trial;
      ASSERT_TRUE(x.allFinite());
      const StepResult rw = warm.solve(p, xw);
      ASSERT_EQ(rw.status, Status::ok) << "m " << m << " trial " << trial;
      ASSERT_LE(test::kkt_residual(p, xw, warm.multiplier()), 1e-10) << "m " << m << " trial " << trial;
      // strictly convex QP: one solution, whatever the start
      ASSERT_LT((x - xw).cwiseAbs().maxCoeff(), 1e-8) << "m " << m << " trial " << trial;
      // the reported active set is where θ̇ sits
      for (int i = 0; i < kLwrDof; ++i) {
        if (cold.active_set()[i] == QpExact::kLower) {
          EXPECT_EQ(x(i), p.lower(i));
        } else if (cold.active_set()[i] == QpExact::kUpper) {
          EXPECT_EQ(x(i), p.upper(i));
        }
      }
      ++total;
      with_active += has_active_bound(p, x);
    }
  }
  EXPECT_EQ(total, 1200);
  // the suite must exercise the bounds: at least 30 % of the solutions have an active bound
  EXPECT_GE(with_active, total * 3 / 10) << with_active << " of " << total;
}

// m = 2 and 4 take the run-time-size path (compile-time sizes only for n = 7 with m = 3 or 6).
TEST(QpExact, RunTimeSizePathMeetsTheKktConditions) {
  std::mt19937_64 rng(414);
  QpExact solver;
  int with_active = 0;
  for (int m : {1, 2, 4, 5}) {
    for (int trial = 0; trial < 200; ++trial) {
      Problem p = test::random_problem(rng, m, 0.6);
      if (trial % 2 == 0) {  // dense SPD H for half of them
        Eigen::Matrix<double, kLwrDof, kLwrDof> A;
        std::uniform_real_distribution<double> u(-1.0, 1.0);
        for (int i = 0; i < kLwrDof; ++i)
          for (int j = 0; j < kLwrDof; ++j) A(i, j) = u(rng);
        p.H = A * A.transpose() + 0.1 * JointMat::Identity(kLwrDof, kLwrDof);
      }
      JointVec x;
      const StepResult r = solver.solve(p, x);
      ASSERT_EQ(r.status, Status::ok) << "m " << m << " trial " << trial;
      ASSERT_LE(test::kkt_residual(p, x, solver.multiplier()), 1e-10) << "m " << m << " trial " << trial;
      with_active += has_active_bound(p, x);
    }
  }
  EXPECT_GE(with_active, 200);  // the bounds are exercised
}

// Solves `steps` problems next(s) with `solver` and, beside it, with a qp-exact that never warms
// up: both ok, the same θ̇ (to tol), the solver's KKT residual ≤ 1e-10 (stops at the first
// failure). Returns both solve counts and the steps with an active bound.
struct BesideCold {
  long solves = 0, cold_solves = 0;
  int with_active = 0;
};
template <class Next>
BesideCold solve_beside_cold(QpExact& solver, int steps, double tol, Next next) {
  QpExactParams cold_params;
  cold_params.warm_start = false;
  QpExact cold(cold_params);
  BesideCold out;
  for (int s = 0; s < steps && !::testing::Test::HasFailure(); ++s) {
    const Problem p = next(s);
    JointVec x(kLwrDof), xc(kLwrDof);
    const StepResult r = solver.solve(p, x), rc = cold.solve(p, xc);
    EXPECT_EQ(r.status, Status::ok) << "step " << s;
    EXPECT_EQ(rc.status, Status::ok) << "step " << s;
    EXPECT_LT((x - xc).cwiseAbs().maxCoeff(), tol) << "step " << s;
    EXPECT_LE(test::kkt_residual(p, x, solver.multiplier()), 1e-10) << "step " << s;
    out.solves += r.iterations;
    out.cold_solves += rc.iterations;
    out.with_active += has_active_bound(p, x);
  }
  return out;
}

TEST(QpExact, WarmStartGivesTheColdSolutionInFewerIterations) {
  std::mt19937_64 rng(99);
  for (int m : {3, 6}) {
    SCOPED_TRACE("m " + std::to_string(m));
    Problem base = test::random_problem(rng, m, 1.0);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    TaskJacobian dJ(m, kLwrDof);
    for (int r = 0; r < m; ++r)
      for (int c = 0; c < kLwrDof; ++c) dJ(r, c) = u(rng);
    JointVec star = 0.98 * (base.lower + base.upper) / 2 + 0.49 * (base.upper - base.lower);
    QpExact warm;
    const int steps = 300;
    const BesideCold r = solve_beside_cold(warm, steps, 1e-10, [&](int s) {
      const double t = 1e-3 * s;  // slowly varying: J, ṙ change by ~1e-3 per step
      Problem p = base;
      p.J = base.J + t * dJ;
      p.rdot = p.J * (star * (1.0 - 0.3 * t));
      return p;
    });
    ASSERT_FALSE(::testing::Test::HasFailure());
    EXPECT_GT(r.with_active, steps / 2);  // the sequence has active bounds
    EXPECT_LT(r.solves, r.cold_solves);
    EXPECT_LT(r.solves, 2 * steps);  // mostly one subproblem per step
    warm.reset();
    for (int i = 0; i < kLwrDof; ++i) EXPECT_EQ(warm.active_set()[i], QpExact::kFree);
  }
}

// Unrelated consecutive problems (issue 14's shuffled sets): a warm start from the last problem's
// active set is mostly a wasted solve, and qp-exact stops taking them while they do not pay: it
// needs no more subproblem solves than a solver that never warms up (and the same solutions);
// the sequence of the test above keeps its warm starts (one solve a step).
TEST(QpExact, WarmStartsStopWhileTheyDoNotPay) {
  std::mt19937_64 rng(14);
  for (int m : {3, 6}) {
    SCOPED_TRACE("m " + std::to_string(m));
    QpExact adaptive;
    const int steps = 400;
    const BesideCold r =
        solve_beside_cold(adaptive, steps, 1e-9, [&](int) { return test::random_problem(rng, m, 0.6); });
    ASSERT_FALSE(::testing::Test::HasFailure());
    EXPECT_GT(r.with_active, steps / 4);  // warm starts have something to carry
    EXPECT_LE(r.solves, r.cold_solves + steps / 50) << r.solves << " vs " << r.cold_solves;
  }
}

TEST(QpExact, InfeasibleTaskGivesTheBoundedLeastSquaresFit) {
  std::mt19937_64 rng(17);
  QpExact solver;
  int checked = 0;
  for (int m : {3, 6}) {
    for (int trial = 0; trial < 20; ++trial) {
      Problem p = test::random_problem(rng, m, 0.5);
      p.rdot *= 5.0 + trial;  // far outside J(box)
      JointVec x(kLwrDof);
      const StepResult r = solver.solve(p, x);
      ASSERT_EQ(r.status, Status::infeasible) << "m " << m << " trial " << trial;
      ASSERT_TRUE(x.allFinite());
      ASSERT_TRUE(inside(p, x));
      const JointVec ref = brute_force_fit(p);
      // same residual (the fit is unique in Jθ̇) and the same θ̇ (unique for generic J)
      EXPECT_NEAR((p.J * x - p.rdot).norm(), (p.J * ref - p.rdot).norm(), 1e-8);
      EXPECT_LT((x - ref).cwiseAbs().maxCoeff(), 1e-8) << "m " << m << " trial " << trial
                                                       << "\n x   " << x.transpose()
                                                       << "\n ref " << ref.transpose();
      ++checked;
    }
  }
  EXPECT_EQ(checked, 40);
}

// A singular J (rank 2: the stretched arm) with ṙ partly outside its range: the fit's residual is
// orthogonal to range J, so no joint's gradient holds it at a bound, and the minimum-energy fit
// is the energy QP with ṙ := r*; the brute force agrees.
TEST(QpExact, InfeasibleStepsAtASingularJacobianGetTheMinimumEnergyFit) {
  std::mt19937_64 rng(31);
  std::uniform_real_distribution<double> u(0.5, 1.5);
  for (int trial = 0; trial < 20; ++trial) {
    Problem p = test::random_problem(rng, 3, 0.5);
    p.J.row(2) = 0.5 * p.J.row(0) - 2.0 * p.J.row(1);  // rank 2
    p.rdot(2) += u(rng) * (std::abs(p.rdot(2)) + 1.0);  // off range J: infeasible for every box
    JointVec x(kLwrDof);
    QpExact solver;
    ASSERT_EQ(solver.solve(p, x).status, Status::infeasible) << "trial " << trial;
    ASSERT_TRUE(inside(p, x));
    const JointVec ref = brute_force_fit(p);
    EXPECT_NEAR((p.J * x - p.rdot).norm(), (p.J * ref - p.rdot).norm(), 1e-8) << "trial " << trial;
    EXPECT_LT((x - ref).cwiseAbs().maxCoeff(), 1e-8) << "trial " << trial << "\n x   " << x.transpose()
                                                     << "\n ref " << ref.transpose();
  }
}

// The figure-eight's first steps with ξ± × 0.05 (issue 14's infeasible set): the arm leaves the
// stretched start, the fit's vertex is degenerate and changes from step to step. The dual method
// on the energy problem takes each in at most 5 subproblem solves (without it the primal phase 2
// needs 18 at t = 12 ms: checked), 86 in all (122 before BVLS started joints next to a bound on
// it and the dual starts went before the fast exit on a near-singular fit), and every step is the
// minimum-energy fit (KKT of the QP with ṙ := Jθ̇).
TEST(QpExact, InfeasibleStepsNearTheStretchedStartStayCheap) {
  const Scenario sc = load_scenario(std::string(IKB_SOURCE_DIR) + "/scenarios/figure8.yaml");
  const RobotModel model(sc.model);
  QpExact solver;
  int worst = 0, total = 0;
  for (const micro::RecordedStep& s : micro::record_figure_eight(sc, model, 40)) {
    Problem p = s.problem;
    p.lower *= 0.05;
    p.upper *= 0.05;
    JointVec x;
    const StepResult r = solver.solve(p, x);
    ASSERT_EQ(r.status, Status::infeasible) << "t " << s.t;
    Problem fit = p;
    fit.rdot = p.J * x;
    EXPECT_LE(test::kkt_residual(fit, x, solver.multiplier()), 1e-10) << "t " << s.t;
    worst = std::max(worst, r.iterations);
    total += r.iterations;
  }
  EXPECT_LE(worst, 5);
  EXPECT_LE(total, 90);
}

// A joint whose column of J is at rounding size (the LWR's joint 7 when the point lies on its
// axis) does not change the fit: warm infeasible steps keep it free at its minimum-energy value
// (0 for diagonal H) and take the fast exit, two subproblem solves at most, with the same θ̇ as
// the brute-force fit on the other joints. (Before, bounded least squares drove it onto a bound and phase 2 took
// 9-14 solves to bring it back.)
TEST(QpExact, InfeasibleStepsWithAJointThatDoesNotMoveThePointTakeTheFastExit) {
  std::mt19937_64 rng(23);
  int fast = 0, steps = 0;
  for (int seq = 0; seq < 10; ++seq) {
    Problem p = test::random_problem(rng, 3, 0.5);
    p.J.col(6) << 1e-17, -2e-17, 0.0;
    const TaskVec rdot = 20.0 * p.rdot;  // far outside J(box)
    QpExact solver;
    for (int k = 0; k < 10; ++k, ++steps) {
      p.rdot = rdot;
      p.rdot(0) += 0.01 * k;  // a slowly moving target, as along a path
      JointVec x(kLwrDof);
      const StepResult r = solver.solve(p, x);
      ASSERT_EQ(r.status, Status::infeasible) << "sequence " << seq << " step " << k;
      EXPECT_LT(std::abs(x(6)), 1e-12) << "sequence " << seq << " step " << k;
      // the brute force's relative SVD threshold cannot free joint 7 alone: compare the others and the fit
      const JointVec ref = brute_force_fit(p);
      EXPECT_NEAR((p.J * x - p.rdot).norm(), (p.J * ref - p.rdot).norm(), 1e-10);
      EXPECT_LT((x - ref).head(6).cwiseAbs().maxCoeff(), 1e-8) << "sequence " << seq << " step " << k
                                                               << "\n x   " << x.transpose() << "\n ref " << ref.transpose();
      if (k > 0) fast += r.iterations <= 2;
    }
  }
  EXPECT_GE(fast, 85) << "of 90 warm steps";  // a new active set now and then costs more
}

TEST(QpExact, PdnnConvergesToTheExactSolution) {
  std::mt19937_64 rng(5);
  Problem p = test::random_problem(rng, 3, 1.0);
  QpExact exact;
  JointVec star(kLwrDof);
  ASSERT_EQ(exact.solve(p, star).status, Status::ok);
  ASSERT_TRUE(has_active_bound(p, star));  // the bounds matter in this problem
  PdnnParams params;
  std::vector<double> err;
  for (int iters : {1, 10, 100, 1000, 10000}) {
    params.iterations = iters;
    QpPdnn net(params);
    net.reset();
    JointVec x(kLwrDof);
    net.solve(p, x);
    err.push_back((x - star).cwiseAbs().maxCoeff());
  }
  for (size_t k = 1; k + 1 < err.size(); ++k)
    EXPECT_LT(err[k + 1], err[k]) << "decade " << k;  // each decade of iterations helps
  EXPECT_LT(err.back(), 1e-6);
  EXPECT_LT(err.back(), 1e-3 * err.front());
}

TEST(QpExact, RankDeficientJacobianStaysFinite) {
  std::mt19937_64 rng(8);
  QpExact solver;
  for (int m : {3, 6}) {
    for (int trial = 0; trial < 50; ++trial) {
      Problem p = test::random_problem(rng, m, 0.5);
      p.J.row(1) = p.J.row(0);  // two equal rows
      JointVec x(kLwrDof);
      // ṙ with different rows 0 and 1: not in the range of J, the fit is the compromise
      StepResult r = solver.solve(p, x);
      ASSERT_TRUE(x.allFinite());
      ASSERT_TRUE(inside(p, x));
      ASSERT_TRUE(solver.multiplier().allFinite());
      EXPECT_EQ(r.status, Status::infeasible);
      // ṙ in the range of J (rows 0 and 1 equal): met exactly
      JointVec star = 0.5 * (p.lower + p.upper);
      p.rdot = p.J * star;
      r = solver.solve(p, x);
      ASSERT_TRUE(x.allFinite());
      ASSERT_TRUE(inside(p, x));
      EXPECT_NE(r.status, Status::infeasible);
      EXPECT_LT((p.J * x - p.rdot).cwiseAbs().maxCoeff(), 1e-10);
    }
  }
}

TEST(QpExact, IterationCapReturnsAFeasibleIterate) {
  std::mt19937_64 rng(31);
  QpExactParams params;
  params.max_iter = 1;
  params.warm_start = false;
  QpExact capped(params);
  int hit = 0;
  for (int trial = 0; trial < 100; ++trial) {
    Problem p = test::random_problem(rng, 3, 1.0);
    JointVec x(kLwrDof);
    const StepResult r = capped.solve(p, x);
    ASSERT_TRUE(x.allFinite());
    ASSERT_TRUE(inside(p, x));
    if (r.status == Status::max_iter) ++hit;
    else EXPECT_LE(test::kkt_residual(p, x, capped.multiplier()), 1e-10);
  }
  EXPECT_GT(hit, 10);
}

TEST(QpExact, NonFiniteInputIsReportedNotPropagated) {
  std::mt19937_64 rng(1);
  Problem p = test::random_problem(rng);
  p.rdot(0) = std::nan("");
  QpExact solver;
  JointVec x(kLwrDof);
  EXPECT_EQ(solver.solve(p, x).status, Status::diverged);
  EXPECT_TRUE(x.allFinite());
}

}  // namespace
}  // namespace ikb
