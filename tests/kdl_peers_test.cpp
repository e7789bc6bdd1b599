// The KDL peers (solvers/kdl) against MuJoCo: KDL's own Jacobian, its twist convention (reference
// point at the tip origin, world = base frame), the task weighting of kdl-wdls, the m = 3
// orientation hold of kdl-pinv / kdl-nso, the status mapping and the set-up errors.
#include <gtest/gtest.h>

#include <mujoco/mujoco.h>

#include <Eigen/SVD>
#include <random>

#include "test_problems.hpp"
#include "test_solvers.hpp"

#include "ikb/core/error.hpp"
#include "ikb/kdl/kdl_peers.hpp"
#include "ikb/runner/registry.hpp"
#include "ikb/sim/robot_data.hpp"

namespace ikb {
namespace {

const std::string kScene = IKB_MODELS_DIR "/kuka_lwr/scene.xml";
const std::string kUrdf = IKB_MODELS_DIR "/kuka_lwr/kuka_lwr.urdf";

KdlParams lwr_params() {
  KdlParams k;
  k.urdf = kUrdf;
  return k;
}

// MuJoCo's 6 × 7 Jacobian of the `ee` site (linear rows, then angular), world frame.
Eigen::Matrix<double, 6, kLwrDof> mujoco_jacobian(RobotData& data, int site) {
  PositionJacobian Jp, Jr;
  data.site_jacobian_mujoco(site, Jp, Jr);
  Eigen::Matrix<double, 6, kLwrDof> J;
  J << Jp, Jr;
  return J;
}

double sigma_min(const Eigen::Matrix<double, 6, kLwrDof>& J) {
  return Eigen::JacobiSVD<Eigen::MatrixXd>(J).singularValues()(5);
}

struct KdlPeersVsMujoco : ::testing::Test {
  RobotModel model{kScene};
  RobotData data{model};
  int ee = model.site_id("ee");
  std::mt19937_64 rng{77};
  std::uniform_real_distribution<double> u{-1.0, 1.0};

