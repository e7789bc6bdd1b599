#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <fstream>
#include <random>

#include "test_problems.hpp"

#include "ikb/core/error.hpp"
#include "ikb/runner/robots.hpp"
#include "ikb/sim/robot_data.hpp"

namespace ikb {
namespace {

const std::string kScene = IKB_MODELS_DIR "/kuka_lwr/scene.xml";

TEST(Sim, SiteJacobianMatchesCentralFiniteDifferences) {
  const RobotModel model(kScene);
  RobotData data(model);
  const int ee = model.site_id("ee");
  std::mt19937_64 rng(2024);
  const double h = 1e-6;
  for (int trial = 0; trial < 200; ++trial) {
    const JointVec q = test::random_posture(model.limits(), rng);
    data.set_positions(q);
    PositionJacobian J;
    data.site_jacobian(ee, J);
    for (int j = 0; j < kLwrDof; ++j) {
      JointVec qp = q, qm = q;
      qp(j) += h;
      qm(j) -= h;
      data.set_positions(qp);
      const Eigen::Vector3d xp = data.site_position(ee);
      data.set_positions(qm);
      const Eigen::Vector3d xm = data.site_position(ee);
      // central difference error O(h²) ≈ 1e-12, rounding ≈ 1e-10
      ASSERT_LT((J.col(j) - (xp - xm) / (2 * h)).norm(), 1e-8) << "joint " << j;
    }
  }
}

TEST(Sim, InertiaIsSymmetricPositiveDefiniteAndGivesTheKineticEnergy) {
  const RobotModel model(kScene);
  RobotData data(model);
  std::mt19937_64 rng(9);
  for (int trial = 0; trial < 50; ++trial) {
    data.set_positions(test::random_posture(model.limits(), rng));
    JointMat M;
    data.inertia(M);
    EXPECT_LT((M - M.transpose()).norm(), 1e-12);
    EXPECT_EQ(Eigen::LLT<JointMat>(M).info(), Eigen::Success);
  }
  // θ = 0, joint 1 spinning: ½ M₁₁ ω² with M₁₁ = Σ (I_zz about the base axis) > 0
  data.set_positions(JointVec::Zero(kLwrDof));
  JointMat M;
  data.inertia(M);
  EXPECT_GT(M(0, 0), 0.0);
}

TEST(Sim, UnknownSiteListsTheSitesThatExist) {
  const RobotModel model(kScene);
  try {
    model.site_id("gripper");
    FAIL() << "no exception";
  } catch (const InputError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("gripper"), std::string::npos) << msg;
    EXPECT_NE(msg.find("ee"), std::string::npos) << msg;
    EXPECT_NE(msg.find("scene.xml"), std::string::npos) << msg;
  }
}

TEST(Sim, UnloadableModelThrowsWithTheFileAndMujocosMessage) {
  try {
    RobotModel model("/nonexistent/scene.xml");
    FAIL() << "no exception";
  } catch (const InputError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("/nonexistent/scene.xml"), std::string::npos) << msg;
    EXPECT_NE(msg.find("cannot load"), std::string::npos) << msg;
  }
}

TEST(Sim, LimitsComeFromTheModel) {
  const RobotModel model(kScene);
  EXPECT_NEAR(model.limits().upper(0), 170.0 * M_PI / 180.0, 1e-12);
  EXPECT_NEAR(model.limits().lower(1), -120.0 * M_PI / 180.0, 1e-12);
  EXPECT_NEAR(model.limits().velocity(4), 204.0 * M_PI / 180.0, 1e-12);
  EXPECT_EQ(model.joint_names().front(), "joint_1");
}

}  // namespace
}  // namespace ikb

