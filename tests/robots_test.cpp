// The same checks over every robot folder models/<robot>/ (robot_folders: a folder added there is
// checked with no edit here): the URDF (source of truth, read with urdfdom and kdl_parser/KDL), the
// MuJoCo scene (read with MuJoCo's own mj_loadXML and mj_kinematics, not through RobotModel) and,
// for the robots whose published figures are written here (published_figures), those figures:
//   * the scene's shape: joints joint_1..n (hinge, limited), site `ee` on link_n, floor, light,
//     camera `overview`, one position servo per joint, numerics velocity_limit/effort_limit;
//   * MuJoCo `ee` vs KDL FK of the chain base_link -> flange vs the manufacturer's DH table, at
//     2000 seeded configurations within the limits, to 1e-9 m and 1e-9 rad;
//   * joint limits (position, velocity, effort): urdfdom = MJCF = the published values;
//   * masses and inertials: urdfdom = MJCF, total = the source's; CoMs in motion, MuJoCo = KDL;
//   * scenarios/<robot>/figure8.yaml (where there is one): the initial posture's flange is 2-5 cm
//     from r_d(0).
// A folder without published figures gets every check that compares its own files.
// The build passes IKB_SOURCE_DIR, the absolute path of the repository, as a string literal.

#include <gtest/gtest.h>

#include <mujoco/mujoco.h>
#include <yaml-cpp/yaml.h>

#include <kdl/chain.hpp>
#include <kdl/chainfksolverpos_recursive.hpp>
#include <kdl/frames.hpp>
#include <kdl/jntarray.hpp>
#include <kdl/tree.hpp>
#include <kdl_parser/kdl_parser.hpp>
#include <urdf_parser/urdf_parser.h>

#include "ikb/runner/robots.hpp"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <memory>
#include <numeric>
#include <random>
#include <string>
#include <vector>

#ifndef IKB_SOURCE_DIR
#error "IKB_SOURCE_DIR (absolute path of the repository) must be defined by the build"
#endif

