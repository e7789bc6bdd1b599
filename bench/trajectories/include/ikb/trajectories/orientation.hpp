#pragma once
// An orientation path that any trajectory can carry (`trajectory.orientation:` in a scenario;
// tracked by the pose task, docs/design.md "Seams: a trajectory"). It turns the flange's start
// orientation R_start about one fixed axis:
//   R_d(t) = Rot(a, φ(t)) · R_start,  φ(t) = angle · (1 − cos(2πt/period)) / 2,
//   ω_d = φ̇ a,  ω̇_d = φ̈ a  (world frame),
// a the unit axis, given in the world (`frame: world`) or in the flange's start frame
// (`frame: flange`: a = R_start · axis, so R_d = R_start · Rot(axis, φ)). φ goes from rest at 0
// to `angle` at period/2 and back (the same profile as `line`); before t = 0 (the approach)
// φ = 0: R_d = R_start, the orientation the pose task holds without this block.
#include <Eigen/Core>
#include <memory>
#include <string>
#include <vector>

#include "ikb/core/param_spec.hpp"

namespace ikb {

class OrientationPath {
 public:
  // From checked values (check_params has run); throws ParamError("axis", ...) for a zero axis.
  explicit OrientationPath(const ParamSet& params);

  // φ, φ̇, φ̈ at t (rad, rad/s, rad/s²); all 0 for t < 0.
  void angle_at(double t, double& phi, double& dphi, double& ddphi) const;
  // R_d, ω_d, ω̇_d at t for the flange's start orientation. Allocates nothing.
  void at(double t, const Eigen::Matrix3d& R_start, Eigen::Matrix3d& R, Eigen::Vector3d& omega,
          Eigen::Vector3d& omega_dot) const;
  // The unit axis a in the world for this start orientation.
  Eigen::Vector3d world_axis(const Eigen::Matrix3d& R_start) const;

 private:
  Eigen::Vector3d axis_;  // unit, in `frame`
  bool flange_frame_;
  double angle_, omega_;  // rad; 2π/period
};

// The keys of `trajectory.orientation:` (axis, frame, angle, period).
const std::vector<ParamSpec>& orientation_params();
// check_params, then the path: the one way to build it from a ParamSet.
std::unique_ptr<OrientationPath> make_orientation(const ParamSet& params);

}  // namespace ikb
