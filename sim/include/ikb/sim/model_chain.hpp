#pragma once
// The serial chain (ikb/core/serial_chain.hpp) of a model from the world to a site, for the
// position-level solvers: MuJoCo's body offsets, hinge axes, anchors and reference positions
// composed as mj_kinematics composes them (a hinge at anchor c turns the body about c:
// Tr(c)·Rot(a, θ − θ_ref)·Tr(−c)). Chain joint i is the model's joint of qpos index i.
#include "ikb/core/serial_chain.hpp"
#include "ikb/sim/robot_model.hpp"

namespace ikb::sim {

// Throws InputError when a joint of the model is not on the path from the world to the site.
SerialChain model_chain(const RobotModel& model, int site);

}  // namespace ikb::sim