namespace {

constexpr double kPi = 3.14159265358979323846;

// One DH row. Standard: T_i = Rz(θ_i) Tz(d) Tx(a) Rx(α). Modified (Craig): T_i = Rx(α) Tx(a)
// Rz(θ_i) Tz(d), with (a, α) = (a_{i-1}, α_{i-1}). A row past the last joint is fixed (θ = 0).
struct DhRow {
  double a, d, alpha;
};

struct RobotSpec {
  std::string dir;    // models/<dir>/, scenarios/<dir>/figure8.yaml
  std::string urdf;   // file name in models/<dir>/
  bool modified_dh = false;   // Craig's convention
  std::vector<DhRow> dh;  // n rows, plus one fixed flange row for the modified convention
  // Published limits, as in the model files' headers.
  std::vector<double> lower, upper, velocity, effort;  // rad, rad/s, N m
  double moving_mass = 0;  // kg, the links' total as in the source of the inertials
  bool published() const { return !dh.empty(); }  // false: a folder without figures written here
};

// gtest names a failing case by its robot rather than by a byte dump.
void PrintTo(const RobotSpec& s, std::ostream* os) { *os << s.dir; }

std::vector<double> repeat(std::initializer_list<std::pair<int, double>> runs) {
  std::vector<double> out;
  for (const auto& [count, value] : runs) out.insert(out.end(), count, value);
  return out;
}
std::vector<double> deg(std::vector<double> v) {
  for (double& x : v) x *= kPi / 180.0;
  return v;
}
std::vector<double> negated(std::vector<double> v) {
  for (double& x : v) x = -x;
  return v;
}

std::vector<RobotSpec> published_figures() {
  const double h = kPi / 2;
  std::vector<RobotSpec> r;
  {  // models/kuka_lwr/README.md (Robotics Toolbox `lwr`); CentroEPiaggio lwr_description limits
    const auto pos = deg({170, 120, 170, 120, 170, 120, 170});
    r.push_back({"kuka_lwr", "kuka_lwr.urdf", false,
                 {{0, 0.3105, h}, {0, 0, -h}, {0, 0.4, -h}, {0, 0, h}, {0, 0.39, h}, {0, 0, -h}, {0, 0.078, 0}},
                 negated(pos), pos, deg({110, 110, 128, 128, 204, 184, 184}),
                 {176, 176, 100, 100, 100, 38, 38}, 17.5});
  }
  {  // KUKA link offsets 0.36 / 0.42 / 0.40 / 0.126 m as the standard DH of the iiwa_stack frames;
     // KUKA data-sheet limits; Drake iiwa14 masses (estimates)
    const auto pos = deg({170, 120, 170, 120, 170, 120, 175});
    r.push_back({"kuka_iiwa14", "kuka_iiwa14.urdf", false,
                 {{0, 0.36, -h}, {0, 0, h}, {0, 0.42, h}, {0, 0, -h}, {0, 0.40, -h}, {0, 0, h}, {0, 0.126, 0}},
                 negated(pos), pos, deg({85, 85, 100, 75, 130, 135, 135}),
                 {320, 320, 176, 176, 110, 40, 40}, 25.61});
  }
  // Franka's modified DH and limits (franka_description); Gaz et al. 2019 masses
  r.push_back({"franka_panda", "franka_panda.urdf", true,
               {{0, 0.333, 0}, {0, 0, -h}, {0, 0.316, h}, {0.0825, 0, h}, {-0.0825, 0.384, -h},
                {0, 0, h}, {0.088, 0, h}, {0, 0.107, 0}},
               {-2.8973, -1.7628, -2.8973, -3.0718, -2.8973, -0.0175, -2.8973},
               {2.8973, 1.7628, 2.8973, -0.0698, 2.8973, 3.7525, 2.8973},
               repeat({{4, 2.175}, {3, 2.61}}), repeat({{4, 87}, {3, 12}}),
               4.970684 + 0.646926 + 3.228604 + 3.587895 + 1.225946 + 1.666555 + 0.735522});
  // UR's nominal DH of the UR5e; UR5e manual limits (elbow +-pi, see models/ur5e/ur5e.urdf); UR masses
  r.push_back({"ur5e", "ur5e.urdf", false,
               {{0, 0.1625, h}, {-0.425, 0, 0}, {-0.3922, 0, 0}, {0, 0.1333, h}, {0, 0.0997, -h}, {0, 0.0996, 0}},
               {-2 * kPi, -2 * kPi, -kPi, -2 * kPi, -2 * kPi, -2 * kPi},
               {2 * kPi, 2 * kPi, kPi, 2 * kPi, 2 * kPi, 2 * kPi}, repeat({{6, kPi}}),
               repeat({{3, 150}, {3, 28}}), 3.761 + 8.058 + 2.846 + 1.37 + 1.3 + 0.365});
  return r;
}

// Every folder of models/: its published figures where published_figures() has them, else its
// name and its URDF (the folder's one *.urdf) only.
std::vector<RobotSpec> robot_cases() {
  const std::vector<RobotSpec> published = published_figures();
  std::vector<RobotSpec> out;
  for (const ikb::RobotFolder& f : ikb::robot_folders(IKB_SOURCE_DIR "/models")) {
    const auto p = std::find_if(published.begin(), published.end(), [&](const RobotSpec& r) { return r.dir == f.name; });
    if (p != published.end()) {
      out.push_back(*p);
      continue;
    }
    RobotSpec s;
    s.dir = f.name;
    for (const auto& e : std::filesystem::directory_iterator(f.dir))
      if (e.path().extension() == ".urdf") s.urdf = e.path().filename().string();
    out.push_back(s);
  }
  return out;
}

Eigen::Matrix4d dh_forward_kinematics(const RobotSpec& s, const std::vector<double>& q) {
  Eigen::Matrix4d t = Eigen::Matrix4d::Identity();
  for (std::size_t i = 0; i < s.dh.size(); ++i) {
    const double th = i < q.size() ? q[i] : 0.0;
    const Eigen::Affine3d rz(Eigen::AngleAxisd(th, Eigen::Vector3d::UnitZ()));
    const Eigen::Affine3d rx(Eigen::AngleAxisd(s.dh[i].alpha, Eigen::Vector3d::UnitX()));
    const Eigen::Affine3d tz(Eigen::Translation3d(0, 0, s.dh[i].d));
    const Eigen::Affine3d tx(Eigen::Translation3d(s.dh[i].a, 0, 0));
    t = t * (s.modified_dh ? rx * tx * rz * tz : rz * tz * tx * rx).matrix();
  }
  return t;
}

std::string joint_name(int i) { return "joint_" + std::to_string(i + 1); }
std::string link_name(int i) { return "link_" + std::to_string(i + 1); }

struct MjModelDeleter {
  void operator()(mjModel* m) const { mj_deleteModel(m); }
};
struct MjDataDeleter {
  void operator()(mjData* d) const { mj_deleteData(d); }
};

// The model files of one robot, loaded by every library the checks compare.
class RobotFiles : public ::testing::TestWithParam<RobotSpec> {
 protected:
  void SetUp() override {
    const RobotSpec& s = GetParam();
    dir_ = std::string(IKB_SOURCE_DIR) + "/models/" + s.dir;
    ASSERT_FALSE(s.urdf.empty()) << dir_ << ": no *.urdf";
    scene_ = dir_ + "/scene.xml";
    urdf_path_ = dir_ + "/" + s.urdf;
    char err[1000] = "";
    model_.reset(mj_loadXML(scene_.c_str(), nullptr, err, sizeof err));
    ASSERT_NE(model_, nullptr) << "mj_loadXML(" << scene_ << ") failed: " << err;
    data_.reset(mj_makeData(model_.get()));
    n_ = model_->njnt;
    if (s.published()) {
      ASSERT_EQ(n_, static_cast<int>(s.lower.size())) << "joints against the published table";
    }
    urdf_ = urdf::parseURDFFile(urdf_path_);
    ASSERT_NE(urdf_, nullptr) << "urdf::parseURDFFile(" << urdf_path_ << ") failed";
    ASSERT_TRUE(kdl_parser::treeFromFile(urdf_path_, tree_)) << "kdl_parser failed on " << urdf_path_;
    ASSERT_TRUE(tree_.getChain("base_link", "flange", chain_)) << "no chain base_link -> flange";
    ASSERT_EQ(model_->njnt, n_);
    ASSERT_EQ(model_->nq, n_);
    ASSERT_EQ(model_->nv, n_);
    for (int i = 0; i < n_; ++i)
      ASSERT_EQ(mj_name2id(model_.get(), mjOBJ_JOINT, joint_name(i).c_str()), i) << joint_name(i);
    ee_ = mj_name2id(model_.get(), mjOBJ_SITE, "ee");
    ASSERT_GE(ee_, 0) << "site 'ee' missing in " << scene_;
  }

