#pragma once
// The arm's reach, from its kinematics: the rule the singular-path metrics use for "reachable"
// (docs/design.md "Reach"). The shoulder is the anchor of joint 2 at θ = 0 (on joint 1's axis
// for every arm in models/, so joint 1 does not change the distance to it); the stretched reach R
// is the largest distance from the shoulder to the site over the joint ranges, found by damped
// least squares towards a point beyond the site from 32 seeded starts. A target is reachable if
// it lies within R of the shoulder.
#include <Eigen/Core>

struct mjModel_;

namespace ikb {

struct ArmReach {
  Eigen::Vector3d shoulder = Eigen::Vector3d::Constant(NAN);
  double radius = NAN;  // R, m
};

// Deterministic (fixed seeds). NaN fields for a model with fewer than 2 joints or no such site.
ArmReach compute_arm_reach(const mjModel_* m, int site);

}  // namespace ikb
