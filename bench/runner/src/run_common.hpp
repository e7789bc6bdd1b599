#pragma once
// What run_kinematic (run.cpp) and run_dynamic (run_dynamic.cpp) share: the timed solve with
// its divergence test, the trace rows and the streaming metrics. Private to the runner.
#include <chrono>
#include <cmath>
#include <string>
#include <vector>

#include "ikb/core/case_probe.hpp"
#include "ikb/runner/metrics.hpp"
#include "ikb/runner/run.hpp"
#include "ikb/runner/run_checks.hpp"
#include "ikb/solvers/solver.hpp"

namespace ikb::detail {

// |θ̇ᵢ| (rad/s) or |θ̈ᵢ| (rad/s²) above this, or a non-finite value, ends the run as diverged.
constexpr double kDivergedOutput = 1e6;

// The trace, the metrics and the status tally of one run; everything allocated at set-up.
// TraceMode::none: one row slot, reused by every step (the metrics read each row as it comes).
class RunRecorder {
 public:
  RunRecorder(const Scenario& sc, const RobotModel& model, const std::string& solver, long long steps,
              TraceMode trace = TraceMode::keep)
      : sc_(sc), solver_(solver), keep_(trace == TraceMode::keep),
        metrics_(MetricContext{model.limits(), sc.dt, steps, model.reach()}), velocity_(model.limits().velocity),
        reach_(model.reach()) {
    trace_.resize(keep_ ? static_cast<std::size_t>(steps) : 1);
  }

  // One solve, timed (steady_clock around the call only). Returns false, and records the step
  // as diverged (without a row, with its Divergence), if the solver said so or the output is not
  // n finite numbers within ±kDivergedOutput: the run stops there and nothing non-finite reaches
  // the trace.
  bool solve(Solver& solver, const Problem& p, JointVec& out, double t) {
    const auto start = std::chrono::steady_clock::now();
    probe_solve_begins(t, std::chrono::duration_cast<std::chrono::nanoseconds>(start.time_since_epoch()).count());
    const StepResult step = solver.solve(p, out);
    probe_solve_ends();
    const auto stop = std::chrono::steady_clock::now();
    ns_ = static_cast<double>(std::chrono::duration_cast<std::chrono::nanoseconds>(stop - start).count());
    status_ = step.status;
    Divergence d;
    d.t = t;
    if (step.status == Status::diverged) {
      d.cause = Divergence::Cause::solver_status;
    } else if (out.size() != p.dof()) {
      d.cause = Divergence::Cause::output_size;
      d.value = static_cast<double>(out.size());
      d.limit = p.dof();
    } else if (!unbounded(out, Divergence::Cause::output_value, d)) {
      count(status_);
      return true;
    }
    status_ = Status::diverged;
    count(status_);
    diverged(d);
    return false;
  }

  // Acceleration level: the integrated θ̇ of the step at t is finite and within ±kDivergedOutput;
  // else the step is recorded as diverged (without a row) and false returned.
  bool velocity_bounded(const JointVec& qdot, double t) {
    Divergence d;
    d.t = t;
    if (!unbounded(qdot, Divergence::Cause::joint_velocity, d)) return true;
    count(Status::diverged);
    diverged(d);
    return false;
  }

  // The trace row of the last solve: θ and θ̇ of the step, the flange at θ and the desired
  // point, ‖r − r_d‖, ke = ½θ̇ᵀHθ̇ with the scenario's H, ke_true = ½θ̇ᵀM(θ)θ̇, the orientation
  // error. `servo` (dynamic mode) is what the servos did with the previous command.
  // Returns false, after recording the row, when the run has run away (kRunawayError,
  // kRunawaySpeedRatio): the run then ends as diverged.
  // `qdot` is the realised θ̇ (what the metrics use); `commanded`, the solver's θ̇ where it
  // differs (a joint held at a limit by the runner), else the same.
  bool record(double t, const JointVec& theta, const JointVec& qdot, const Eigen::Vector3d& x,
              const Eigen::Vector3d& xd, double ke, double ke_true, double err_rot,
              const ServoSample* servo = nullptr, const JointVec* commanded = nullptr) {
    TraceRow& row = trace_[keep_ ? rows_ : 0];
    ++rows_;
    row.t = t;
    row.q = theta;
    row.dq = qdot;
    row.dq_cmd = commanded ? *commanded : qdot;
    row.x = x;
    row.xd = xd;
    row.err = (x - xd).norm();
    row.ke = ke;
    row.ke_true = ke_true;
    row.err_rot = err_rot;
    StepSample s;
    s.t = t;
    s.status = status_;
    s.solve_ns = ns_;
    s.q = &row.q;
    s.dq = &row.dq;
    s.xd = &row.xd;
    s.err = row.err;
    s.ke = row.ke;
    s.ke_true = row.ke_true;
    s.err_rot = row.err_rot;
    s.servo = servo;
    if (reach_.valid()) s.beyond = reach_.beyond(row.xd);
    s.speed_ratio = row.dq.cwiseAbs().cwiseQuotient(velocity_).maxCoeff();
    metrics_.add(s);
    if (rows_ == 1) runaway_error_ = std::max(kRunawayError, 2 * row.err);
    return !ran_away(t, row.err, row.dq_cmd);  // the command runs away, held or not
  }