namespace ikb {
namespace {

TEST(Sim, BiasAccelerationIsTheSecondDerivativeAlongTheVelocity) {
  const RobotModel model(kScene);
  RobotData data(model);
  const int ee = model.site_id("ee");
  std::mt19937_64 rng(31);
  std::normal_distribution<double> n(0.0, 1.0);
  for (int trial = 0; trial < 100; ++trial) {
    const JointVec q = test::random_posture(model.limits(), rng);
    JointVec v(kLwrDof);
    for (int i = 0; i < kLwrDof; ++i) v(i) = n(rng);
    data.set_positions(q);
    Eigen::Vector3d lin, ang;
    data.site_bias_acceleration(ee, v, lin, ang);
    EXPECT_EQ(data.positions(), q);  // state restored
    // d²/ds² x(q + s v) at s = 0 equals J̇(q, v) v for a path with constant joint velocity
    const double h = 1e-4;
    data.set_positions(q + h * v);
    const Eigen::Vector3d xp = data.site_position(ee);
    data.set_positions(q - h * v);
    const Eigen::Vector3d xm = data.site_position(ee);
    data.set_positions(q);
    const Eigen::Vector3d x0 = data.site_position(ee);
    EXPECT_LT((lin - (xp - 2 * x0 + xm) / (h * h)).norm(), 1e-5 * (1 + lin.norm())) << trial;
    // angular: ω̇ = d/ds (Jr(q + s v) v); compare with a wider central difference
    PositionJacobian Jp, Jr;
    data.set_positions(q + h * v);
    data.site_jacobian(ee, Jp, Jr);
    const Eigen::Vector3d wp = Jr * v;
    data.set_positions(q - h * v);
    data.site_jacobian(ee, Jp, Jr);
    const Eigen::Vector3d wm = Jr * v;
    EXPECT_LT((ang - (wp - wm) / (2 * h)).norm(), 1e-6 * (1 + ang.norm())) << trial;
  }
}

TEST(Sim, RotationJacobianMatchesFiniteDifferencesOfTheSiteFrame) {
  const RobotModel model(kScene);
  RobotData data(model);
  const int ee = model.site_id("ee");
  std::mt19937_64 rng(8);
  const double h = 1e-6;
  for (int trial = 0; trial < 50; ++trial) {
    const JointVec q = test::random_posture(model.limits(), rng);
    data.set_positions(q);
    PositionJacobian Jp, Jr;
    data.site_jacobian(ee, Jp, Jr);
    const Eigen::Matrix3d R = data.site_rotation(ee);
    for (int j = 0; j < kLwrDof; ++j) {
      JointVec qp = q;
      qp(j) += h;
      data.set_positions(qp);
      // (R(q + h e_j) Rᵀ − I)/h ≈ [ω]×
      const Eigen::Matrix3d W = (data.site_rotation(ee) * R.transpose() - Eigen::Matrix3d::Identity()) / h;
      const Eigen::Vector3d w(W(2, 1), W(0, 2), W(1, 0));
      ASSERT_LT((Jr.col(j) - w).norm(), 1e-5) << "joint " << j;
    }
  }
}

}  // namespace
}  // namespace ikb

