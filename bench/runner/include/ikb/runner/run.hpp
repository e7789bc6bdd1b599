#pragma once
// One run of one solver on one scenario in kinematic mode (eq. 32): at the velocity level with
// the tracking law of eq. 30, or at the acceleration level (eqs. 20-26) with PD tracking,
// integrated twice; position or pose task; the approach phase before t = 0. Everything the loop touches is allocated before
// it starts.
#include <array>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "ikb/runner/scenario.hpp"
#include "ikb/sim/robot_model.hpp"
#include "ikb/solvers/problem.hpp"

namespace ikb {

// One row of trace.csv (DESIGN.md): the state θ the solver saw at time t and the θ̇ it returned
// (at the acceleration level: θ̇ + Δt θ̈), so that θ of the next row is θ + Δt θ̇.
struct TraceRow {
  double t;
  JointVec q, dq;
  Eigen::Vector3d x, xd;
  double err, ke;
  double ke_true;  // ½θ̇ᵀM(θ)θ̇ with MuJoCo's joint-space inertia
  double err_rot;  // angle between the flange's orientation and the one held by the pose task, rad
};

struct Summary {
  std::string solver, scenario;
  double k = 0, dt = 0, duration = 0;
  long long steps = 0;                 // rows of the trace (control steps, approach included)
  double mean_error_m = 0;             // Δr of eq. 31 over [0, T]
  double max_error_m = 0;              // peak ‖r − r_d‖ over [0, T]
  double mean_kinetic_energy = 0;      // mean of ½θ̇ᵀHθ̇ over [0, T]
  double mean_kinetic_energy_true = 0; // mean of ½θ̇ᵀM(θ)θ̇ over [0, T]
  double min_limit_margin_rad = 0;     // min over rows and joints of the distance to the limit
  long long position_limit_violations = 0;  // rows with some joint beyond its position limit
  long long velocity_limit_violations = 0;  // rows with some |θ̇ᵢ| beyond its velocity limit
  double solve_time_ns_mean = 0, solve_time_ns_p99 = 0;
  std::string status = "ok";           // the worst step status, or "diverged"
  std::array<long long, kStatusCount> status_counts{};  // steps per Status
  double completed_s = 0;              // t of the last row + dt (== duration unless diverged)
};

struct RunResult {
  std::vector<TraceRow> trace;
  Summary summary;
};

// What a step hook sees, just before the solver is called.
struct StepView {
  double t;
  const Eigen::Vector3d& rd;  // desired point at t
  const Eigen::Vector3d& vd;  // its velocity
  const Problem& problem;     // what the solver is about to be given
};
using StepHook = std::function<void(const StepView&)>;

// Throws InputError for set-up problems (unknown solver or site); never throws in the loop.
// `hook`, if set, is called at every control step (e.g. to record the problems for benchmarks).
RunResult run_kinematic(const Scenario& scenario, const RobotModel& model, const std::string& solver,
                        const StepHook& hook = {});

}  // namespace ikb