  // The simulated state after the step at t left the joint limits (dynamic mode, `d` from
  // joint_excursion): the run ends as diverged.
  void physics_diverged(const Divergence& d) {
    count(Status::diverged);
    diverged(d);
  }

  RunResult finish() {
    RunResult r;
    trace_.resize(keep_ ? rows_ : 0);
    r.trace = std::move(trace_);
    Summary& s = r.summary;
    s.solver = solver_;
    s.scenario = sc_.name;
    s.trajectory = sc_.trajectory_type;
    s.k = sc_.trajectory_params.has("k") ? sc_.trajectory_params.number("k") : NAN;
    s.period_s = sc_.trajectory->period();
    s.dt = sc_.dt;
    s.duration = sc_.duration;
    s.status = std::string(to_string(worst_));
    s.status_counts = counts_;
    if (diverged_) s.diverged_reason = describe(divergence_);
    s.values = metrics_.values();
    return r;
  }

 private:
  // Whether some |vᵢ| is above kDivergedOutput or not finite; if so, `d` names the first such joint.
  static bool unbounded(const JointVec& v, Divergence::Cause cause, Divergence& d) {
    for (int j = 0; j < v.size(); ++j) {
      if (std::isfinite(v(j)) && std::abs(v(j)) <= kDivergedOutput) continue;
      d.cause = cause;
      d.joint = j;
      d.value = v(j);
      d.limit = kDivergedOutput;
      return true;
    }
    return false;
  }

  bool ran_away(double t, double err, const JointVec& qdot) {
    Divergence d;
    d.t = t;
    if (t >= 0 && err > runaway_error_) {
      d.cause = Divergence::Cause::runaway_error;
      d.value = err;
      d.limit = runaway_error_;
    } else {
      int joint = -1;
      double worst = kRunawaySpeedRatio;
      for (int j = 0; j < qdot.size(); ++j) {
        const double ratio = std::abs(qdot(j)) / velocity_(j);
        if (ratio > worst) worst = ratio, joint = j;
      }
      if (joint < 0) return false;
      d.cause = Divergence::Cause::runaway_speed;
      d.joint = joint;
      d.value = worst;
      d.limit = kRunawaySpeedRatio;
    }
    count(Status::diverged);
    diverged(d);
    return true;
  }

  void diverged(const Divergence& d) {
    divergence_ = d;
    diverged_ = true;
    StepSample s;
    s.t = d.t;
    s.recorded = false;
    s.status = Status::diverged;
    s.divergence = &divergence_;
    metrics_.add(s);
  }

  void count(Status s) {
    ++counts_[static_cast<int>(s)];
    worst_ = std::max(worst_, s);
  }

  const Scenario& sc_;
  std::string solver_;
  bool keep_;
  MetricSet metrics_;
  std::vector<TraceRow> trace_;
  std::size_t rows_ = 0;
  Status status_ = Status::ok, worst_ = Status::ok;
  double ns_ = 0;
  Divergence divergence_;
  bool diverged_ = false;
  JointVec velocity_;            // θ̇maxᵢ
  ArmReach reach_;               // for StepSample::beyond
  double runaway_error_ = INFINITY;  // max(kRunawayError, 2 × the first row's error)
  std::array<long long, kStatusCount> counts_{};
};

}  // namespace ikb::detail
