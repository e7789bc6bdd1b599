// A URDF arm -> ikbench's MJCF scene (see urdf_robot.hpp). The scene is written here from the
// urdfdom model rather than by MuJoCo's own URDF importer: 2.2.2's importer fuses fixed links
// away (ee_link may vanish), adds no site, floor or light, and mj_saveLastXML prints 6 digits,
// which would move the flange by ~1e-6 m. Every number below is printed round-trip exact.
#include "ikb/sim/urdf_robot.hpp"

#include <console_bridge/console.h>
#include <urdf_parser/urdf_parser.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdlib>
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

// One moving body of the scene: the child link of a revolute or continuous joint, with the links
// held fixed to it.
struct Body {
  std::string link, joint;
  Isometry3d in_parent;  // the link's frame in the previous body's (or the world's)
  Vector3d axis;         // unit, in the link's frame
  bool limited;          // false: continuous (no position range)
  double lower, upper, velocity;
  Inertia inertia;
};

// The motion of a joint held at `value` (rad or m): a rotation or a translation along its axis;
// identity for fixed, floating and planar joints (held at their origin).
Isometry3d held_motion(const urdf::Joint& j, double value) {
  const Vector3d axis(j.axis.x, j.axis.y, j.axis.z);
  Isometry3d m = Isometry3d::Identity();
  if (axis.norm() < 1e-12 || value == 0) return m;
  if (j.type == urdf::Joint::REVOLUTE || j.type == urdf::Joint::CONTINUOUS)
    m.linear() = Eigen::AngleAxisd(value, axis.normalized()).toRotationMatrix();
  else if (j.type == urdf::Joint::PRISMATIC)
    m.translation() = value * axis.normalized();
  return m;
}

