#pragma once
// Checks made before a run starts, beyond the per-field checks of the scenario loader, the
// dynamic loop's test that the simulated robot is still where a robot can be, and the text that
// says why a run diverged.
#include <cstddef>
#include <string>

#include "ikb/core/bounds.hpp"
#include "ikb/runner/metrics.hpp"
#include "ikb/runner/scenario.hpp"
#include "ikb/sim/robot_model.hpp"

namespace ikb {

inline constexpr long long kMaxSteps = 100'000'000;  // control steps of one run, approach included
// A joint this far beyond its position limit (rad) in the dynamic mode ends the run as diverged.
inline constexpr double kDivergedJointExcess = 0.05;

// Bytes one control step costs while its run is held in memory: the trace row, its solve time and
// its line of trace.csv (written in one piece).
std::size_t bytes_per_step();

// `name` names the folder out/<name>/: a plain file name (letters, digits, '.', '_', '-', not
// starting with '.'), so that it cannot point outside out/.
bool is_plain_name(const std::string& name);

// At least one control step after t = 0 (duration >= dt / 2), at most kMaxSteps steps with the
// approach, and a trace of at most `max_trace_mb` MB. Throws InputError naming the key to change.
void check_run_size(const Scenario& scenario);

// The first joint (0-based) of `posture` outside the limits (to kStartTolerance), with `why`
// saying its value and the allowed range; -1 if none. The scenario loader rejects such a start.
inline constexpr double kStartTolerance = 1e-12;  // rad
int outside_limits(const JointVec& posture, const JointLimits& limits, std::string& why);

// False if every joint of θ is finite and within its limits (to kDivergedJointExcess); else true,
// with `d` saying which joint, its value and the limit it crossed at time t.
bool joint_excursion(const JointVec& theta, const JointLimits& limits, double t, Divergence& d);

// One line saying when and why a run diverged, e.g. "joint 4 at 12.1 rad at t = 1.4 s, beyond
// its upper limit 2.094 rad by more than 0.05 rad".
std::string describe(const Divergence& d);

// Warns on stderr, once per scenario file, when the flange at initial_posture lies more than
// 0.25 m from r_d(0) (the zero posture, the default, seldom lies near a path). Called by the
// loops once the solver is made, so that no warning precedes a set-up error.
void warn_far_start(const Scenario& s, const RobotModel& model);

}  // namespace ikb
