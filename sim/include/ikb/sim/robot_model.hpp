#pragma once
// The immutable robot model: a MuJoCo mjModel loaded from MJCF plus the limits the solvers use.
// Shared read-only between runs and threads; each run makes its own RobotData.
#include <array>
#include <memory>
#include <string>
#include <vector>

#include "ikb/core/bounds.hpp"
#include "ikb/sim/arm_reach.hpp"

struct mjModel_;

namespace ikb {

class RobotModel {
 public:
  // Loads an MJCF file. Throws InputError with MuJoCo's message and the file if it cannot be
  // loaded, or if the model is not a chain of n hinge joints (kMinDof ≤ n ≤ kMaxDof; limited, or
  // unlimited: position limits ±inf) and a custom numeric `velocity_limit` of size n.
  explicit RobotModel(const std::string& mjcf_path);
  // Compiles MJCF text (a scene generated from a URDF); `label` names it in messages and path().
  RobotModel(const std::string& label, const std::string& mjcf_text);

  const mjModel_* mj() const { return model_.get(); }
  const std::string& path() const { return path_; }
  const JointLimits& limits() const { return limits_; }
  int dof() const { return static_cast<int>(joint_names_.size()); }  // n, the joint count
  const std::vector<std::string>& joint_names() const { return joint_names_; }

  // Id of a site; throws InputError listing the sites that exist.
  int site_id(const std::string& name) const;
  // For each joint: does it move the site (is it on the chain from the world to the site)?
  const std::array<bool, kMaxDof>& joints_moving_site(int site) const {
    return moving_[static_cast<std::size_t>(site)];
  }
  std::vector<std::string> site_names() const;
  // The shoulder and stretched reach of the site `ee` (arm_reach.hpp; NaN without that site).
  const ArmReach& reach() const { return reach_; }
  // Moving links whose inertia is a placeholder (a URDF without <inertial> there: the scene's
  // custom text `ikb_massless_links`): M(θ) means nothing, so kinematic runs use H only.
  const std::vector<std::string>& massless_links() const { return massless_; }

 private:
  struct Deleter {
    void operator()(mjModel_* m) const;
  };
  void check();  // the checks above, on model_, filling the limits and the joint names
  std::unique_ptr<mjModel_, Deleter> model_;
  std::string path_;
  JointLimits limits_;
  std::vector<std::string> joint_names_;
  std::vector<std::array<bool, kMaxDof>> moving_;  // per site
  std::vector<std::string> massless_;
  ArmReach reach_;
};

}  // namespace ikb
