#pragma once
// The arm's reach (core/arm_reach.hpp) computed from a MuJoCo model: the shoulder is joint 2's
// anchor at θ = 0, the arc is joint 1's (if joint 1 is a hinge), and R, the largest distance from
// the shoulder to the site over the ranges of joints 2..n (joint 1 held at 0), is found by damped
// least squares towards a point beyond the site from 32 seeded starts.
#include "ikb/core/arm_reach.hpp"

struct mjModel_;

namespace ikb {

// Deterministic (fixed seeds). radius NaN for a model with fewer than 2 joints or no such site.
ArmReach compute_arm_reach(const mjModel_* m, int site);

}  // namespace ikb
