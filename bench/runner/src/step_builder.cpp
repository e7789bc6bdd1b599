#include "ikb/runner/step_builder.hpp"

#include <cmath>

#include <Eigen/Geometry>

#include "ikb/core/bounds.hpp"

namespace ikb {

StepCounts step_counts(const Scenario& sc) {
  StepCounts n;
  n.approach = std::llround(sc.approach_duration / sc.dt);
  n.main = std::llround(sc.duration / sc.dt);
  n.total = n.approach + n.main;
  return n;
}

DesiredPath::DesiredPath(const Scenario& sc, const Eigen::Vector3d& r_start, long long n_approach)
    : trajectory_(*sc.trajectory), r_start_(r_start) {
  const Eigen::Vector3d r_goal = trajectory_.position(0.0);
  t0_ = -static_cast<double>(n_approach) * sc.dt;
  v_approach_ = n_approach > 0 ? Eigen::Vector3d((r_goal - r_start) / -t0_) : Eigen::Vector3d::Zero();
}

void DesiredPath::at(double t, Eigen::Vector3d& rd, Eigen::Vector3d& vd, Eigen::Vector3d& ad) const {
  // constant-velocity approach before t = 0, then the trajectory (eq. 29 for the paper's)
  if (t < 0) {
    rd = r_start_ + (t - t0_) * v_approach_;
    vd = v_approach_;
    ad.setZero();
  } else {
    trajectory_.at(t, rd, vd, ad);
  }
}

namespace {

// The flange at θ: where the approach starts, and the orientation the pose task holds.
Eigen::Vector3d flange_at(RobotData& data, int site, const JointVec& theta, Eigen::Matrix3d& R) {
  data.set_positions(theta);
  R = data.site_rotation(site);
  return data.site_position(site);
}

}  // namespace

StepBuilder::StepBuilder(const Scenario& sc, const RobotModel& model, RobotData& data, const JointVec& start)
    : sc_(sc),
      model_(model),
      data_(data),
      site_(model.site_id(sc.site)),
      pose_(sc.task == Task::pose),
      accel_(sc.level == Level::acceleration),
      mass_(sc.h_mode == HMode::mass && !accel_),
      counts_(step_counts(sc)),
      path_(sc, flange_at(data, site_, start, R_hold_), counts_.approach),
      initial_(model.dof(), pose_ ? 6 : 3) {
  // eq. 20 minimises ½θ̈ᵀθ̈ at the acceleration level; eq. 5 uses the scenario's H
  if (!accel_) initial_.H = sc.H_diagonal.asDiagonal();
  initial_.dt = sc.dt;
  initial_.q_lower = model.limits().lower;
  initial_.q_upper = model.limits().upper;
  kin_.Rd = R_hold_;
  kin_.wd.setZero();
  kin_.wdd.setZero();
}

void StepBuilder::build(double t, const JointVec& theta, const JointVec& qdot, Problem& p) {
  Eigen::Vector3d bias_lin = Eigen::Vector3d::Zero(), bias_ang = Eigen::Vector3d::Zero();
  data_.set_positions(theta);
  if (accel_) data_.site_bias_acceleration(site_, qdot, bias_lin, bias_ang);  // J̇θ̇ of eq. 21
  StepKinematics& k = kin_;
  k.r = data_.site_position(site_);
  k.R = data_.site_rotation(site_);
  data_.site_jacobian(site_, Jp_, Jr_);  // eq. 1
  const int n = static_cast<int>(Jp_.cols());
  for (int j = 0; j < n; ++j)  // plain copies into the column-major J (cheaper than the blocks)
    for (int r = 0; r < 3; ++r) {
      p.J(r, j) = Jp_(r, j);
      if (pose_) p.J(3 + r, j) = Jr_(r, j);
    }
  if (mass_) data_.inertia(p.H);  // true kinetic energy ½θ̇ᵀM(θ)θ̇

  path_.at(t, k.rd, k.vd, k.ad);
  if (sc_.orientation) sc_.orientation->at(t, R_hold_, k.Rd, k.wd, k.wdd);  // R_d(t), ω_d, ω̇_d
  const Eigen::AngleAxisd rot_err(k.Rd * k.R.transpose());  // k.Rd = R_hold_ without a path
  const Eigen::Vector3d e_rot = rot_err.angle() * rot_err.axis();  // rotation vector, world
  k.rot_error = rot_err.angle();

  // Without an orientation path ω_d = ω̇_d = 0 and those terms are left out (the same floating-
  // point operations as before the path existed: bit-identical runs).
  if (!accel_) {
    p.rdot.head<3>() = k.vd + sc_.tracking_gain * (k.rd - k.r);  // eq. 30
    if (pose_ && sc_.orientation) p.rdot.tail<3>() = k.wd + sc_.tracking_gain * e_rot;
    else if (pose_) p.rdot.tail<3>() = sc_.tracking_gain * e_rot;
    velocity_bounds(theta, model_.limits(), sc_.mu_p, p.lower, p.upper);  // eq. 10
  } else {
    const AccelerationSettings& a = sc_.acceleration;
    // r̈_α = r̈ − J̇θ̇ (eq. 21) with PD tracking r̈ = r̈_d + kd(ṙ_d − ṙ) + kp(r_d − r)
    p.rdot.head<3>() = k.ad + a.kd * (k.vd - Jp_ * qdot) + a.kp * (k.rd - k.r) - bias_lin;
    if (pose_ && sc_.orientation)
      p.rdot.tail<3>() = k.wdd + a.kd * (k.wd - Jr_ * qdot) + a.kp * e_rot - bias_ang;
    else if (pose_)
      p.rdot.tail<3>() = -a.kd * (Jr_ * qdot) + a.kp * e_rot - bias_ang;
    acceleration_bounds(theta, qdot, model_.limits(), a.limit, a.mu_p, a.eta_p, a.mu_v, p.lower,
                        p.upper);  // eq. 26
  }
  p.theta = theta;
}

}  // namespace ikb
