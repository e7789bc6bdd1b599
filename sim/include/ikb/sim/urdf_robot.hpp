#pragma once
// The user's own robot from a URDF alone (scenario `robot: arm.urdf`, `ee_link:`, `ee_offset:`):
// urdfdom reads the chain from the root link to ee_link, checks that the suite can use it, and
// writes the MJCF scene the rest of ikbench runs on (bodies, hinges, limits, inertias, the `ee`
// site, the velocity limits, a floor, a light and a camera). docs/design.md "A robot from a URDF".
#include <Eigen/Core>
#include <string>
#include <vector>

namespace ikb {

struct UrdfRobotSpec {
  std::string urdf;                                       // file path
  std::string ee_link;                                    // the link whose frame carries the flange
  Eigen::Vector3d ee_offset = Eigen::Vector3d::Zero();    // the `ee` site in ee_link's frame, m
};

struct UrdfArm {
  std::string root_link;                 // the URDF's root (MuJoCo's world frame)
  std::vector<std::string> joints;       // the revolute joints from the root to ee_link, in order
  std::string mjcf;                      // the generated MJCF scene (full-precision numbers)
};

// Reads and checks the URDF. Throws InputError "<urdf>: <what>" when the file cannot be read or
// parsed, ee_link is unknown, the root -> ee_link chain has a joint that is not revolute with
// limits (continuous, prismatic, floating, planar) or fewer than kMinDof / more than kMaxDof
// revolute joints, a moving joint lies off that chain (not a serial chain), a velocity limit is
// not > 0, or a moving link has no mass.
UrdfArm read_urdf_arm(const UrdfRobotSpec& spec);

// The model-cache key of a URDF robot (`urdf:<file>|<ee_link>|<x> <y> <z>`), and its inverse
// (false for any other key, e.g. an MJCF path).
std::string urdf_model_key(const UrdfRobotSpec& spec);
bool parse_urdf_model_key(const std::string& key, UrdfRobotSpec& spec);

}  // namespace ikb