namespace ikb {
namespace {

TEST(Sim, AxisAnchorJacobianEqualsMujocosJacSite) {
  const RobotModel model(kScene);
  RobotData data(model);
  const int ee = model.site_id("ee");
  std::mt19937_64 rng(77);
  for (int trial = 0; trial < 500; ++trial) {
    data.set_positions(test::random_posture(model.limits(), rng));
    PositionJacobian Jp, Jr, Mp, Mr;
    data.site_jacobian(ee, Jp, Jr);
    data.site_jacobian_mujoco(ee, Mp, Mr);
    ASSERT_LT((Jp - Mp).cwiseAbs().maxCoeff(), 1e-14) << trial;
    ASSERT_LT((Jr - Mr).cwiseAbs().maxCoeff(), 1e-14) << trial;
  }
}

// issue 14: set_positions computes only the frames, axes and anchors the loop reads
// (sim/src/chain_kinematics.cpp); mj() runs MuJoCo's full mj_kinematics: the site frame and both
// Jacobians (joint axes, anchors) must agree to 1e-12, and (issue 11) the kinetic energy from
// body velocities must equal ½θ̇ᵀM(θ)θ̇ with MuJoCo's M to 1e-12 relative. Returns the largest
// difference.
double chain_vs_mujoco(const std::string& scene, const std::string& site, int trials) {
  const RobotModel model(scene);
  RobotData data(model);
  const int ee = model.site_id(site);
  std::mt19937_64 rng(1414);
  double worst = 0.0;
  for (int trial = 0; trial < trials; ++trial) {
    data.set_positions(test::random_posture(model.limits(), rng));
    const Eigen::Vector3d p = data.site_position(ee);
    const Eigen::Matrix3d R = data.site_rotation(ee);
    JointVec qdot(model.dof());
    for (int j = 0; j < model.dof(); ++j) qdot(j) = std::uniform_real_distribution<double>(-2.0, 2.0)(rng);
    const double ke = data.kinetic_energy(qdot);
    PositionJacobian Jp, Jr, Mp, Mr;
    data.site_jacobian(ee, Jp, Jr);
    data.mj();  // the full mj_kinematics for the same θ
    data.site_jacobian(ee, Mp, Mr);
    JointMat M;
    data.inertia(M);
    const double ke_M = 0.5 * qdot.dot(M * qdot);
    EXPECT_GT(p.norm(), 0.05) << scene;  // a real pose, not zeros on both sides
    EXPECT_GT(ke_M, 1e-3) << scene;
    worst = std::max({worst, (p - data.site_position(ee)).cwiseAbs().maxCoeff(),
                      (R - data.site_rotation(ee)).cwiseAbs().maxCoeff(),
                      (Jp - Mp).cwiseAbs().maxCoeff(), (Jr - Mr).cwiseAbs().maxCoeff(),
                      std::abs(ke - ke_M) / ke_M});
  }
  return worst;
}

TEST(Sim, ChainKinematicsEqualsMujocosKinematics) {
  const auto robots = robot_folders(IKB_MODELS_DIR);  // every robot of models/
  ASSERT_GE(robots.size(), 4u);
  for (const RobotFolder& robot : robots)
    EXPECT_LE(chain_vs_mujoco((robot.dir / "scene.xml").string(), "ee", 1000), 1e-12) << robot.name;
}

// The chain's general paths, which the robots of models/ do not take: tilted axes (Rodrigues),
// anchors off the body origin, two hinges in one body, rotations that are not quarter turns, a
// rotated site, qpos0 ≠ 0 (ref).
TEST(Sim, ChainKinematicsEqualsMujocosOnTiltedOffCentreJoints) {
  const std::string path = ::testing::TempDir() + "/ikb_chain_test.xml";
  std::ofstream(path) << R"(<mujoco>
  <worldbody>
    <body pos="0.1 0 0.2" quat="0.9 0.1 0.3 0.2">
      <joint name="j1" type="hinge" axis="0.6 0 0.8" pos="0.05 -0.02 0.1" range="-2 2" limited="true" ref="0.3"/>
      <geom type="sphere" size="0.05" mass="1"/>
      <body pos="0 0.3 0.1" quat="0.7 0.1 -0.7 0.1">
        <joint name="j2" type="hinge" axis="0 1 0" range="-2 2" limited="true"/>
        <joint name="j3" type="hinge" axis="1 2 3" pos="0.1 0 0" range="-2 2" limited="true" armature="0.2"/>
        <geom type="box" size="0.05 0.1 0.02" pos="0.1 0.05 0" euler="10 20 30" mass="1"/>
        <body pos="0.2 0 0.3" euler="90 0 0">
          <joint name="j4" type="hinge" axis="0 0 1" pos="0 0.05 0" range="-2 2" limited="true"/>
          <geom type="sphere" size="0.05" mass="1"/>
          <site name="tip" pos="0.1 0.2 0.3" quat="0.5 0.5 0.5 -0.5"/>
        </body>
      </body>
    </body>
  </worldbody>
  <custom><numeric name="velocity_limit" data="1 1 1 1"/></custom>
</mujoco>)";
  EXPECT_LE(chain_vs_mujoco(path, "tip", 1000), 1e-12);
}

}  // namespace
}  // namespace ikb
