#pragma once
// The one place a control step's Problem is made (docs/design.md "Data flow"): the kinematic
// loop, the dynamic loop, ikb_micro and ikb_cost all call StepBuilder::build, so the benchmarks
// time exactly what the runner does.
//
// At the velocity level (eqs. 5, 6, 9):  ṙ = ṙ_d + g (r_d − r)  (eq. 30; pose task: the
// orientation rows g·e_rot, e_rot the rotation vector from the flange to the held orientation;
// with the trajectory's orientation path, ω_d + g·e_rot, e_rot towards R_d(t)),
// ξ± of eq. 10, H the scenario's diagonal or M(θ) (`H: mass`).
// At the acceleration level (eqs. 20-26): r̈_α = r̈_d + kd(ṙ_d − Jθ̇) + kp(r_d − r) − J̇θ̇ (eq. 21
// with PD tracking; pose task: ω̇_d + kd(ω_d − J_ω θ̇) + kp e_rot − J̇_ω θ̇), ξ± of eq. 26, H = I
// (eq. 20 minimises ½θ̈ᵀθ̈).
// Desired point: a constant-velocity approach from the flange's start to r_d(0) over the
// approach phase (t < 0), then the scenario's trajectory. Nothing here allocates per step.
#include <Eigen/Core>

#include "ikb/runner/scenario.hpp"
#include "ikb/sim/robot_data.hpp"
#include "ikb/solvers/problem.hpp"

namespace ikb {

// r_d, ṙ_d, r̈_d at t: the approach (t < 0), then the trajectory.
class DesiredPath {
 public:
  // `r_start`: the flange at θ(0); `n_approach` approach steps of Δt before t = 0.
  DesiredPath(const Scenario& sc, const Eigen::Vector3d& r_start, long long n_approach);
  void at(double t, Eigen::Vector3d& rd, Eigen::Vector3d& vd, Eigen::Vector3d& ad) const;
  double t0() const { return t0_; }

 private:
  const Trajectory& trajectory_;
  Eigen::Vector3d r_start_, v_approach_;
  double t0_;
};

// Control steps of a scenario: the approach, then [0, T].
struct StepCounts {
  long long approach = 0, main = 0, total = 0;
};
StepCounts step_counts(const Scenario& sc);

// What build() read off the kinematics at θ, for the trace and the metrics.
struct StepKinematics {
  Eigen::Vector3d r, rd, vd, ad;  // flange position and the desired point at t
  Eigen::Matrix3d R;              // flange orientation
  Eigen::Matrix3d Rd;             // desired orientation: the held one, or the orientation path's R_d(t)
  Eigen::Vector3d wd, wdd;        // ω_d, ω̇_d (zero without an orientation path)
  double rot_error = 0;           // angle between R and Rd, rad
};

class StepBuilder {
 public:
  // `start`: θ(0) (the initial posture); the approach starts where the flange is there, and the
  // pose task holds the orientation it has there. Sizes p for the model's n and the task's m.
  StepBuilder(const Scenario& sc, const RobotModel& model, RobotData& data, const JointVec& start);

  // Kinematics at θ (data.set_positions), then p's J, ṙ, ξ±, H, θ for time t. θ̇ is the joint
  // velocity of the acceleration level (ignored at the velocity level). `data` is left at θ.
  void build(double t, const JointVec& theta, const JointVec& qdot, Problem& p);

  const Problem& initial_problem() const { return initial_; }  // sized, H and limits set
  const StepKinematics& kinematics() const { return kin_; }
  const DesiredPath& path() const { return path_; }
  const StepCounts& counts() const { return counts_; }
  int site() const { return site_; }

 private:
  const Scenario& sc_;
  const RobotModel& model_;
  RobotData& data_;
  int site_;
  bool pose_, accel_, mass_;
  StepCounts counts_;
  Eigen::Matrix3d R_hold_;
  DesiredPath path_;
  Problem initial_;
  StepKinematics kin_;
  PositionJacobian Jp_, Jr_;
};

}  // namespace ikb
