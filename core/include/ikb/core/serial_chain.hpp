#pragma once
// A serial chain of revolute joints, the kinematics a position-level (pose-reaching) solver
// needs without MuJoCo: the flange frame T(θ) = F₀·Rot(a₀, θ₀ − θ₀ʳᵉᶠ)·F₁·…·Rot(aₙ₋₁, …)·Fₙ and
// its 6 × n geometric Jacobian (eq. 1 at the pose level: rows v of the flange origin, then ω,
// world frame). Fᵢ are fixed rigid transforms, aᵢ unit axes in the frame after Fᵢ. Built once
// (sim::model_chain from a model, or by hand in a test); forward() and jacobian() do not
// allocate.
#include <vector>

#include <Eigen/Core>

#include "ikb/core/types.hpp"

namespace ikb {

// A rigid transform: x_parent = R x_child + p.
struct Frame {
  Eigen::Matrix3d R = Eigen::Matrix3d::Identity();
  Eigen::Vector3d p = Eigen::Vector3d::Zero();

  Frame operator*(const Frame& o) const { return {R * o.R, R * o.p + p}; }
};

using PoseJacobian = Eigen::Matrix<double, 6, Eigen::Dynamic, Eigen::ColMajor, 6, kMaxDof>;

class SerialChain {
 public:
  // Appends joint i: the fixed transform from the previous joint's moving frame (or the world)
  // to this joint's frame, its axis in that frame (normalised here) and its zero reference.
  void add_joint(const Frame& fixed_before, const Eigen::Vector3d& axis, double reference = 0);
  // The flange in the last joint's moving frame.
  void set_tip(const Frame& tip) { tip_ = tip; }
  int dof() const { return static_cast<int>(axis_.size()); }

  // The flange frame at θ (n values).
  Frame forward(const JointVec& theta) const;
  // The flange frame and J (6 × n: ∂v/∂θ̇ then ∂ω/∂θ̇, world frame, about the flange origin).
  Frame jacobian(const JointVec& theta, PoseJacobian& J) const;

 private:
  std::vector<Frame> fixed_;
  std::vector<Eigen::Vector3d> axis_;
  std::vector<double> reference_;
  Frame tip_;
};

// Rot(a, φ) for a unit axis a (Rodrigues' formula).
Eigen::Matrix3d axis_rotation(const Eigen::Vector3d& a, double phi);

// The pose error of `current` against `target` (world frame): (p_t − p, rotation vector of
// R_t·Rᵀ), the twist KDL's diff(current, target) gives.
Eigen::Matrix<double, 6, 1> pose_error(const Frame& current, const Frame& target);

}  // namespace ikb
