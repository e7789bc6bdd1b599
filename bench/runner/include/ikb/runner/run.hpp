#pragma once
// One run of one solver on one scenario, in kinematic mode (eq. 32): at the velocity level with
// the tracking law of eq. 30, or at the acceleration level (eqs. 20-26) with PD tracking,
// integrated twice; position or pose task; the approach phase before t = 0. Or in dynamic mode
// (run_dynamic, the paper's section 5): MuJoCo physics and joint-position servos follow the
// commanded θ, the solver sees the measured θ. Everything the loop touches is allocated before
// it starts.
#include <array>
#include <cmath>
#include <cstdint>
#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include "ikb/runner/scenario.hpp"
#include "ikb/sim/robot_model.hpp"
#include "ikb/solvers/problem.hpp"

namespace ikb {

// One row of trace.csv (docs/design.md, "Output formats"): the state θ the solver saw at time t
// and the θ̇ it returned (at the acceleration level: θ̇ + Δt θ̈), so that θ of the next row is
// θ + Δt θ̇.
// In dynamic mode q is the measured θ (the physics state at t, without the measurement noise
// the solver was given), dq the solver's θ̇, x = FK(q), err = ‖x − x_d‖: the robot's real error.
// There θ of the next row is the servos' response to θ_cmd + Δt θ̇, so θ_{i+1} = θ_i + Δt θ̇_i
// holds only approximately (to the servo tracking error, see the servo_* metrics).
struct TraceRow {
  double t;
  JointVec q, dq;  // θ and the realised θ̇ of the row (kinematic mode: (θ_next − θ)/Δt, the limits held)
  JointVec dq_cmd; // the commanded θ̇ (the solver's output; the integrated θ̇ at the acceleration level)
  Eigen::Vector3d x, xd;
  double err, ke;
  double ke_true;  // ½θ̇ᵀM(θ)θ̇ with MuJoCo's joint-space inertia
  double err_rot;  // angle between the flange's orientation and the one held by the pose task, rad
};

// A run's summary: what identifies it, its worst status, and the values of the metrics table
// (ikb/runner/metrics.hpp), in table order.
struct Summary {
  std::string solver, scenario;
  std::string trajectory;              // trajectory.type
  double k = NAN;                      // the trajectory's `k` (figure-eight, eq. 29), NaN if it has none
  double period_s = 0;                 // the trajectory's period()
  double dt = 0, duration = 0;
  std::string status = "ok";           // the worst step status, or "diverged"
  std::string diverged_reason;         // when and why the run ended as diverged ("" if it did not)
  std::array<long long, kStatusCount> status_counts{};  // solves per Status
  std::vector<double> values;          // one per metric_table() entry

  // The value of a metric by key; throws std::out_of_range for an unknown key.
  double metric(const std::string& key) const;
};

// One row of queries.csv (pose reaching): the query, what the solver returned and the check.
struct QueryRow {
  int index;
  bool solved, claimed;
  double time_s;
  int iterations, restarts;
  double position_error, orientation_error;
  JointVec q;  // θ returned
};

// The `trajectory` descriptor of a pose-reaching run's summary (it follows no trajectory).
inline constexpr std::string_view kPoseReaching = "pose_reaching";

struct RunResult {
  std::vector<TraceRow> trace;
  std::vector<QueryRow> queries;  // pose reaching (then the trace is empty)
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

// Whether a run keeps its trace (RunResult::trace). Without it the loop writes every row into
// one reused slot: the summary is the same (the metrics stream), and the run needs no memory per
// step for the trace (sweeps: `trace: none`).
enum class TraceMode { keep, none };

// How the loop computes its kinematics: `chain` (sim/src/chain_kinematics.hpp: frames, axes
// and ½θ̇ᵀM(θ)θ̇ from body velocities) or `mujoco` (mj_kinematics every step and M(θ) by mj_crb,
// as before issues 14 and 11: for side-by-side benchmarks; the same results to rounding).
enum class Kinematics { chain, mujoco };

// Throws InputError for set-up problems (unknown solver or site); never throws in the loop.
// `hook`, if set, is called at every control step (e.g. to record the problems for benchmarks).
RunResult run_kinematic(const Scenario& scenario, const RobotModel& model, const std::string& solver,
                        const StepHook& hook = {}, TraceMode trace = TraceMode::keep,
                        Kinematics kinematics = Kinematics::chain);

// Dynamic mode (`mode: dynamic`, bench/runner/src/run_dynamic.cpp). Each control step:
//   θ_m = measured θ (physics), θ_s = θ_m + n, n ~ N(0, noise_std²) per joint from
//   std::mt19937_64 seeded with the scenario's `seed` (bit-identical output for the same
//   scenario on the same build); the solver gets J, r, ξ± at θ_s and the tracking law eq. 30;
//   θ_cmd ← θ_cmd + Δt θ̇ (eq. 32, from θ_cmd(0) = initial posture; clamped for solvers that
//   clamp); (θ_cmd, θ̇) go to the servos `delay_steps` control steps later (until then they hold
//   the initial posture); then `substeps` mj_step of Δt/substeps each, with the scene's servos,
//   joint damping and gravity, and gravity compensation qfrc_applied = τ_g(θ) recomputed before
//   every mj_step (the KUKA compensates gravity internally; MuJoCo 2.2.2 has no gravcomp).
// Velocity level only (acceleration level: InputError). Throws InputError if the model has no
// joint servos (one affine actuator per joint, as in models/kuka_lwr/scene.xml).
RunResult run_dynamic(const Scenario& scenario, const RobotModel& model, const std::string& solver,
                      const StepHook& hook = {}, TraceMode trace = TraceMode::keep);

// The pose-reaching benchmark (task: pose_reaching, run_pose_reaching.cpp): the query set of
// scenario.pose_reaching (targets = FK of seeded uniform postures within the limits, the same for
// every solver) solved by one position solver (or a velocity solver in the VelocityDriver), each
// query timed and checked by FK. TraceMode::none keeps no queries.csv rows. `progress`: a line on
// stderr every 5 s (queries done, elapsed, ETA).
RunResult run_pose_reaching(const Scenario& scenario, const RobotModel& model, const std::string& solver,
                            TraceMode trace = TraceMode::keep, bool progress = false);

// run_pose_reaching by scenario.task (with progress lines when a hook is given), else
// run_kinematic or run_dynamic by scenario.mode.
RunResult run(const Scenario& scenario, const RobotModel& model, const std::string& solver,
              const StepHook& hook = {}, TraceMode trace = TraceMode::keep);

}  // namespace ikb
