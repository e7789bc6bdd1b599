// The reach of an arm whose shoulder sits off joint 1's axis (tests/data/offset_shoulder.urdf:
// 0.26 m): R is the largest shoulder-to-flange distance with the shoulder on its arc, and a
// brute-force inverse kinematics (damped least squares from 64 seeded starts, within the limits)
// agrees with the rule on both sides of the boundary.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <random>

#include "ikb/sim/robot_data.hpp"
#include "ikb/sim/robot_model.hpp"
#include "ikb/sim/urdf_robot.hpp"

namespace ikb {
namespace {

const RobotModel& offset_arm() {
  static const RobotModel model = [] {
    UrdfRobotSpec spec;
    spec.urdf = IKB_SOURCE_DIR "/tests/data/offset_shoulder.urdf";
    spec.ee_link = "tool0";
    return RobotModel(spec.urdf, read_urdf_arm(spec).mjcf);
  }();
  return model;
}

// The smallest distance to `target` that 64 seeded damped-least-squares descents reach.
double brute_force_distance(const RobotModel& model, const Eigen::Vector3d& target) {
  RobotData data(model);
  const int ee = model.site_id("ee");
  const JointLimits& lim = model.limits();
  PositionJacobian J(3, model.dof());
  std::mt19937 rng(11);
  double best = INFINITY;
  for (int start = 0; start < 64; ++start) {
    JointVec q(model.dof());
    for (int j = 0; j < q.size(); ++j) q(j) = std::uniform_real_distribution<double>(lim.lower(j), lim.upper(j))(rng);
    for (int it = 0; it < 400; ++it) {
      data.set_positions(q);
      const Eigen::Vector3d e = target - data.site_position(ee);
      best = std::min(best, e.norm());
      data.site_jacobian(ee, J);
      const Eigen::Matrix3d A = J * J.transpose() + 1e-6 * Eigen::Matrix3d::Identity();
      q = (q + JointVec(J.transpose() * A.ldlt().solve(e))).cwiseMax(lim.lower).cwiseMin(lim.upper);
    }
  }
  return best;
}

TEST(OffsetShoulderReach, RIsTheLargestDistanceFromTheShoulderOnItsArc) {
  const RobotModel& model = offset_arm();
  const ArmReach& reach = model.reach();
  ASSERT_TRUE(reach.revolute_base);
  // the shoulder is 0.26 m off joint 1's axis
  EXPECT_NEAR(reach.radial(reach.shoulder).norm(), 0.26, 1e-9);
  RobotData data(model);
  const int ee = model.site_id("ee");
  std::mt19937 rng(5);
  double farthest = 0, farthest_fixed = 0;
  for (int trial = 0; trial < 20000; ++trial) {
    JointVec q(model.dof());
    for (int j = 0; j < q.size(); ++j)
      q(j) = std::uniform_real_distribution<double>(model.limits().lower(j), model.limits().upper(j))(rng);
    data.set_positions(q);
    farthest = std::max(farthest, (data.site_position(ee) - reach.shoulder_at(q(0))).norm());
    farthest_fixed = std::max(farthest_fixed, (data.site_position(ee) - reach.shoulder).norm());
  }
  EXPECT_LE(farthest, reach.radius + 1e-7);
  EXPECT_GT(farthest, 0.97 * reach.radius);
  // measured from the shoulder at θ₁ = 0, the flange gets ~2 × 0.26 m farther: the old rule's error
  EXPECT_GT(farthest_fixed, reach.radius + 0.4);
}

TEST(OffsetShoulderReach, BruteForceIkAgreesOnBothSidesOfTheBoundary) {
  const RobotModel& model = offset_arm();
  const ArmReach& reach = model.reach();
  for (const double q1 : {0.0, 0.8, -1.9}) {
    SCOPED_TRACE(q1);
    // outwards from the shoulder at θ₁ = q1, horizontally, away from joint 1's axis
    const Eigen::Vector3d s = reach.shoulder_at(q1);
    const Eigen::Vector3d u = reach.radial(s).normalized();
    const Eigen::Vector3d inside = s + (reach.radius - 0.01) * u, beyond = s + (reach.radius + 0.05) * u;
    EXPECT_NEAR(reach.beyond(inside), -0.01, 1e-9);
    EXPECT_NEAR(reach.beyond(beyond), 0.05, 1e-9);
    EXPECT_LT(brute_force_distance(model, inside), 1e-4);
    EXPECT_NEAR(brute_force_distance(model, beyond), 0.05, 0.005);
  }
}

}  // namespace
}  // namespace ikb