  std::vector<double> random_configuration(std::mt19937_64& rng) const {
    std::vector<double> q(n_);
    for (int i = 0; i < n_; ++i)
      q[i] = std::uniform_real_distribution<double>(model_->jnt_range[2 * i], model_->jnt_range[2 * i + 1])(rng);
    return q;
  }

  void mujoco_kinematics(const std::vector<double>& q) {
    mj_resetData(model_.get(), data_.get());
    for (int i = 0; i < n_; ++i) data_->qpos[i] = q[i];
    mj_kinematics(model_.get(), data_.get());
  }
  Eigen::Vector3d ee_position() const { return Eigen::Map<const Eigen::Vector3d>(data_->site_xpos + 3 * ee_); }
  Eigen::Matrix3d ee_rotation() const {
    return Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(data_->site_xmat + 9 * ee_);
  }

  int n_ = 0;
  std::string dir_, scene_, urdf_path_;
  std::unique_ptr<mjModel, MjModelDeleter> model_;
  std::unique_ptr<mjData, MjDataDeleter> data_;
  urdf::ModelInterfaceSharedPtr urdf_;
  KDL::Tree tree_;
  KDL::Chain chain_;
  int ee_ = -1;
};

TEST_P(RobotFiles, SceneHasTheLwrShape) {
  const mjModel* m = model_.get();
  for (int i = 0; i < n_; ++i) {
    EXPECT_EQ(m->jnt_type[i], mjJNT_HINGE) << joint_name(i);
    EXPECT_TRUE(m->jnt_limited[i]) << joint_name(i);
    EXPECT_GT(m->dof_damping[i], 0.0) << joint_name(i);
  }
  EXPECT_EQ(m->site_bodyid[ee_], mj_name2id(m, mjOBJ_BODY, link_name(n_ - 1).c_str()));
  EXPECT_GE(mj_name2id(m, mjOBJ_CAMERA, "overview"), 0);
  EXPECT_GE(mj_name2id(m, mjOBJ_GEOM, "floor"), 0);
  EXPECT_GE(m->nlight, 1);
  EXPECT_DOUBLE_EQ(m->opt.timestep, 0.001);
  ASSERT_EQ(m->nu, n_);  // one joint-position servo per joint, actuator i on joint i
  for (int i = 0; i < n_; ++i) {
    EXPECT_EQ(m->actuator_trntype[i], mjTRN_JOINT);
    EXPECT_EQ(m->actuator_trnid[2 * i], i) << "actuator " << i;
    EXPECT_EQ(m->actuator_biasprm[mjNBIAS * i + 1], -m->actuator_gainprm[mjNGAIN * i]) << "kp, actuator " << i;
  }
}

TEST_P(RobotFiles, KdlChainIsJoint1ToJointN) {
  ASSERT_EQ(chain_.getNrOfJoints(), static_cast<unsigned>(n_));
  int joint = 0;
  for (unsigned s = 0; s < chain_.getNrOfSegments(); ++s) {
    const KDL::Segment& seg = chain_.getSegment(s);
    if (seg.getJoint().getType() == KDL::Joint::None) continue;
    ASSERT_LT(joint, n_);
    EXPECT_EQ(seg.getJoint().getName(), joint_name(joint));
    EXPECT_EQ(seg.getName(), link_name(joint));
    ++joint;
  }
  EXPECT_EQ(joint, n_);
}

// Rotation angle between two rotation matrices, accurate near 0 (Eigen goes through a quaternion).
double angle_between(const Eigen::Matrix3d& a, const Eigen::Matrix3d& b) {
  return Eigen::AngleAxisd(Eigen::Quaterniond(a.transpose() * b).normalized()).angle();
}

TEST_P(RobotFiles, ForwardKinematicsAgreeMujocoKdlDh) {
  KDL::ChainFkSolverPos_recursive fk(chain_);
  std::mt19937_64 rng(20261213);
  constexpr int kSamples = 2000;
  constexpr double kTol = 1e-9;
  double pos_kdl = 0, rot_kdl = 0, pos_dh = 0, rot_dh = 0;
  for (int k = 0; k < kSamples; ++k) {
    const auto q = random_configuration(rng);
    mujoco_kinematics(q);
    KDL::JntArray jq(n_);
    for (int i = 0; i < n_; ++i) jq(i) = q[i];
    KDL::Frame f;
    ASSERT_GE(fk.JntToCart(jq, f), 0);
    Eigen::Matrix3d rk;
    for (int a = 0; a < 3; ++a)
      for (int b = 0; b < 3; ++b) rk(a, b) = f.M(a, b);
    pos_kdl = std::max(pos_kdl, (ee_position() - Eigen::Vector3d(f.p.x(), f.p.y(), f.p.z())).norm());
    rot_kdl = std::max(rot_kdl, angle_between(ee_rotation(), rk));
    if (!GetParam().published()) continue;
    const Eigen::Matrix4d t = dh_forward_kinematics(GetParam(), q);
    pos_dh = std::max(pos_dh, (ee_position() - t.block<3, 1>(0, 3)).norm());
    rot_dh = std::max(rot_dh, angle_between(ee_rotation(), t.block<3, 3>(0, 0)));
  }
  EXPECT_LE(pos_kdl, kTol) << "MuJoCo ee vs KDL flange position, m";
  EXPECT_LE(rot_kdl, kTol) << "MuJoCo ee vs KDL flange orientation, rad";
  EXPECT_LE(pos_dh, kTol) << "MuJoCo ee vs the published DH table, m";
  EXPECT_LE(rot_dh, kTol) << "MuJoCo ee vs the published DH table, rad";
  std::cout << GetParam().dir << ": max over " << kSamples << " configurations: MuJoCo vs KDL "
            << pos_kdl << " m, " << rot_kdl << " rad; MuJoCo vs DH "
            << (GetParam().published() ? std::to_string(pos_dh) + " m, " + std::to_string(rot_dh) + " rad"
                                       : std::string("(no published DH table)"))
            << "\n";
}

TEST_P(RobotFiles, LimitsAgreeUrdfMjcfPublished) {
  const RobotSpec& s = GetParam();
  const int vel = mj_name2id(model_.get(), mjOBJ_NUMERIC, "velocity_limit");
  const int eff = mj_name2id(model_.get(), mjOBJ_NUMERIC, "effort_limit");
  ASSERT_GE(vel, 0);
  ASSERT_GE(eff, 0);
  ASSERT_EQ(model_->numeric_size[vel], n_);
  ASSERT_EQ(model_->numeric_size[eff], n_);
  constexpr double kTol = 1e-12;
  for (int i = 0; i < n_; ++i) {
    SCOPED_TRACE(joint_name(i));
    const auto joint = urdf_->getJoint(joint_name(i));
    ASSERT_NE(joint, nullptr);
    ASSERT_EQ(joint->type, urdf::Joint::REVOLUTE);
    ASSERT_NE(joint->limits, nullptr);
    const urdf::JointLimits& l = *joint->limits;
    EXPECT_NEAR(model_->jnt_range[2 * i], l.lower, kTol);
    EXPECT_NEAR(model_->jnt_range[2 * i + 1], l.upper, kTol);
    EXPECT_NEAR(model_->numeric_data[model_->numeric_adr[vel] + i], l.velocity, kTol);
    EXPECT_NEAR(model_->numeric_data[model_->numeric_adr[eff] + i], l.effort, kTol);
    EXPECT_NEAR(model_->actuator_forcerange[2 * i + 1], l.effort, kTol) << "servo force limit";
    if (!s.published()) continue;
    EXPECT_NEAR(l.lower, s.lower[i], kTol);
    EXPECT_NEAR(l.upper, s.upper[i], kTol);
    EXPECT_NEAR(l.velocity, s.velocity[i], kTol);
    EXPECT_NEAR(l.effort, s.effort[i], kTol);
  }
}

// A link's inertia about its CoM in the link frame, from urdfdom (tensor in the <origin rpy> axes).
Eigen::Matrix3d urdf_inertia(const urdf::Inertial& in) {
  const Eigen::Matrix3d r =
      Eigen::Quaterniond(in.origin.rotation.w, in.origin.rotation.x, in.origin.rotation.y, in.origin.rotation.z)
          .toRotationMatrix();
  Eigen::Matrix3d local;
  local << in.ixx, in.ixy, in.ixz, in.ixy, in.iyy, in.iyz, in.ixz, in.iyz, in.izz;
  return r * local * r.transpose();
}

// The same from MuJoCo: principal moments body_inertia in the frame body_iquat.
Eigen::Matrix3d mujoco_inertia(const mjModel* m, int b) {
  mjtNum rq[9];
  mju_quat2Mat(rq, m->body_iquat + 4 * b);
  const Eigen::Matrix3d r = Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(rq);
  return r * Eigen::Map<const Eigen::Vector3d>(m->body_inertia + 3 * b).asDiagonal() * r.transpose();
}

TEST_P(RobotFiles, InertialsAgreeUrdfMjcf) {
  constexpr double kTol = 1e-9;
  double urdf_total = 0.0;
  for (int i = 0; i < n_; ++i) {
    SCOPED_TRACE(link_name(i));
    const auto link = urdf_->getLink(link_name(i));
    ASSERT_NE(link, nullptr);
    ASSERT_NE(link->inertial, nullptr);
    const int b = mj_name2id(model_.get(), mjOBJ_BODY, link_name(i).c_str());
    ASSERT_GE(b, 1);
    const urdf::Vector3& c = link->inertial->origin.position;
    urdf_total += link->inertial->mass;
    EXPECT_NEAR(model_->body_mass[b], link->inertial->mass, kTol);
    EXPECT_LE((Eigen::Map<const Eigen::Vector3d>(model_->body_ipos + 3 * b) - Eigen::Vector3d(c.x, c.y, c.z))
                  .cwiseAbs()
                  .maxCoeff(),
              kTol);
    EXPECT_LE((mujoco_inertia(model_.get(), b) - urdf_inertia(*link->inertial)).cwiseAbs().maxCoeff(), kTol);
  }
  const double mj_total = std::accumulate(model_->body_mass + 1, model_->body_mass + model_->nbody, 0.0);
  EXPECT_NEAR(mj_total, urdf_total, kTol) << "no mass outside link_1..link_n";
  if (GetParam().published()) {
    EXPECT_NEAR(urdf_total, GetParam().moving_mass, kTol);
  }
}

// The inertial frames move alike: every link's CoM and frame origin, MuJoCo vs KDL, at seeded
// configurations (KDL's segment inertia is the URDF's, in the segment's tip = link frame).
TEST_P(RobotFiles, CentresOfMassAgreeMujocoKdl) {
  KDL::ChainFkSolverPos_recursive fk(chain_);
  std::mt19937_64 rng(7);
  constexpr double kTol = 1e-9;
  for (int k = 0; k < 20; ++k) {
    const auto q = random_configuration(rng);
    mujoco_kinematics(q);
    KDL::JntArray jq(n_);
    for (int i = 0; i < n_; ++i) jq(i) = q[i];
    for (unsigned s = 0; s < chain_.getNrOfSegments(); ++s) {
      const KDL::Segment& seg = chain_.getSegment(s);
      if (seg.getJoint().getType() == KDL::Joint::None) continue;  // flange: massless
      KDL::Frame f;
      ASSERT_GE(fk.JntToCart(jq, f, static_cast<int>(s) + 1), 0);
      const KDL::Vector com = f * seg.getInertia().getCOG();
      const int b = mj_name2id(model_.get(), mjOBJ_BODY, seg.getName().c_str());
      ASSERT_GE(b, 1) << seg.getName();
      for (int a = 0; a < 3; ++a) {
        EXPECT_NEAR(data_->xipos[3 * b + a], com(a), kTol) << seg.getName() << " CoM, axis " << a;
        EXPECT_NEAR(data_->xpos[3 * b + a], f.p(a), kTol) << seg.getName() << " origin, axis " << a;
      }
    }
  }
}

// scenarios/<robot>/figure8.yaml, following `extends` the way the runner does for the keys read
// here: the first file of the chain that sets a (dotted) key.
class ScenarioChain {
 public:
  explicit ScenarioChain(std::string path) {
    for (int depth = 0; depth < 8; ++depth) {
      files_.push_back(path);
      nodes_.push_back(YAML::LoadFile(path));
      if (!nodes_.back()["extends"]) break;
      path = (std::filesystem::path(path).parent_path() / nodes_.back()["extends"].as<std::string>()).string();
    }
  }
  // The node at a.b.c and the file that set it; throws when no file of the chain sets it.
  std::pair<YAML::Node, std::string> at(const std::string& dotted) const {
    for (std::size_t f = 0; f < nodes_.size(); ++f) {
      const YAML::Node n = find(nodes_[f], dotted);
      if (n.IsDefined()) return {n, files_[f]};
    }
    throw std::runtime_error(files_.front() + ": " + dotted + ": not set in the file or what it extends");
  }
  std::string path_of(const std::string& key) const {
    const auto [node, file] = at(key);
    return std::filesystem::weakly_canonical(std::filesystem::path(file).parent_path() / node.as<std::string>())
        .string();
  }

