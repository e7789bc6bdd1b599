#pragma once
// Position-level IK (the pose-reaching benchmark, docs/design.md "Pose reaching"): given a
// target flange pose, find joint angles within the limits that reach it. A PositionSolver reads
// a PoseQuery (the chain, the target, the seed posture, the limits, the tolerance, the deadline)
// and writes θ. Like a velocity Solver it never sees MuJoCo and solve() allocates nothing.
// Each has a PositionSolverEntry (name, description, parameters, factory) in the position
// catalog: the in-house ones listed in src/position_list.hpp, the KDL ones in solvers/kdl/.
// Every velocity Solver is also measured here, through VelocityDriver (velocity_driver.hpp).
#include <chrono>
#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "ikb/core/param_spec.hpp"
#include "ikb/core/serial_chain.hpp"
#include "ikb/solvers/solver_entry.hpp"

namespace ikb {

// When a pose counts as reached: every component of pose_error within its tolerance (`per_axis`,
// TRAC-IK's and KDL's rule: |Δx|, |Δy|, |Δz| ≤ position and |rx|, |ry|, |rz| ≤ orientation), or
// ‖Δp‖ ≤ position and the rotation angle ≤ orientation (`norm`).
struct PoseTolerance {
  double position = 1e-5;     // m
  double orientation = 1e-5;  // rad
  bool per_axis = true;

  bool met(const Eigen::Matrix<double, 6, 1>& e) const {
    if (per_axis)
      return e.head<3>().cwiseAbs().maxCoeff() <= position && e.tail<3>().cwiseAbs().maxCoeff() <= orientation;
    return e.head<3>().norm() <= position && e.tail<3>().norm() <= orientation;
  }
};

using PoseClock = std::chrono::steady_clock;

struct PoseQuery {
  const SerialChain* chain = nullptr;  // the arm's kinematics (its n joints)
  Frame target;                        // the flange pose to reach, world frame
  JointVec seed;                       // where the search starts (within the limits)
  JointVec lower, upper;               // position limits; ±inf for continuous joints
  PoseTolerance tolerance;
  PoseClock::time_point deadline;      // stop by then (the protocol's time limit)
  int max_iterations = 100000;         // and after this many iterations
  std::uint64_t seed_rng = 1;          // seeds any random restarts (per query: deterministic)
};

struct PoseOutcome {
  bool converged = false;  // the solver's own claim (the runner checks it by FK)
  int iterations = 0;      // steps taken, over all restarts
  int restarts = 0;        // random restarts taken
};

class PositionSolver {
 public:
  virtual ~PositionSolver() = default;
  virtual std::string_view name() const = 0;
  // θ (resized to n) for the query. Stops at the tolerance, the deadline or max_iterations.
  virtual PoseOutcome solve(const PoseQuery& q, JointVec& theta) = 0;
};

struct PositionSolverEntry {
  std::string name;
  std::string description;
  std::string section;  // its `solver_params:` section ("" = its name)
  std::vector<ParamSpec> params;
  // Builds the solver from checked values and the robot's facts (n, URDF, flange offset).
  std::unique_ptr<PositionSolver> (*make)(const ParamSet& params, const SolverContext& context) = nullptr;
  // Cross-field checks the ranges cannot express (as SolverEntry::check); nullptr: none.
  void (*check)(const ParamSet& params) = nullptr;

  const std::string& section_name() const { return section.empty() ? name : section; }
};

// The in-house position solvers, in catalog order.
std::span<const PositionSolverEntry* const> builtin_position_solvers();

// A posture drawn uniformly within [lower, upper] (joints without finite limits: [−π, π]), from
// the 64-bit state `rng` (splitmix64; advanced). For restarts and the query set alike.
void random_posture(const JointVec& lower, const JointVec& upper, std::uint64_t& rng, JointVec& theta);

// The middle of each joint's range (0 for a joint without finite limits): the protocol's seed.
JointVec mid_range(const JointVec& lower, const JointVec& upper);

// Whether θ reaches the query's target: n finite values within [lower, upper] whose flange pose
// meets the tolerance. `error` gets pose_error at θ (NaN if θ is not n finite values). The one
// rule the runner and the contract judge every answer by.
bool pose_reached(const PoseQuery& q, const JointVec& theta, Eigen::Matrix<double, 6, 1>& error);

}  // namespace ikb
