#pragma once
// The arm's reach: the rule the singular-path metrics and placement use for "reachable"
// (docs/design.md "Reach"). sim/arm_reach.hpp computes it from a model.
//
// The shoulder is joint 2's anchor. It lies on joint 2's axis, so joint 2 never changes its
// distance to the flange; joint 1 carries it on a circle (an arc within joint 1's range) about
// joint 1's axis, which is fixed in the world. R is the largest shoulder-to-flange distance over
// the ranges of joints 2..n. A target p is reachable if it lies within R of some point of the
// shoulder's arc: for a shoulder on joint 1's axis that is ‖p − shoulder‖ ≤ R; for a shoulder
// offset from it (most industrial arms), the distance is taken to the arc, not to the shoulder
// at θ₁ = 0.
#include <Eigen/Geometry>
#include <cmath>
#include <numbers>

namespace ikb {

struct ArmReach {
  Eigen::Vector3d shoulder = Eigen::Vector3d::Constant(NAN);  // at θ = 0, world, m
  Eigen::Vector3d axis_point = Eigen::Vector3d::Zero();       // a point of joint 1's axis
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();            // joint 1's unit axis (world)
  double lower = -INFINITY, upper = INFINITY;                 // joint 1's range, rad
  bool revolute_base = false;  // false: the shoulder is fixed (no joint 1 hinge to swing it)
  double radius = NAN;         // R, m

  bool valid() const { return std::isfinite(radius); }

  // The shoulder when joint 1 is at `q1` (Rodrigues' rotation about joint 1's axis).
  Eigen::Vector3d shoulder_at(double q1) const {
    if (!revolute_base) return shoulder;
    return axis_point + Eigen::AngleAxisd(q1, axis) * (shoulder - axis_point);
  }

  // The part of p − axis_point perpendicular to joint 1's axis: p's offset from that axis.
  Eigen::Vector3d radial(const Eigen::Vector3d& p) const {
    const Eigen::Vector3d d = p - axis_point;
    return d - d.dot(axis) * axis;
  }

  // The point of the shoulder's arc nearest to p. No allocation.
  Eigen::Vector3d nearest_shoulder(const Eigen::Vector3d& p) const {
    if (!revolute_base) return shoulder;
    const Eigen::Vector3d sr = radial(shoulder), pr = radial(p);
    if (sr.norm() < 1e-12 || pr.norm() < 1e-12) return shoulder;  // every θ₁ is as near
    // the angle θ₁ that turns the shoulder towards p, in (−π, π]
    const double phi = std::atan2(sr.cross(pr).dot(axis), sr.dot(pr));
    constexpr double kTurn = 2 * std::numbers::pi;
    if (upper - lower >= kTurn) return shoulder_at(phi);
    for (int k = -2; k <= 2; ++k)
      if (phi + k * kTurn >= lower && phi + k * kTurn <= upper) return shoulder_at(phi + k * kTurn);
    const Eigen::Vector3d a = shoulder_at(lower), b = shoulder_at(upper);
    return (p - a).norm() <= (p - b).norm() ? a : b;
  }

  // The distance from p to the shoulder's arc.
  double shoulder_distance(const Eigen::Vector3d& p) const { return (p - nearest_shoulder(p)).norm(); }

  // How far p lies beyond the reach (> 0: unreachable); NaN if the reach is unknown.
  double beyond(const Eigen::Vector3d& p) const { return shoulder_distance(p) - radius; }
};

}  // namespace ikb
