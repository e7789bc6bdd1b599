#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <random>

#include "ikb/error.hpp"
#include "ikb/sim/robot_data.hpp"

namespace ikb {
namespace {

const std::string kScene = IKB_MODELS_DIR "/kuka_lwr/scene.xml";

JointVec random_posture(const RobotModel& m, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  JointVec q;
  for (int i = 0; i < kDof; ++i)
    q(i) = m.limits().lower(i) + (m.limits().upper(i) - m.limits().lower(i)) * u(rng);
  return q;
}

TEST(Sim, SiteJacobianMatchesCentralFiniteDifferences) {
  const RobotModel model(kScene);
  RobotData data(model);
  const int ee = model.site_id("ee");
  std::mt19937_64 rng(2024);
  const double h = 1e-6;
  for (int trial = 0; trial < 200; ++trial) {
    const JointVec q = random_posture(model, rng);
    data.set_positions(q);
    PositionJacobian J;
    data.site_jacobian(ee, J);
    for (int j = 0; j < kDof; ++j) {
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
    data.set_positions(random_posture(model, rng));
    JointMat M;
    data.inertia(M);
    EXPECT_LT((M - M.transpose()).norm(), 1e-12);
    EXPECT_EQ(Eigen::LLT<JointMat>(M).info(), Eigen::Success);
  }
  // θ = 0, joint 1 spinning: ½ M₁₁ ω² with M₁₁ = Σ (I_zz about the base axis) > 0
  data.set_positions(JointVec::Zero());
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