 private:
  // Const lookups only: a missing key gives an undefined node (never inserted).
  static YAML::Node find(const YAML::Node& n, const std::string& dotted) {
    if (!n.IsDefined() || !n.IsMap()) return YAML::Node(YAML::NodeType::Undefined);
    const std::size_t dot = dotted.find('.');
    const YAML::Node child = n[dotted.substr(0, dot)];
    if (dot == std::string::npos || !child.IsDefined()) return child;
    return find(child, dotted.substr(dot + 1));
  }

  std::vector<std::string> files_;
  std::vector<YAML::Node> nodes_;
};

TEST_P(RobotFiles, Figure8ScenarioStartsNearThePath) {
  const std::string file = std::string(IKB_SOURCE_DIR) + "/scenarios/" + GetParam().dir + "/figure8.yaml";
  if (!std::filesystem::is_regular_file(file)) GTEST_SKIP() << file << ": none (a robot folder needs no scenarios)";
  const ScenarioChain sc(file);
  EXPECT_EQ(sc.path_of("model"), std::filesystem::weakly_canonical(scene_).string());
  EXPECT_EQ(sc.path_of("urdf"), std::filesystem::weakly_canonical(urdf_path_).string());
  for (const char* key : {"solver_params.kdl.base", "solver_params.kdl.tip"})
    EXPECT_NE(urdf_->getLink(sc.at(key).first.as<std::string>()), nullptr) << key;
  EXPECT_EQ(sc.at("trajectory.type").first.as<std::string>(), "figure_eight");
  const auto q = sc.at("initial_posture").first.as<std::vector<double>>();
  ASSERT_EQ(static_cast<int>(q.size()), n_);
  for (int i = 0; i < n_; ++i) {
    EXPECT_GT(q[i], model_->jnt_range[2 * i]) << joint_name(i);
    EXPECT_LT(q[i], model_->jnt_range[2 * i + 1]) << joint_name(i);
  }
  EXPECT_EQ(static_cast<int>(sc.at("H").first.size()), n_) << "H: one weight per joint";
  mujoco_kinematics(q);
  // eq. 29 at t = 0: r_d(0) = (A sin 0, A cos 0, C + D sin 0) = (0, A, C)
  const Eigen::Vector3d rd0(0, sc.at("trajectory.A").first.as<double>(), sc.at("trajectory.C").first.as<double>());
  const double gap = (ee_position() - rd0).norm();
  std::cout << GetParam().dir << ": flange at the initial posture " << ee_position().transpose() << " m, "
            << gap << " m from r_d(0) = " << rd0.transpose() << '\n';
  EXPECT_GE(gap, 0.02);
  EXPECT_LE(gap, 0.05);
}

// Every robot of published_figures() is a folder of models/: a renamed or removed folder leaves no
// figures that silently check nothing.
TEST(RobotFolders, EveryPublishedTableNamesAFolder) {
  const auto cases = robot_cases();
  for (const RobotSpec& p : published_figures())
    EXPECT_TRUE(std::any_of(cases.begin(), cases.end(), [&](const RobotSpec& c) { return c.dir == p.dir; }))
        << p.dir << ": published figures for a folder models/ does not have";
}

INSTANTIATE_TEST_SUITE_P(Models, RobotFiles, ::testing::ValuesIn(robot_cases()),
                         [](const ::testing::TestParamInfo<RobotSpec>& p) { return p.param.dir; });

}  // namespace