// Adds the inertials of `link` and of every link below it down to the next moving joint of the
// chain (`on_chain`), each joint off the chain held at its `held` value (0 if none).
void add_held_subtree(const urdf::Link& link, const Isometry3d& body_from_link, const std::map<std::string, bool>& on_chain,
                      const std::map<std::string, double>& held, Inertia& out) {
  if (link.inertial) out.add(*link.inertial, body_from_link);
  for (const auto& child : link.child_links) {
    const auto& j = child->parent_joint;
    if (!j || (on_chain.count(j->name) && j->type != urdf::Joint::FIXED)) continue;
    const auto v = held.find(j->name);
    add_held_subtree(*child, body_from_link * pose(j->parent_to_joint_origin_transform) *
                                 held_motion(*j, v == held.end() ? 0.0 : v->second),
                     on_chain, held, out);
  }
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

// The URDF parsed; InputError naming the file when it cannot be read or is not valid.
urdf::ModelInterfaceSharedPtr read_model(const std::string& file) {
  std::ifstream in(file);
  std::stringstream text;
  if (!in || !(text << in.rdbuf())) throw UrdfError(file, "cannot read the URDF file");
  std::string why;
  urdf::ModelInterfaceSharedPtr model = parse(text.str(), why);
  if (!model || !model->getRoot())
    throw UrdfError(file, "not a valid URDF: urdfdom says '" + (why.empty() ? "no root link" : why) +
                     "' (every revolute joint needs <limit lower= upper= effort= velocity=>)");
  return model;
}

// The joints from `base` down to ee_link (base first), walked up from ee_link; a link met twice
// closes a cycle.
std::vector<urdf::JointConstSharedPtr> chain_joints(const urdf::ModelInterface& model, const urdf::LinkConstSharedPtr& ee,
                                                    const std::string& base, const UrdfRobotSpec& spec) {
  const std::string& file = spec.urdf;
  std::vector<urdf::JointConstSharedPtr> chain;
  std::vector<std::string> visited;
  for (urdf::LinkConstSharedPtr l = ee; l->name != base; l = model.getLink(l->parent_joint->parent_link_name)) {
    if (!l->parent_joint)
      throw UrdfError(file, "base_link", "'" + base + "' is not above ee_link '" + spec.ee_link +
                       "' (the path from ee_link up to the root '" + model.getRoot()->name + "' does not pass it)");
    if (const auto again = std::find(visited.begin(), visited.end(), l->name); again != visited.end()) {
      const auto first = chain.begin() + (again - visited.begin());  // the joints from the link met twice round to it
      std::string cycle;
      for (auto j = first; j != chain.end(); ++j) cycle += (*j)->name + " <- ";
      throw UrdfError(file, "the joints form a cycle: " + cycle + (*first)->name + " (walking up from '" +
                       spec.ee_link + "')");
    }
    visited.push_back(l->name);
    chain.push_back(l->parent_joint);
  }
  std::reverse(chain.begin(), chain.end());
  return chain;
}

// What the chain may hold: revolute, continuous and fixed joints, none mimicking another, origins
// within 1000 m.
void check_chain(const std::vector<urdf::JointConstSharedPtr>& chain, const std::string& base, const UrdfRobotSpec& spec) {
  const std::string& file = spec.urdf;
  for (const auto& j : chain) {
    if (j->mimic)
      throw UrdfError(file, "joint '" + j->name + "' mimics '" + j->mimic->joint_name +
                       "' and lies on the chain '" + base + "' -> '" + spec.ee_link +
                       "': ikbench does not model coupled joints; choose an ee_link above it or make it fixed");
    if (j->type != urdf::Joint::REVOLUTE && j->type != urdf::Joint::CONTINUOUS && j->type != urdf::Joint::FIXED)
      throw UrdfError(file, "joint '" + j->name + "': type " + joint_type(j->type) +
                       " is not supported on the chain; it may hold revolute, continuous and fixed joints only");
    const auto& t = j->parent_to_joint_origin_transform.position;
    for (double v : {t.x, t.y, t.z})
      if (!std::isfinite(v) || std::abs(v) > 1000)
        throw UrdfError(file, "joint '" + j->name + "': origin xyz must be finite and within 1000 m, got " +
                         num(v));
  }
}

// Joints off the chain are held: at 0, or at their fixed_joints value (checked here).
void held_joints(const urdf::ModelInterface& model, const std::map<std::string, bool>& on_chain,
                 const std::string& base, const UrdfRobotSpec& spec, UrdfArm& arm) {
  for (const auto& [name, j] : model.joints_)
    if (j->type != urdf::Joint::FIXED && !on_chain.count(name)) arm.held.push_back(name);
  for (const auto& [name, value] : spec.fixed_joints) {
    const urdf::JointConstSharedPtr j = model.getJoint(name);
    const std::string at = spec.urdf + ": fixed_joints." + name + ": ";
    if (!j) throw InputError(at + "no such joint in the URDF");
    if (on_chain.count(name))
      throw InputError(at + "the joint lies on the chain '" + base + "' -> '" + spec.ee_link + "' (it moves; only joints off it are held)");
    if (j->type != urdf::Joint::REVOLUTE && j->type != urdf::Joint::CONTINUOUS && j->type != urdf::Joint::PRISMATIC)
      throw InputError(at + "a " + joint_type(j->type) + " joint has no value to hold");
    if (!std::isfinite(value) || (j->type != urdf::Joint::CONTINUOUS && j->limits &&
                                  (value < j->limits->lower || value > j->limits->upper)))
      throw InputError(at + num(value) + " is outside the joint's limits [" +
                       (j->limits ? num(j->limits->lower) + ", " + num(j->limits->upper) : std::string("?")) + "]");
  }
}

// A moving chain joint's body: its frame in the last moving body's, axis, limits, and the inertia of
// every link hanging from it down to the next moving chain joint.
Body moving_body(const urdf::ModelInterface& model, const urdf::JointConstSharedPtr& j, const Isometry3d& origin,
                 const std::map<std::string, bool>& on_chain, const UrdfRobotSpec& spec, UrdfArm& arm) {
  const std::string& file = spec.urdf;
  Body b;
  b.link = j->child_link_name;
  b.joint = j->name;
  b.in_parent = origin;
  b.axis = Vector3d(j->axis.x, j->axis.y, j->axis.z);
  if (!(b.axis.norm() > 1e-12)) throw UrdfError(file, "joint '" + j->name + "': axis must be a non-zero vector");
  b.axis.normalize();
  b.limited = j->type == urdf::Joint::REVOLUTE;
  if (b.limited && (!j->limits || !(j->limits->lower < j->limits->upper)))
    throw UrdfError(file, "joint '" + j->name + "': limit: lower must be < upper (rad)");
  if (!j->limits)
    throw UrdfError(file, "joint '" + j->name + "': continuous joint needs <limit velocity=> (rad/s): the "
                     "velocity bounds of eq. 10 use it");
  if (!(j->limits->velocity > 0))
    throw UrdfError(file, "joint '" + j->name + "': limit: velocity must be > 0 (rad/s), got " +
                     num(j->limits->velocity));
  b.lower = b.limited ? j->limits->lower : -INFINITY;
  b.upper = b.limited ? j->limits->upper : INFINITY;
  b.velocity = j->limits->velocity;
  add_held_subtree(*model.getLink(b.link), Isometry3d::Identity(), on_chain, spec.fixed_joints, b.inertia);
  if (!(b.inertia.mass > 0)) {  // a placeholder, so that MuJoCo compiles; no run uses it
    arm.massless.push_back(b.link);
    b.inertia = Inertia{};
    b.inertia.mass = 1e-3;
    b.inertia.inertia = 1e-6 * Matrix3d::Identity();
  }
  return b;
}

// The scene's opening: compiler, options, floor, light and a camera scaled to the arm.
std::string scene_head(const std::string& name, double length) {
  std::string out;
  out += "<mujoco model=\"" + name + "\">\n";
  out += "  <!-- generated by ikbench from the URDF (see docs/design.md, 'A robot from a URDF') -->\n";
  out += "  <compiler angle=\"radian\" inertiafromgeom=\"false\"/>\n";
  out += "  <option timestep=\"0.001\" integrator=\"implicit\"/>\n";
  out += "  <visual><global offwidth=\"1280\" offheight=\"960\"/></visual>\n";
  out += "  <default><geom contype=\"0\" conaffinity=\"0\" rgba=\"0.6 0.75 0.9 1\"/></default>\n";
  out += "  <worldbody>\n";
  out += "    <light name=\"top\" pos=\"0 0 " + num(3 * length) + "\" dir=\"0 0 -1\" directional=\"true\"/>\n";
  out += "    <geom name=\"floor\" type=\"plane\" size=\"" + num(3 * length) + " " + num(3 * length) +
         " 0.05\" rgba=\"0.3 0.35 0.4 1\"/>\n";
  // looks from (1.6, -1.4, 1.2) L at (0, 0, L/3)
  const Vector3d eye = Vector3d(1.6, -1.4, 1.2) * length, target(0, 0, length / 3);
  const Vector3d f = (target - eye).normalized(), right = f.cross(Vector3d::UnitZ()).normalized();
  const Vector3d up = right.cross(f);
  out += "    <camera name=\"overview\" mode=\"fixed\" pos=\"" + vec(eye) + "\" fovy=\"45\" xyaxes=\"" + vec(right) +
         " " + vec(up) + "\"/>\n";
  return out;
}

// The MJCF text: one body per moving joint, the `ee` site, the velocity limits, the massless links.
std::string scene_text(const std::string& name, const std::vector<Body>& bodies, const Isometry3d& site,
                       const std::vector<std::string>& massless) {
  const int n = static_cast<int>(bodies.size());
  double length = site.translation().norm();  // scale of the arm, for the display geometry and the camera
  for (const auto& b : bodies) length += b.in_parent.translation().norm();
  const double radius = std::max(0.005, 0.03 * length);
  std::string out = scene_head(name, length);
  std::string indent = "    ";
  for (const Body& b : bodies) {
    const Vector3d p = b.in_parent.translation();
    if (p.norm() > 1e-9) out += indent + "<geom type=\"capsule\" size=\"" + num(radius) + "\" fromto=\"0 0 0 " + vec(p) + "\"/>\n";
    const Quaterniond q(b.in_parent.linear());
    out += indent + "<body name=\"" + b.link + "\" pos=\"" + vec(p) + "\" quat=\"" + num(q.w()) + " " + num(q.x()) +
           " " + num(q.y()) + " " + num(q.z()) + "\">\n";
    indent += "  ";
    out += indent + "<joint name=\"" + b.joint + "\" type=\"hinge\" axis=\"" + vec(b.axis) +
           (b.limited ? "\" limited=\"true\" range=\"" + num(b.lower) + " " + num(b.upper) + "\"/>\n"
                      : std::string("\" limited=\"false\"/>\n"));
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
  out += "\"/>\n";
  if (!massless.empty()) {  // RobotModel::massless_links(): kinematic runs only
    std::string names;
    for (const auto& l : massless) names += (names.empty() ? "" : " ") + l;
    out += "    <text name=\"ikb_massless_links\" data=\"" + names + "\"/>\n";
  }
  return out + "  </custom>\n</mujoco>\n";
}

}  // namespace

UrdfArm read_urdf_arm(const UrdfRobotSpec& spec) {
  const std::string& file = spec.urdf;
  const urdf::ModelInterfaceSharedPtr model = read_model(file);
  // urdfdom links hold their children by shared_ptr: links that form a cycle would keep each
  // other alive. Cut every parent-to-child edge when this function leaves, however it leaves.
  struct CutChildren {
    urdf::ModelInterface& m;
    ~CutChildren() {
      for (auto& [name, link] : m.links_) link->child_links.clear();
    }
  } cut{*model};
  const urdf::LinkConstSharedPtr ee = model->getLink(spec.ee_link);
  if (!ee) throw UrdfError(file, "ee_link", "link '" + spec.ee_link + "' not in the URDF; links: " + link_list(*model));
  const std::string base = spec.base_link.empty() ? model->getRoot()->name : spec.base_link;
  if (!model->getLink(base))
    throw UrdfError(file, "base_link", "link '" + base + "' not in the URDF; links: " + link_list(*model));
  for (int k = 0; k < 3; ++k)
    if (!std::isfinite(spec.ee_offset(k)) || std::abs(spec.ee_offset(k)) > 100)
      throw UrdfError(file, "ee_offset[" + std::to_string(k) + "]: must be finite and within 100 m, got " +
                       num(spec.ee_offset(k)));

  UrdfArm arm;
  arm.root_link = base;
  const std::vector<urdf::JointConstSharedPtr> chain = chain_joints(*model, ee, base, spec);
  std::map<std::string, bool> on_chain;
  for (const auto& j : chain) on_chain[j->name] = true;
  check_chain(chain, base, spec);
  held_joints(*model, on_chain, base, spec, arm);

  std::vector<Body> bodies;
  Isometry3d since_body = Isometry3d::Identity();  // fixed joints since the last moving body
  for (const auto& j : chain) {
    const Isometry3d origin = since_body * pose(j->parent_to_joint_origin_transform);
    if (j->type == urdf::Joint::FIXED) {
      since_body = origin;
      continue;
    }
    bodies.push_back(moving_body(*model, j, origin, on_chain, spec, arm));
    arm.joints.push_back(j->name);
    since_body = Isometry3d::Identity();
  }
  const int n = static_cast<int>(bodies.size());
  if (n < kMinDof || n > kMaxDof)
    throw UrdfError(file, "the chain '" + arm.root_link + "' -> '" + spec.ee_link + "' has " + std::to_string(n) +
                     " revolute joints; ikbench needs " + std::to_string(kMinDof) + " to " + std::to_string(kMaxDof));
  const Isometry3d site = since_body * Isometry3d(Eigen::Translation3d(spec.ee_offset));
  arm.mjcf = scene_text(model->getName(), bodies, site, arm.massless);
  return arm;
}

std::string urdf_model_key(const UrdfRobotSpec& spec) {
  std::string held;
  for (const auto& [name, value] : spec.fixed_joints) held += (held.empty() ? "" : ";") + name + "=" + num(value);
  return "urdf:" + spec.urdf + "|" + spec.ee_link + "|" + vec(spec.ee_offset) + "|" + spec.base_link + "|" + held;
}

bool parse_urdf_model_key(const std::string& key, UrdfRobotSpec& spec) {
  if (key.rfind("urdf:", 0) != 0) return false;
  // the file (which may hold '|') is what stands before the last four fields
  std::size_t cut[4];
  std::size_t end = key.size();
  for (auto& c : cut) {
    c = end == 0 ? std::string::npos : key.rfind('|', end - 1);
    if (c == std::string::npos || c < 5) return false;
    end = c;
  }
  spec.urdf = key.substr(5, cut[3] - 5);
  spec.ee_link = key.substr(cut[3] + 1, cut[2] - cut[3] - 1);
  spec.base_link = key.substr(cut[1] + 1, cut[0] - cut[1] - 1);
  std::istringstream offset(key.substr(cut[2] + 1, cut[1] - cut[2] - 1));
  if (!(offset >> spec.ee_offset.x() >> spec.ee_offset.y() >> spec.ee_offset.z())) return false;
  spec.fixed_joints.clear();
  std::istringstream held(key.substr(cut[0] + 1));
  for (std::string item; std::getline(held, item, ';');) {
    const std::size_t eq = item.rfind('=');
    if (eq == std::string::npos) return false;
    spec.fixed_joints[item.substr(0, eq)] = std::strtod(item.c_str() + eq + 1, nullptr);
  }
  return true;
}

}  // namespace ikb
