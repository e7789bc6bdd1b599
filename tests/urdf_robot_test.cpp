// The user's own robot from a URDF alone (scenario `robot:`, sim/urdf_robot.hpp), on the test
// arm tests/data/arm6.urdf: the generated scene against urdfdom (limits), KDL (the flange, with
// ee_offset, at 1000 seeded configurations) and MuJoCo's own URDF importer (every moving body's
// frame and inertia), and every solver of the catalog running on it.
#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include <kdl/chain.hpp>
#include <kdl/chainfksolverpos_recursive.hpp>
#include <kdl/frames.hpp>
#include <kdl/jntarray.hpp>
#include <kdl/tree.hpp>
#include <kdl_parser/kdl_parser.hpp>
#include <urdf_parser/urdf_parser.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <random>

#include "ikb/core/error.hpp"
#include "ikb/runner/registry.hpp"
#include "ikb/runner/run.hpp"
#include "ikb/runner/scenario.hpp"
#include "ikb/sim/model_cache.hpp"
#include "ikb/sim/robot_data.hpp"
#include "ikb/sim/urdf_robot.hpp"

namespace ikb {
namespace {

const std::string kArmUrdf = IKB_SOURCE_DIR "/tests/data/arm6.urdf";
const std::string kArmScenario = IKB_SOURCE_DIR "/tests/data/arm6.yaml";

struct Arm {
  Scenario sc = load_scenario(kArmScenario);
  std::shared_ptr<const RobotModel> model = shared_model(sc.model);
};

JointVec random_posture(const RobotModel& m, std::mt19937& rng) {
  JointVec q(m.dof());
  for (int i = 0; i < m.dof(); ++i)
    q(i) = std::uniform_real_distribution<double>(m.limits().lower(i), m.limits().upper(i))(rng);
  return q;
}

TEST(UrdfRobot, JointsAndLimitsAreTheUrdfs) {
  const Arm arm;
  ASSERT_EQ(arm.sc.dof, 6);
  EXPECT_EQ(arm.sc.urdf, kArmUrdf);
  const auto urdf = urdf::parseURDFFile(kArmUrdf);
  ASSERT_TRUE(urdf);
  const std::vector<std::string> names{"a1", "a2", "a3", "a4", "a5", "a6"};
  EXPECT_EQ(arm.model->joint_names(), names);
  for (int i = 0; i < 6; ++i) {
    const auto& lim = urdf->getJoint(names[static_cast<std::size_t>(i)])->limits;
    EXPECT_EQ(arm.model->limits().lower(i), lim->lower);
    EXPECT_EQ(arm.model->limits().upper(i), lim->upper);
    EXPECT_EQ(arm.model->limits().velocity(i), lim->velocity);
  }
  // the KDL peers' chain defaults to the URDF's root and ee_link
  EXPECT_EQ(arm.sc.params_for(solver_entry("kdl-pinv")).text("base"), "base_link");
  EXPECT_EQ(arm.sc.params_for(solver_entry("kdl-pinv")).text("tip"), "tool_link");
}

// The `ee` site = KDL's frame of tool_link moved by ee_offset, and every moving body = the body of
// the same name in MuJoCo's own import of the URDF, at 1000 seeded configurations.
TEST(UrdfRobot, FlangeMatchesKdlAndBodiesMatchMujocosImporter) {
  const Arm arm;
  KDL::Tree tree;
  ASSERT_TRUE(kdl_parser::treeFromFile(kArmUrdf, tree));
  KDL::Chain chain;
  ASSERT_TRUE(tree.getChain("base_link", "tool_link", chain));
  ASSERT_EQ(chain.getNrOfJoints(), 6u);
  KDL::ChainFkSolverPos_recursive fk(chain);

  std::array<char, 1000> err{};
  mjModel* imported = mj_loadXML(kArmUrdf.c_str(), nullptr, err.data(), static_cast<int>(err.size()));
  ASSERT_NE(imported, nullptr) << err.data();
  mjData* id = mj_makeData(imported);
  ASSERT_EQ(imported->nq, 6);

  const mjModel* m = arm.model->mj();
  RobotData data(*arm.model);
  const int ee = arm.model->site_id("ee");
  std::mt19937 rng(9);
  double worst_site = 0, worst_body = 0;
  for (int trial = 0; trial < 1000; ++trial) {
    const JointVec q = random_posture(*arm.model, rng);
    data.set_positions(q);
    KDL::JntArray kq(6);
    for (int i = 0; i < 6; ++i) kq(static_cast<unsigned>(i)) = q(i);
    KDL::Frame tip;
    ASSERT_GE(fk.JntToCart(kq, tip), 0);
    const KDL::Vector p = tip * KDL::Vector(0, 0, 0.02);  // ee_offset of arm6.yaml
    worst_site = std::max(worst_site, (data.site_position(ee) - Eigen::Vector3d(p.x(), p.y(), p.z())).norm());
    Eigen::Matrix3d r;
    for (int a = 0; a < 3; ++a)
      for (int b = 0; b < 3; ++b) r(a, b) = tip.M(a, b);
    worst_site = std::max(worst_site, (data.site_rotation(ee) - r).cwiseAbs().maxCoeff());

    for (int i = 0; i < 6; ++i) id->qpos[i] = q(i);
    mj_kinematics(imported, id);
    for (int b = 1; b < m->nbody; ++b) {
      const int ib = mj_name2id(imported, mjOBJ_BODY, mj_id2name(m, mjOBJ_BODY, b));
      ASSERT_GE(ib, 0) << mj_id2name(m, mjOBJ_BODY, b);
      for (int k = 0; k < 3; ++k) worst_body = std::max(worst_body, std::abs(data.mj()->xpos[3 * b + k] - id->xpos[3 * ib + k]));
      for (int k = 0; k < 9; ++k) worst_body = std::max(worst_body, std::abs(data.mj()->xmat[9 * b + k] - id->xmat[9 * ib + k]));
    }
  }
  EXPECT_LT(worst_site, 1e-9);
  EXPECT_LT(worst_body, 1e-12);

  // masses, centres of mass and principal inertias (camera_link and tool_link fused in)
  for (int b = 1; b < m->nbody; ++b) {
    const int ib = mj_name2id(imported, mjOBJ_BODY, mj_id2name(m, mjOBJ_BODY, b));
    SCOPED_TRACE(mj_id2name(m, mjOBJ_BODY, b));
    EXPECT_NEAR(m->body_mass[b], imported->body_mass[ib], 1e-12);
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(m->body_ipos[3 * b + k], imported->body_ipos[3 * ib + k], 1e-9);
    std::array<double, 3> a{}, c{};
    std::copy_n(m->body_inertia + 3 * b, 3, a.begin());
    std::copy_n(imported->body_inertia + 3 * ib, 3, c.begin());
    std::sort(a.begin(), a.end());
    std::sort(c.begin(), c.end());
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(a[k], c[k], 1e-9);
  }
  EXPECT_NEAR(m->body_mass[m->nbody - 1], 0.2 + 0.1, 1e-12);  // link_6 + tool_link (flange is massless)
  mj_deleteData(id);
  mj_deleteModel(imported);
}

// Every solver of the catalog runs on the URDF arm (the KDL peers get the URDF and the offset
// through SolverContext): no NaN, no limit crossed, and the exact and damped ones track the circle.
TEST(UrdfRobot, EverySolverRunsOnIt) {
  Arm arm;
  for (const auto* entry : solver_catalog()) {
    SCOPED_TRACE(entry->name);
    const RunResult r = run_kinematic(arm.sc, *arm.model, entry->name);
    EXPECT_EQ(r.summary.status, "ok");
    for (const auto& row : r.trace) ASSERT_TRUE(row.q.allFinite() && row.dq.allFinite());
    EXPECT_EQ(r.summary.metric("position_limit_violations"), 0);
    // qp-pdnn with the paper's one network step lags by ~2 cm; transpose with g = 0.2 does not track
    const bool tracks = (entry->kind == SolverKind::exact || entry->kind == SolverKind::damped) && entry->name != "qp-pdnn";
    EXPECT_LT(r.summary.metric("mean_error_m"), tracks ? 1e-3 : entry->name == "qp-pdnn" ? 3e-2 : 0.2);
  }
}

TEST(UrdfRobot, ModelKeyRoundTrips) {
  UrdfRobotSpec spec{"a/b c.urdf", "tool|x", Eigen::Vector3d(0.1, -2e-3, 1.0 / 3)}, back;
  spec.ee_link = "tool";
  ASSERT_TRUE(parse_urdf_model_key(urdf_model_key(spec), back));
  EXPECT_EQ(back.urdf, spec.urdf);
  EXPECT_EQ(back.ee_link, spec.ee_link);
  EXPECT_EQ(back.ee_offset, spec.ee_offset);
  EXPECT_FALSE(parse_urdf_model_key("models/kuka_lwr/scene.xml", back));
}

}  // namespace
}  // namespace ikb
