#pragma once
// The placement keys of every trajectory type (src/placement.cpp): center, scale, rotation.
#include <Eigen/Core>
#include <memory>
#include <vector>

#include "ikb/trajectories/trajectory.hpp"

namespace ikb {

const std::vector<ParamSpec>& placement_params();
// The path moved as its placement keys say (the path itself when none is given). `own_center`:
// the type declares `center` itself, as the midpoint of its path (then only scale and rotation
// apply, about it).
std::unique_ptr<Trajectory> place_trajectory(std::unique_ptr<Trajectory> path, const ParamSet& params,
                                             bool own_center);

}  // namespace ikb
