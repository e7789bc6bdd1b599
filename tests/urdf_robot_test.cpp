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
  UrdfRobotSpec spec, back;
  spec.urdf = "a/b|c d.urdf";  // a '|' in the path is read back
  spec.ee_link = "tool";
  spec.ee_offset = Eigen::Vector3d(0.1, -2e-3, 1.0 / 3);
  spec.base_link = "torso";
  spec.fixed_joints = {{"finger_left", 0.01}, {"wrist_2", -1.0 / 3}};
  ASSERT_TRUE(parse_urdf_model_key(urdf_model_key(spec), back));
  EXPECT_EQ(back.urdf, spec.urdf);
  EXPECT_EQ(back.ee_link, spec.ee_link);
  EXPECT_EQ(back.ee_offset, spec.ee_offset);
  EXPECT_EQ(back.base_link, spec.base_link);
  EXPECT_EQ(back.fixed_joints, spec.fixed_joints);
  spec.fixed_joints.clear();
  spec.base_link.clear();
  ASSERT_TRUE(parse_urdf_model_key(urdf_model_key(spec), back));
  EXPECT_TRUE(back.fixed_joints.empty() && back.base_link.empty());
  EXPECT_FALSE(parse_urdf_model_key("models/kuka_lwr/scene.xml", back));
}

// Real robots' URDFs, in the shapes a user brings (tests/data/): the chain base -> ee_link is
// KDL's Tree::getChain, whatever else the tree holds.
struct RealShape {
  const char* file;
  const char* ee_link;
  const char* base_link;  // "" = the root
  std::vector<std::string> chain;
};

const std::vector<RealShape>& real_shapes() {
  static const std::vector<RealShape> shapes{
      // a 7-joint arm with a fixed side branch (a camera mast) and a two-finger gripper whose
      // fingers are prismatic, the second mimicking the first
      {"tree_gripper.urdf", "flange", "", {"j1", "j2", "j3", "j4", "j5", "j6", "j7"}},
      // a 6-joint arm whose joints 1, 4 and 6 are continuous, with a revolute finger
      {"continuous6.urdf", "tool0", "", {"shoulder_pan", "shoulder_lift", "elbow", "wrist_1", "wrist_2", "wrist_3"}},
      // two 3-joint arms on a torso that turns (mimic fingers on each): the left arm from the torso
      {"two_arms.urdf", "left_tool", "torso", {"left_1", "left_2", "left_3"}},
  };
  return shapes;
}

std::string data_file(const char* name) { return std::string(IKB_SOURCE_DIR "/tests/data/") + name; }

TEST(UrdfRobot, RealShapesLoadAsKdlsTreeToChain) {
  for (const auto& shape : real_shapes()) {
    UrdfRobotSpec spec;
    spec.urdf = data_file(shape.file);
    spec.ee_link = shape.ee_link;
    spec.base_link = shape.base_link;
    const UrdfArm arm = read_urdf_arm(spec);
    EXPECT_EQ(arm.joints, shape.chain) << shape.file;
    EXPECT_FALSE(arm.held.empty()) << shape.file << ": every shape has joints off the chain";
    const RobotModel model(spec.urdf, arm.mjcf);
    RobotData data(model);
    KDL::Tree tree;
    ASSERT_TRUE(kdl_parser::treeFromFile(spec.urdf, tree)) << shape.file;
    KDL::Chain chain;
    ASSERT_TRUE(tree.getChain(arm.root_link, shape.ee_link, chain)) << shape.file;
    ASSERT_EQ(chain.getNrOfJoints(), shape.chain.size());
    KDL::ChainFkSolverPos_recursive fk(chain);
    std::mt19937 rng(5);
    const int site = model.site_id("ee");
    for (int k = 0; k < 300; ++k) {
      JointVec q(model.dof());
      KDL::JntArray a(chain.getNrOfJoints());
      for (int i = 0; i < model.dof(); ++i) {
        const double lo = std::max(model.limits().lower(i), -4.0), hi = std::min(model.limits().upper(i), 4.0);
        a(static_cast<unsigned>(i)) = q(i) = std::uniform_real_distribution<double>(lo, hi)(rng);
      }
      KDL::Frame F;
      ASSERT_GE(fk.JntToCart(a, F), 0);
      data.set_positions(q);
      const Eigen::Vector3d p = data.site_position(site);
      const Eigen::Matrix3d R = data.site_rotation(site);
      for (int r = 0; r < 3; ++r) {
        EXPECT_NEAR(p(r), F.p(r), 1e-9) << shape.file;
        for (int c = 0; c < 3; ++c) EXPECT_NEAR(R(r, c), F.M(r, c), 1e-9) << shape.file;
      }
    }
  }
}

