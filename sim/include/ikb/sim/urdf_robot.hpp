#pragma once
// The user's own robot from a URDF alone (scenario `robot: arm.urdf`, `ee_link:`, `ee_offset:`):
// urdfdom reads the chain from the root link to ee_link, checks that the suite can use it, and
// writes the MJCF scene the rest of ikbench runs on (bodies, hinges, limits, inertias, the `ee`
// site, the velocity limits, a floor, a light and a camera). docs/design.md "A robot from a URDF".
#include <Eigen/Core>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "ikb/core/error.hpp"

namespace ikb {

struct UrdfRobotSpec {
  std::string urdf;                                       // file path
  std::string ee_link;                                    // the link whose frame carries the flange
  Eigen::Vector3d ee_offset = Eigen::Vector3d::Zero();    // the `ee` site in ee_link's frame, m
  std::string base_link;                                  // the world frame ("" = the URDF's root)
  // Joints off the chain held at these values (rad or m) instead of 0 (`fixed_joints:`).
  std::map<std::string, double> fixed_joints;
};

struct UrdfArm {
  std::string root_link;                 // the chain's base: base_link or the URDF's root (MuJoCo's world frame)
  std::vector<std::string> joints;       // the revolute and continuous joints from the base to ee_link, in order
  std::vector<std::string> held;         // the movable joints off the chain, held fixed
  std::vector<std::string> massless;     // moving links (with what is fixed to them) without <inertial> mass
  std::string mjcf;                      // the generated MJCF scene (full-precision numbers)
};

// Reads and checks the URDF. The chain is the path from base_link (default: the root) to
// ee_link, as KDL's Tree::getChain; every joint off it is held fixed, at 0 or at its
// `fixed_joints` value (mimic joints off the chain too). On the chain: revolute joints (their
// <limit> range), continuous joints (unbounded: limited="false", limits ±inf, the <limit>
// velocity) and fixed joints. Moving links without mass get a placeholder inertia and are listed
// in `massless` (and in the scene's custom text `ikb_massless_links`): kinematic runs only.
// Throws InputError "<urdf>: <what>" when the file cannot be read or parsed; ee_link or
// base_link is unknown, or base_link is not above ee_link; the links form a cycle (the joints
// named); a joint on the chain is prismatic, floating or planar, or mimics another (modelling
// the coupling is not supported: the joint is named); the chain has fewer than kMinDof or more
// than kMaxDof moving joints; a velocity limit is not > 0 or missing; a revolute range is empty;
// an axis is zero; a joint origin or ee_offset is not finite or beyond 1000 m (100 m); a
// fixed_joints entry names no joint, a joint on the chain, a fixed one, or a value outside its
// limits.
// Those of the URDF and the chain are UrdfErrors: what is wrong apart from the file, and the spec's
// key it is about (an unknown ee_link or base_link, or a base_link not above ee_link), for callers
// that name the key where it was given.
UrdfArm read_urdf_arm(const UrdfRobotSpec& spec);

// what(): "<urdf>: <detail>", or "<urdf>: <key>: <detail>".
class UrdfError : public InputError {
 public:
  UrdfError(const std::string& urdf, std::string detail) : InputError(urdf + ": " + detail), detail_(std::move(detail)) {}
  UrdfError(const std::string& urdf, std::string key, std::string detail)
      : InputError(urdf + ": " + key + ": " + detail), key_(std::move(key)), detail_(std::move(detail)) {}
  const std::string& key() const { return key_; }        // "ee_link", "base_link" or ""
  const std::string& detail() const { return detail_; }  // "link 'tool' not in the URDF; links: ..."

 private:
  std::string key_, detail_;
};

// The model-cache key of a URDF robot (`urdf:<file>|<ee_link>|<x> <y> <z>|<base_link>|<j>=<v>;...`),
// and its inverse (false for any other key, e.g. an MJCF path).
std::string urdf_model_key(const UrdfRobotSpec& spec);
bool parse_urdf_model_key(const std::string& key, UrdfRobotSpec& spec);

}  // namespace ikb