  Problem problem_at(const JointVec& q, int m) {
    Problem p(kLwrDof, 3);
    p.theta = q;
    p.J.resize(m, kLwrDof);
    p.rdot.resize(m);
    for (int i = 0; i < m; ++i) p.rdot(i) = u(rng);
    data.set_positions(q);
    p.J = mujoco_jacobian(data, ee).topRows(m);
    return p;
  }
};

TEST_F(KdlPeersVsMujoco, KdlPinvEqualsThePseudoInverseOfMujocosPoseJacobian) {
  KdlPinv kdl(lwr_params());
  int tested = 0;
  for (int trial = 0; trial < 200; ++trial) {
    const JointVec q = test::random_posture(model.limits(), rng);
    const Problem p = problem_at(q, 6);
    const Eigen::Matrix<double, 6, kLwrDof> J = p.J;
    if (sigma_min(J) < 1e-3) continue;  // KDL truncates below 1e-5; stay clear of it
    const JointVec expected = J.completeOrthogonalDecomposition().solve(Eigen::Matrix<double, 6, 1>(p.rdot));
    JointVec qdot(kLwrDof);
    const StepResult r = kdl.solve(p, qdot);
    EXPECT_EQ(r.status, Status::ok);
    ASSERT_LT((qdot - expected).norm(), 1e-8) << "trial " << trial << " q = " << q.transpose();
    ++tested;
  }
  EXPECT_GT(tested, 150);
}

TEST_F(KdlPeersVsMujoco, KdlWdlsWithThreeRowsTracksThePositionOnly) {
  KdlWdls kdl(lwr_params());
  int tested = 0;
  for (int trial = 0; trial < 200; ++trial) {
    const JointVec q = test::random_posture(model.limits(), rng);
    const Problem p = problem_at(q, 3);
    if (Eigen::JacobiSVD<Eigen::MatrixXd>(p.J).singularValues()(2) < 1e-3) continue;
    JointVec qdot(kLwrDof);
    const StepResult r = kdl.solve(p, qdot);
    EXPECT_EQ(r.status, Status::ok) << "trial " << trial;
    ASSERT_LT((p.J * qdot - p.rdot).norm(), 1e-8 * (1 + p.rdot.norm())) << "trial " << trial;
    // the minimum-norm solution of the position task (σ ≫ eps: no damping active)
    const JointVec expected = p.J.completeOrthogonalDecomposition().solve(p.rdot);
    ASSERT_LT((qdot - expected).norm(), 1e-8) << "trial " << trial;
    ++tested;
  }
  EXPECT_GT(tested, 150);
  // and back to 6 rows: the full twist again
  const Problem p6 = problem_at(test::random_posture(model.limits(), rng), 6);
  JointVec qdot(kLwrDof);
  kdl.solve(p6, qdot);
  EXPECT_LT((p6.J * qdot - p6.rdot).norm(), 1e-8);
}

TEST_F(KdlPeersVsMujoco, KdlPinvAndNsoWithThreeRowsAlsoHoldTheOrientation) {
  KdlPinv pinv(lwr_params());
  KdlNso nso(lwr_params());
  for (int trial = 0; trial < 100; ++trial) {
    const JointVec q = test::random_posture(model.limits(), rng);
    const Problem p = problem_at(q, 3);
    const Eigen::Matrix<double, 6, kLwrDof> J = mujoco_jacobian(data, ee);
    if (sigma_min(J) < 1e-3) continue;
    for (Solver* s : {static_cast<Solver*>(&pinv), static_cast<Solver*>(&nso)}) {
      JointVec qdot(kLwrDof);
      EXPECT_EQ(s->solve(p, qdot).status, Status::ok);
      EXPECT_LT((J.topRows<3>() * qdot - p.rdot).norm(), 1e-8) << s->name();
      EXPECT_LT((J.bottomRows<3>() * qdot).norm(), 1e-8) << s->name() << ": ω = 0 is held";
    }
  }
}

TEST_F(KdlPeersVsMujoco, KdlNsoMovesInTheNullSpaceTowardsMidRange) {
  KdlNso nso(lwr_params());
  KdlPinv pinv(lwr_params());
  EXPECT_NEAR(nso.optimal_positions().norm(), 0.0, 1e-12);  // the LWR's ranges are symmetric
  EXPECT_NEAR(nso.weights()(1) / nso.weights()(0), (170.0 * 170.0) / (120.0 * 120.0), 1e-9);
  const JointVec q = (JointVec(kLwrDof) << 0.4, 0.6, -0.5, 1.2, 0.3, -0.7, 0.2).finished();
  Problem p = problem_at(q, 6);
  JointVec a(kLwrDof), b(kLwrDof);
  nso.solve(p, a);
  pinv.solve(p, b);
  const Eigen::Matrix<double, 6, kLwrDof> J = p.J;
  EXPECT_LT((J * a - p.rdot).norm(), 1e-8);  // the task is untouched
  const JointVec dn = a - b;                   // the null-space part
  EXPECT_GT(dn.norm(), 1e-6);
  EXPECT_LT((J * dn).norm(), 1e-8);
  // it decreases g(θ) = ½ Σ wᵢ θᵢ²
  EXPECT_LT(dn.dot(nso.weights().asDiagonal() * q), 0.0);
}

TEST_F(KdlPeersVsMujoco, SingularPostureIsDegradedAndFinite) {
  const Problem p = problem_at(JointVec::Zero(kLwrDof), 6);  // arm stretched: joints 1, 3, 5, 7 aligned
  for (const char* name : {"kdl-pinv", "kdl-wdls", "kdl-nso"}) {
    auto s = test::catalog_solver(name);
    JointVec qdot(kLwrDof);
    const StepResult r = s->solve(p, qdot);
    EXPECT_TRUE(qdot.allFinite()) << name;
    EXPECT_FALSE(solver_entry(name).takes_bounds) << name;  // the runner clamps θ, as for dls
    EXPECT_EQ(s->name(), name);
    if (std::string(name) != "kdl-nso") {  // pinv_nso reports no singularity
      EXPECT_EQ(r.status, Status::degraded) << name;
    }
  }
}

TEST(KdlPeers, BadTipThrowsWithTheListOfLinks) {
  KdlParams k = lwr_params();
  k.tip = "hand";
  try {
    KdlWdls s(k);
    FAIL() << "no throw";
  } catch (const InputError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("kdl.tip"), std::string::npos) << msg;
    EXPECT_NE(msg.find("'hand'"), std::string::npos) << msg;
    EXPECT_NE(msg.find(kUrdf), std::string::npos) << msg;
    EXPECT_NE(msg.find("flange"), std::string::npos) << msg;
    EXPECT_NE(msg.find("link_4"), std::string::npos) << msg;
  }
}

TEST(KdlPeers, OtherSetUpErrors) {
  KdlParams k = lwr_params();
  k.base = "world";
  EXPECT_THROW(KdlPinv{k}, InputError);
  // a 5-joint chain for the 7-joint model
  try {
    test::catalog_solver("kdl-pinv", {}, {{"tip", "link_5"}});
    FAIL() << "no throw";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("5 joints"), std::string::npos) << e.what();
  }
  // KDL's wdls and nso abort on fewer than 6 joints: refused with an error instead
  for (const char* peer : {"kdl-wdls", "kdl-nso"}) {
    try {
      test::catalog_solver(peer, {}, {{"tip", "link_5"}});
      FAIL() << "no throw";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("needs a chain of at least 6 joints"), std::string::npos) << e.what();
    }
  }
  k = lwr_params();
  k.tip = "link_1";  // one joint: not an arm
  EXPECT_THROW(KdlNso{k}, InputError);
  k = lwr_params();
  k.urdf = "/nonexistent/robot.urdf";
  try {
    KdlPinv s(k);
    FAIL() << "no throw";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/robot.urdf"), std::string::npos) << e.what();
  }
  try {  // no urdf
    const SolverEntry& e = solver_entry("kdl-wdls");
    e.make(ParamSet(e.params), SolverContext{kLwrDof, ""});
    FAIL() << "no throw";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("urdf:"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace ikb
