#pragma once
// KDL's position IK solvers as pose-reaching peers (PositionSolver), on the chain built from the
// URDF (kdl_chain_from_urdf), called as their users call them:
//   kdl-nr-jl  KDL::ChainIkSolverPos_NR_JL (Newton-Raphson with joint limits: ChainIkSolverVel_pinv
//              steps, clamped at the limits), run as TRAC-IK's benchmark runs it: one iteration
//              per CartToJnt call with eps, called again from its last result until it returns
//              E_NOERROR or the deadline passes.
//   kdl-lma    KDL::ChainIkSolverPos_LMA (Levenberg-Marquardt, no joint limits): one CartToJnt
//              call with eps and its maxiter (500); a result outside the limits counts as not
//              reached. Its task weights are (1, 1, 1, w, w, w), w = `lma_rotation_weight`
//              (KDL's default 0.01 stops while the rotation error is still ~100 × eps).
// KDL's own stop rule is eps on every component of diff(F, target); the runner judges every
// result by FK against the scenario's tolerance. The KDL objects are built in the constructor;
// their CartToJnt may allocate inside KDL.
#include <memory>
#include <span>

#include "ikb/kdl/kdl_peers.hpp"
#include "ikb/solvers/position_solver.hpp"

namespace ikb {

// kdl-nr-jl, kdl-lma, in that order (section `kdl`, shared with the velocity peers).
std::span<const PositionSolverEntry* const> kdl_position_solvers();

}  // namespace ikb
