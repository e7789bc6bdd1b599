#pragma once
// One run of one solver on one scenario in kinematic mode (eq. 32), with the tracking law of
// eq. 30 and the approach phase before t = 0. Everything the loop touches is allocated before
// it starts.
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "ikb/runner/scenario.hpp"
#include "ikb/sim/robot_model.hpp"

namespace ikb {

// One row of trace.csv (DESIGN.md): the state θ the solver saw at time t and the θ̇ it returned.
struct TraceRow {
  double t;
  JointVec q, dq;
  Eigen::Vector3d x, xd;
  double err, ke;
};

struct Summary {
  std::string solver, scenario;
  double k = 0, dt = 0, duration = 0;
  long long steps = 0;                 // rows of the trace (control steps, approach included)
  double mean_error_m = 0;             // Δr of eq. 31 over [0, T]
  double max_error_m = 0;              // peak ‖r − r_d‖ over [0, T]
  double mean_kinetic_energy = 0;      // mean of ½θ̇ᵀHθ̇ over [0, T]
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

// Throws InputError for set-up problems (unknown solver or site); never throws in the loop.
RunResult run_kinematic(const Scenario& scenario, const RobotModel& model, const std::string& solver);

}  // namespace ikb
