#pragma once
// The contract of a position solver (pose reaching), built-in or plug-in: `ikbench check-solver
// NAME` prints it for a position solver and tests/contract_test.cpp asserts it for every entry
// of the position catalog. The queries are TRAC-IK's protocol on the robot (FK of seeded uniform
// postures within the limits, mid-range seeds, 1e-5 per axis) with a time limit no query should
// reach (1 s) and 2000 iterations, so that the checks do not depend on the machine's speed.
#include <memory>
#include <string>
#include <vector>

#include "ikb/contract/contract.hpp"
#include "ikb/core/serial_chain.hpp"
#include "ikb/solvers/position_solver.hpp"

namespace ikb::contract {

using PositionSubject = SubjectOf<PositionSolverEntry>;  // default_subject(entry, context) makes one

// The checks, in table order, on the model's chain to `site`:
//   answers       200 queries: every θ n finite values within the limits
//   claims        every query the solver says it reached is reached (FK, pose_reached)
//   reaches       the share reached: > 0 (a solver that never reaches a reachable pose fails)
//   unreachable   a target 10 m away: not claimed, a finite θ within the limits, back within
//                 the iteration cap or 0.1 s past the deadline
//   determinism   30 queries twice, on two fresh instances: bit-identical θ
//   heap allocations  20 queries after a warm-up query: 0
//   time per query    (info) the mean over the 200 queries
std::vector<Check> run_position_contract(const PositionSubject& s, const RobotModel& model, const std::string& site);

}  // namespace ikb::contract
