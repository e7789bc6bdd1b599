#pragma once
// What run_kinematic (run.cpp) and run_dynamic (run_dynamic.cpp) share: the desired point
// (approach, then eq. 29), the step counts, the divergence test and the summary. Private to the
// runner.
#include <algorithm>
#include <array>
#include <chrono>
#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "ikb/runner/run.hpp"
#include "ikb/sim/robot_model.hpp"
#include "ikb/solvers/solver.hpp"

namespace ikb::detail {

// |θ̇ᵢ| (rad/s) or |θ̈ᵢ| (rad/s²) above this, or a non-finite value, ends the run as diverged.
constexpr double kDivergedOutput = 1e6;

struct StepCounts {
  long long approach = 0, main = 0, total = 0;
};
StepCounts step_counts(const Scenario& sc);

// r_d, ṙ_d, r̈_d at t: a constant-velocity approach from r_start (where the flange is at
// θ(0)) to r_d(0) over t ∈ [t0, 0), then the figure-eight of eq. 29.
class DesiredPath {
 public:
  DesiredPath(const Scenario& sc, const Eigen::Vector3d& r_start, long long n_approach);
  void at(double t, Eigen::Vector3d& rd, Eigen::Vector3d& vd, Eigen::Vector3d& ad) const;
  double t0() const { return t0_; }

 private:
  const FigureEight& trajectory_;
  Eigen::Vector3d r_start_, v_approach_;
  double t0_;
};

// The loop's problem before its first step: H, Δt, position limits, m task rows.
inline Problem loop_problem(const Scenario& sc, const RobotModel& model, int m, const JointMat& H) {
  Problem p;
  p.H = H;
  p.dt = sc.dt;
  p.q_lower = model.limits().lower;
  p.q_upper = model.limits().upper;
  p.J.resize(m, kDof);
  p.rdot.resize(m);
  return p;
}

// Step statuses of a run: the worst one seen and how many of each.
struct StatusTally {
  Status worst = Status::ok;
  std::array<long long, kStatusCount> counts{};
};

// One solve of the control loop, timed (steady_clock around the call only). Returns false, and
// tallies `diverged`, if the output is non-finite or beyond kDivergedOutput: the run stops there
// and nothing non-finite reaches the trace.
inline bool timed_solve(Solver& solver, const Problem& p, JointVec& out, StatusTally& tally,
                        std::int64_t& ns) {
  const auto start = std::chrono::steady_clock::now();
  const StepResult step = solver.solve(p, out);
  const auto stop = std::chrono::steady_clock::now();
  const Status status = (step.status == Status::diverged || !out.allFinite() ||
                         out.cwiseAbs().maxCoeff() > kDivergedOutput)
                            ? Status::diverged
                            : step.status;
  ++tally.counts[static_cast<int>(status)];
  tally.worst = std::max(tally.worst, status);
  ns = std::chrono::duration_cast<std::chrono::nanoseconds>(stop - start).count();
  return status != Status::diverged;
}

// One trace row: θ and θ̇ of the step, the flange at θ and the desired point, ‖r − r_d‖,
// ½θ̇ᵀHθ̇ with the scenario's H (H_ke), ½θ̇ᵀM(θ)θ̇, and the orientation error angle.
inline void fill_row(TraceRow& row, double t, const JointVec& theta, const JointVec& qdot,
                     const Eigen::Vector3d& x, const Eigen::Vector3d& xd, const JointMat& H_ke,
                     const JointMat& M, double err_rot) {
  row.t = t;
  row.q = theta;
  row.dq = qdot;
  row.x = x;
  row.xd = xd;
  row.err = (x - xd).norm();
  row.ke = 0.5 * qdot.dot(H_ke * qdot);
  row.ke_true = 0.5 * qdot.dot(M * qdot);
  row.err_rot = err_rot;
}

// Δr (eq. 31), peak error, kinetic energies, limit margins and violations, solve-time mean
// and p99 (reorders `times`), completed_s; then status and status_counts.
Summary summarise(const Scenario& sc, const std::string& solver, const RobotModel& model,
                  const std::vector<TraceRow>& trace, std::vector<std::int64_t>& times, Status worst,
                  const std::array<long long, kStatusCount>& counts);

}  // namespace ikb::detail