// Continuous joints are unbounded (limits ±inf) with the URDF's velocity limit; the others keep
// their range.
TEST(UrdfRobot, ContinuousJointsAreUnbounded) {
  UrdfRobotSpec spec;
  spec.urdf = data_file("continuous6.urdf");
  spec.ee_link = "tool0";
  const RobotModel model(spec.urdf, read_urdf_arm(spec).mjcf);
  for (int i : {0, 3, 5}) {
    EXPECT_EQ(model.limits().lower(i), -INFINITY) << i;
    EXPECT_EQ(model.limits().upper(i), INFINITY) << i;
    EXPECT_EQ(model.limits().velocity(i), 3.15) << i;
  }
  EXPECT_EQ(model.limits().lower(1), -3.14);
  EXPECT_EQ(model.limits().upper(2), 2.5);
  EXPECT_TRUE(std::isfinite(model.reach().radius));
  EXPECT_GT(model.reach().radius, 0.5);
}

// A held joint's value moves the links below it (their mass joins the body they hang from),
// never the chain.
TEST(UrdfRobot, HeldJointsMoveTheirSubtreeOnly) {
  UrdfRobotSpec spec;
  spec.urdf = data_file("tree_gripper.urdf");
  spec.ee_link = "flange";
  const RobotModel at_zero(spec.urdf, read_urdf_arm(spec).mjcf);
  spec.fixed_joints = {{"finger_left", 0.04}};
  const RobotModel opened(spec.urdf, read_urdf_arm(spec).mjcf);
  RobotData a(at_zero), b(opened);
  JointVec q = JointVec::Constant(7, 0.3);
  a.set_positions(q);
  b.set_positions(q);
  EXPECT_EQ(a.site_position(at_zero.site_id("ee")), b.site_position(opened.site_id("ee")));
  const mjModel* ma = at_zero.mj();
  const mjModel* mb = opened.mj();
  const int body = mj_name2id(ma, mjOBJ_BODY, "link7");
  ASSERT_GE(body, 0);
  EXPECT_DOUBLE_EQ(ma->body_mass[body], mb->body_mass[body]);
  EXPECT_GT(std::abs(ma->body_ipos[3 * body + 1] - mb->body_ipos[3 * body + 1]), 1e-4);  // the finger moved along y
  spec.fixed_joints = {{"j3", 0.1}};
  EXPECT_THROW(read_urdf_arm(spec), InputError);  // on the chain: it moves
  spec.fixed_joints = {{"finger_left", 1.0}};
  EXPECT_THROW(read_urdf_arm(spec), InputError);  // outside its limits
}

// A URDF without <inertial>: the scene compiles with placeholders, the links are listed, a
// kinematic run works with H and leaves the *_true metrics null.
TEST(UrdfRobot, NoInertialsRunKinematicOnly) {
  const std::string yaml = data_file("no_inertia.yaml");
  const Scenario sc = load_scenario(yaml);
  const auto model = shared_model(sc.model);
  EXPECT_EQ(model->massless_links().size(), 3u);
  const RunResult r = run(sc, *model, "dls");
  EXPECT_EQ(r.summary.status, "ok");
  EXPECT_TRUE(std::isnan(r.summary.metric("mean_kinetic_energy_true")));
  EXPECT_GT(r.summary.metric("mean_kinetic_energy"), 0);
  EXPECT_LT(r.summary.metric("mean_error_m"), 1e-3);
  try {
    load_scenario_with(yaml, {{"H", "mass"}});
    ADD_FAILURE() << "H: mass accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("has no <inertial>"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace ikb
