// A URDF arm -> ikbench's MJCF scene (see urdf_robot.hpp). The scene is written here from the
// urdfdom model rather than by MuJoCo's own URDF importer: 2.2.2's importer fuses fixed links
// away (ee_link may vanish), adds no site, floor or light, and mj_saveLastXML prints 6 digits,
// which would move the flange by ~1e-6 m. Every number below is printed round-trip exact.
#include "ikb/sim/urdf_robot.hpp"

#include <console_bridge/console.h>
#include <urdf_parser/urdf_parser.h>

#include <Eigen/Geometry>
#include <charconv>
#include <fstream>
#include <map>
#include <mutex>
#include <sstream>

#include "ikb/core/error.hpp"
#include "ikb/core/types.hpp"

namespace ikb {
namespace {

using Eigen::Isometry3d;
using Eigen::Matrix3d;
using Eigen::Quaterniond;
using Eigen::Vector3d;

std::string num(double v) {
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

std::string vec(const Vector3d& v) { return num(v.x()) + " " + num(v.y()) + " " + num(v.z()); }

Isometry3d pose(const urdf::Pose& p) {
  Isometry3d t = Isometry3d::Identity();
  t.translation() = Vector3d(p.position.x, p.position.y, p.position.z);
  double x, y, z, w;
  p.rotation.getQuaternion(x, y, z, w);
  t.linear() = Quaterniond(w, x, y, z).normalized().toRotationMatrix();
  return t;
}

std::string joint_type(int type) {
  switch (type) {
    case urdf::Joint::REVOLUTE: return "revolute";
    case urdf::Joint::CONTINUOUS: return "continuous";
    case urdf::Joint::PRISMATIC: return "prismatic";
    case urdf::Joint::FLOATING: return "floating";
    case urdf::Joint::PLANAR: return "planar";
    case urdf::Joint::FIXED: return "fixed";
    default: return "unknown";
  }
}

// Mass, centre of mass and inertia about it, in one body frame.
struct Inertia {
  double mass = 0;
  Vector3d com = Vector3d::Zero();
  Matrix3d inertia = Matrix3d::Zero();

  void add(const urdf::Inertial& in, const Isometry3d& body_from_link) {
    const Isometry3d f = body_from_link * pose(in.origin);
    Matrix3d i;
    i << in.ixx, in.ixy, in.ixz, in.ixy, in.iyy, in.iyz, in.ixz, in.iyz, in.izz;
    const Matrix3d r = f.linear();
    const Vector3d c = f.translation();
    const double m = mass + in.mass;
    if (!(m > 0)) return;
    const Vector3d com_new = (mass * com + in.mass * c) / m;
    const auto shift = [](double mm, const Vector3d& d) {
      return Matrix3d(mm * (d.squaredNorm() * Matrix3d::Identity() - d * d.transpose()));
    };
    inertia = inertia + shift(mass, com - com_new) + r * i * r.transpose() + shift(in.mass, c - com_new);
    com = com_new;
    mass = m;
  }
};

// One moving body of the scene: the child link of a revolute joint, with the links fixed to it.
struct Body {
  std::string link, joint;
  Isometry3d in_parent;  // the link's frame in the previous body's (or the world's)
  Vector3d axis;         // unit, in the link's frame
  double lower, upper, velocity;
  Inertia inertia;
};

// Adds the inertials of `link` and of every link fixed below it (not through a moving joint).
void add_fixed_subtree(const urdf::Link& link, const Isometry3d& body_from_link, Inertia& out) {
  if (link.inertial) out.add(*link.inertial, body_from_link);
  for (const auto& child : link.child_links)
    if (child->parent_joint && child->parent_joint->type == urdf::Joint::FIXED)
      add_fixed_subtree(*child, body_from_link * pose(child->parent_joint->parent_to_joint_origin_transform),
                        out);
}

// urdfdom reports why it rejects a file through console_bridge (stderr by default): keep the
// first error for our one-line message instead.
class FirstError final : public console_bridge::OutputHandler {
 public:
  void log(const std::string& text, console_bridge::LogLevel level, const char*, int) override {
    if (level >= console_bridge::CONSOLE_BRIDGE_LOG_ERROR && first.empty()) first = text;
  }
  std::string first;
};

urdf::ModelInterfaceSharedPtr parse(const std::string& xml, std::string& why) {
  static std::mutex mutex;  // the output handler is global
  std::lock_guard lock(mutex);
  FirstError errors;
  console_bridge::useOutputHandler(&errors);
  urdf::ModelInterfaceSharedPtr model = urdf::parseURDF(xml);
  console_bridge::restorePreviousOutputHandler();
  why = errors.first;
  return model;
}

std::string link_list(const urdf::ModelInterface& model) {
  std::string out;
  for (const auto& [name, link] : model.links_) out += (out.empty() ? "" : ", ") + name;
  return out;
}

}  // namespace

UrdfArm read_urdf_arm(const UrdfRobotSpec& spec) {
  const std::string& file = spec.urdf;
  std::ifstream in(file);
  std::stringstream text;
  if (!in || !(text << in.rdbuf())) throw InputError(file + ": cannot read the URDF file");
  std::string why;
  const urdf::ModelInterfaceSharedPtr model = parse(text.str(), why);
  if (!model || !model->getRoot())
    throw InputError(file + ": not a valid URDF: urdfdom says '" + (why.empty() ? "no root link" : why) +
                     "' (every revolute joint needs <limit lower= upper= effort= velocity=>)");
  const urdf::LinkConstSharedPtr ee = model->getLink(spec.ee_link);
  if (!ee) throw InputError(file + ": ee_link: link '" + spec.ee_link + "' not in the URDF; links: " + link_list(*model));

  UrdfArm arm;
  arm.root_link = model->getRoot()->name;
  // The chain root -> ee_link, walked up from ee_link.
  std::vector<urdf::JointConstSharedPtr> chain;
  for (urdf::LinkConstSharedPtr l = ee; l->parent_joint; l = model->getLink(l->parent_joint->parent_link_name))
    chain.insert(chain.begin(), l->parent_joint);
  std::map<std::string, bool> on_chain;
  for (const auto& j : chain) on_chain[j->name] = true;
  for (const auto& j : chain)
    if (j->type != urdf::Joint::REVOLUTE && j->type != urdf::Joint::FIXED) {
      const std::string why = j->type == urdf::Joint::CONTINUOUS
                                  ? "has no position range; ikbench needs revolute joints with <limit lower= upper=>"
                                  : "is not supported; the chain may hold revolute and fixed joints only";
      throw InputError(file + ": joint '" + j->name + "': type " + joint_type(j->type) + " " + why);
    }
  for (const auto& [name, j] : model->joints_)
    if (j->type != urdf::Joint::FIXED && !on_chain.count(name))
      throw InputError(file + ": joint '" + name + "' (" + joint_type(j->type) + ", link '" + j->child_link_name +
                       "') is not on the chain '" + arm.root_link + "' -> '" + spec.ee_link +
                       "': the arm must be a serial chain (only fixed joints may branch off it)");

  std::vector<Body> bodies;
  Isometry3d since_body = Isometry3d::Identity();  // fixed joints since the last moving body
  for (const auto& j : chain) {
    const Isometry3d origin = since_body * pose(j->parent_to_joint_origin_transform);
    if (j->type == urdf::Joint::FIXED) {
      since_body = origin;
      continue;
    }
    Body b;
    b.link = j->child_link_name;
    b.joint = j->name;
    b.in_parent = origin;
    b.axis = Vector3d(j->axis.x, j->axis.y, j->axis.z);
    if (!(b.axis.norm() > 1e-12)) throw InputError(file + ": joint '" + j->name + "': axis must be a non-zero vector");
    b.axis.normalize();
    if (!j->limits || !(j->limits->lower < j->limits->upper))
      throw InputError(file + ": joint '" + j->name + "': limit: lower must be < upper (rad)");
    if (!(j->limits->velocity > 0))
      throw InputError(file + ": joint '" + j->name + "': limit: velocity must be > 0 (rad/s), got " +
                       num(j->limits->velocity));
    b.lower = j->limits->lower;
    b.upper = j->limits->upper;
    b.velocity = j->limits->velocity;
    add_fixed_subtree(*model->getLink(b.link), Isometry3d::Identity(), b.inertia);
    if (!(b.inertia.mass > 0))
      throw InputError(file + ": link '" + b.link + "' (moved by joint '" + j->name +
                       "'): no mass; MuJoCo needs an <inertial> with mass > 0 on it or on a link fixed to it");
    bodies.push_back(b);
    arm.joints.push_back(j->name);
    since_body = Isometry3d::Identity();
  }
  const int n = static_cast<int>(bodies.size());
  if (n < kMinDof || n > kMaxDof)
    throw InputError(file + ": the chain '" + arm.root_link + "' -> '" + spec.ee_link + "' has " + std::to_string(n) +
                     " revolute joints; ikbench needs " + std::to_string(kMinDof) + " to " + std::to_string(kMaxDof));
  const Isometry3d site = since_body * Isometry3d(Eigen::Translation3d(spec.ee_offset));

  // Scale of the arm, for the display geometry and the camera.
  double length = site.translation().norm();
  for (const auto& b : bodies) length += b.in_parent.translation().norm();
  const double radius = std::max(0.005, 0.03 * length);

  std::string out;
  out += "<mujoco model=\"" + model->getName() + "\">\n";
  out += "  <!-- generated by ikbench from the URDF (see docs/design.md, 'A robot from a URDF') -->\n";
  out += "  <compiler angle=\"radian\" inertiafromgeom=\"false\"/>\n";
  out += "  <option timestep=\"0.001\" integrator=\"implicit\"/>\n";
  out += "  <visual><global offwidth=\"1280\" offheight=\"960\"/></visual>\n";
  out += "  <default><geom contype=\"0\" conaffinity=\"0\" rgba=\"0.6 0.75 0.9 1\"/></default>\n";
  out += "  <worldbody>\n";
  out += "    <light name=\"top\" pos=\"0 0 " + num(3 * length) + "\" dir=\"0 0 -1\" directional=\"true\"/>\n";
  out += "    <geom name=\"floor\" type=\"plane\" size=\"" + num(3 * length) + " " + num(3 * length) +
         " 0.05\" rgba=\"0.3 0.35 0.4 1\"/>\n";
  {  // looks from (1.6, -1.4, 1.2) L at (0, 0, L/3)
    const Vector3d eye = Vector3d(1.6, -1.4, 1.2) * length, target(0, 0, length / 3);
    const Vector3d f = (target - eye).normalized(), right = f.cross(Vector3d::UnitZ()).normalized();
    const Vector3d up = right.cross(f);
    out += "    <camera name=\"overview\" mode=\"fixed\" pos=\"" + vec(eye) + "\" fovy=\"45\" xyaxes=\"" + vec(right) +
           " " + vec(up) + "\"/>\n";
  }
  std::string indent = "    ";
  for (int k = 0; k < n; ++k) {
    const Body& b = bodies[static_cast<std::size_t>(k)];
    const Vector3d p = b.in_parent.translation();
    if (p.norm() > 1e-9) out += indent + "<geom type=\"capsule\" size=\"" + num(radius) + "\" fromto=\"0 0 0 " + vec(p) + "\"/>\n";
    const Quaterniond q(b.in_parent.linear());
    out += indent + "<body name=\"" + b.link + "\" pos=\"" + vec(p) + "\" quat=\"" + num(q.w()) + " " + num(q.x()) +
           " " + num(q.y()) + " " + num(q.z()) + "\">\n";
    indent += "  ";
    out += indent + "<joint name=\"" + b.joint + "\" type=\"hinge\" axis=\"" + vec(b.axis) + "\" limited=\"true\" range=\"" +
           num(b.lower) + " " + num(b.upper) + "\"/>\n";
    const Matrix3d& i = b.inertia.inertia;
    out += indent + "<inertial pos=\"" + vec(b.inertia.com) + "\" mass=\"" + num(b.inertia.mass) + "\" fullinertia=\"" +
           num(i(0, 0)) + " " + num(i(1, 1)) + " " + num(i(2, 2)) + " " + num(i(0, 1)) + " " + num(i(0, 2)) + " " +
           num(i(1, 2)) + "\"/>\n";
  }
  const Vector3d sp = site.translation();
  if (sp.norm() > 1e-9) out += indent + "<geom type=\"capsule\" size=\"" + num(radius) + "\" fromto=\"0 0 0 " + vec(sp) + "\"/>\n";
  const Quaterniond sq(site.linear());
  out += indent + "<site name=\"ee\" pos=\"" + vec(sp) + "\" quat=\"" + num(sq.w()) + " " + num(sq.x()) + " " +
         num(sq.y()) + " " + num(sq.z()) + "\" size=\"" + num(radius / 2) + "\" rgba=\"1 0 0 1\"/>\n";
  for (int k = n - 1; k >= 0; --k) {
    indent.resize(indent.size() - 2);
    out += indent + "</body>\n";
  }
  out += "  </worldbody>\n  <custom>\n    <numeric name=\"velocity_limit\" size=\"" + std::to_string(n) + "\" data=\"";
  for (int k = 0; k < n; ++k) {
    if (k) out += ' ';
    out += num(bodies[static_cast<std::size_t>(k)].velocity);
  }
  out += "\"/>\n  </custom>\n</mujoco>\n";
  arm.mjcf = out;
  return arm;
}

std::string urdf_model_key(const UrdfRobotSpec& spec) {
  return "urdf:" + spec.urdf + "|" + spec.ee_link + "|" + vec(spec.ee_offset);
}

bool parse_urdf_model_key(const std::string& key, UrdfRobotSpec& spec) {
  if (key.rfind("urdf:", 0) != 0) return false;
  const std::size_t b = key.rfind('|'), a = b == std::string::npos ? b : key.rfind('|', b - 1);
  if (a == std::string::npos || a < 5) return false;
  spec.urdf = key.substr(5, a - 5);
  spec.ee_link = key.substr(a + 1, b - a - 1);
  std::istringstream offset(key.substr(b + 1));
  return static_cast<bool>(offset >> spec.ee_offset.x() >> spec.ee_offset.y() >> spec.ee_offset.z());
}

}  // namespace ikb
