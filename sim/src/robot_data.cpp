#include "ikb/sim/robot_data.hpp"

#include <mujoco/mujoco.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>

#include "chain_kinematics.hpp"
#include "mujoco_compat.hpp"

namespace ikb {

void RobotData::Deleter::operator()(mjData_* d) const { mj_deleteData(d); }
void RobotData::ModelDeleter::operator()(mjModel_* m) const { mj_deleteModel(m); }
void RobotData::ChainDeleter::operator()(sim::ChainKinematics* c) const { delete c; }

const mjModel* RobotData::m() const { return own_model_ ? own_model_.get() : model_.mj(); }

RobotData::RobotData(const RobotModel& model)
    : model_(model), data_(mj_makeData(model.mj())), n_(model.dof()),
      chain_(sim::chain_kinematics_applies(model.mj())) {
  if (chain_) chain_kin_.reset(new sim::ChainKinematics(model.mj()));
  scratch_.resize(n_, n_);
  set_positions(JointVec::Zero(n_));
}

void RobotData::set_positions(const JointVec& theta) {
  theta_ = theta;
  mjData* d = data_.get();
  for (int i = 0; i < n_; ++i) d->qpos[i] = theta(i);
  // issue 14: only the frames, axes and anchors the loop reads; the rest of mj_kinematics
  // (inertial and geom frames) when the inertia or mj() needs it (ensure_kinematics)
  if (chain_) (*chain_kin_)(m(), d);
  else mj_kinematics(m(), d);
  kinematics_valid_ = !chain_;
  com_valid_ = false;  // mj_comPos only when the inertia needs it
}

void RobotData::use_mujoco_kinematics(bool on) {
  chain_ = !on && chain_kin_;
  set_positions(theta_);
}

void RobotData::ensure_kinematics() {
  if (kinematics_valid_) return;
  mj_kinematics(m(), data_.get());
  kinematics_valid_ = true;
}

Eigen::Vector3d RobotData::site_position(int site) const {
  return Eigen::Map<const Eigen::Vector3d>(data_->site_xpos + 3 * site);
}

Eigen::Matrix3d RobotData::site_rotation(int site) const {
  return Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(data_->site_xmat + 9 * site);
}

// eq. 1: ṙ = J(θ) θ̇. For a chain of hinges, column j is aⱼ × (p − oⱼ) (position) and aⱼ
// (rotation), with aⱼ, oⱼ the world axis and anchor of joint j from mj_kinematics and p the
// site; 0 for joints that do not move the site. Equal to mj_jacSite (tested) without the
// mj_comPos it needs, which is half the cost of a control step's kinematics.
void RobotData::site_jacobian(int site, PositionJacobian& J) {
  const mjData* d = data_.get();
  const mjtNum* p = d->site_xpos + 3 * site;
  const bool* moves = model_.joints_moving_site(site).data();
  J.resize(3, n_);
  double* row0 = J.data();  // row-major 3 × n: rows at 0, n, 2n
  for (int j = 0; j < n_; ++j) {  // plain loop: the Eigen maps and temporaries cost ~3×
    const mjtNum *a = d->xaxis + 3 * j, *o = d->xanchor + 3 * j;
    const double r0 = p[0] - o[0], r1 = p[1] - o[1], r2 = p[2] - o[2];
    const bool on = moves[j];
    row0[j] = on ? a[1] * r2 - a[2] * r1 : 0.0;
    row0[n_ + j] = on ? a[2] * r0 - a[0] * r2 : 0.0;
    row0[2 * n_ + j] = on ? a[0] * r1 - a[1] * r0 : 0.0;
  }
}

void RobotData::site_jacobian(int site, PositionJacobian& Jp, PositionJacobian& Jr) {
  site_jacobian(site, Jp);
  const bool* moves = model_.joints_moving_site(site).data();
  const mjtNum* axes = data_->xaxis;
  Jr.resize(3, n_);
  double* row0 = Jr.data();
  for (int j = 0; j < n_; ++j)
    for (int k = 0; k < 3; ++k) row0[k * n_ + j] = moves[j] ? axes[3 * j + k] : 0.0;
}

void RobotData::site_jacobian_mujoco(int site, PositionJacobian& Jp, PositionJacobian& Jr) {
  ensure_com();
  Jp.resize(3, n_);
  Jr.resize(3, n_);
  mj_jacSite(m(), data_.get(), Jp.data(), Jr.data(), site);
}

void RobotData::ensure_com() {
  if (com_valid_) return;
  ensure_kinematics();
  mj_comPos(m(), data_.get());
  com_valid_ = true;
}

void RobotData::site_bias_acceleration(int site, const JointVec& qdot, Eigen::Vector3d& linear,
                                       Eigen::Vector3d& angular) {
  const JointVec theta = theta_;
  const double speed = qdot.norm();
  // step along θ̇ of 1e-6 rad: truncation O(h²) ≈ 1e-12, rounding ≈ 1e-10 relative
  const double h = speed > 0 ? 1e-6 / speed : 0.0;
  if (h == 0.0) {
    linear.setZero();
    angular.setZero();
    return;
  }
  PositionJacobian Jp, Jr;
  set_positions(theta + h * qdot);
  site_jacobian(site, Jp, Jr);
  linear = Jp * qdot;
  angular = Jr * qdot;
  set_positions(theta - h * qdot);
  site_jacobian(site, Jp, Jr);
  linear = (linear - Jp * qdot) / (2 * h);
  angular = (angular - Jr * qdot) / (2 * h);
  set_positions(theta);
}

void RobotData::inertia(JointMat& M) {
  ensure_com();
  mj_crb(m(), data_.get());
  compat::full_inertia(m(), data_.get(), scratch_.data());  // n × n, row-major
  M = scratch_;
}

double RobotData::kinetic_energy(const JointVec& qdot) {
  if (chain_) return chain_kin_->kinetic_energy(data_.get(), qdot.data());
  inertia(scratch_kinetic_);
  return 0.5 * qdot.dot(scratch_kinetic_ * qdot);
}

void RobotData::gravity_torque(const JointVec& theta, JointVec& tau) {
  set_positions(theta);
  ensure_com();  // cinert, cdof
  mjData* d = data_.get();
  // mj_rne reads qvel, cvel and cdof_dot: with all three zero its result is the gravity part
  // of qfrc_bias only (no Coriolis or centrifugal terms)
  mju_zero(d->qvel, m()->nv);
  mju_zero(d->cvel, 6 * m()->nbody);
  mju_zero(d->cdof_dot, 6 * m()->nv);
  tau.resize(n_);
  mj_rne(m(), d, 0, tau.data());
}

void RobotData::set_timestep(double h) {
  if (!own_model_) own_model_.reset(mj_copyModel(nullptr, model_.mj()));
  own_model_->opt.timestep = h;
}

void RobotData::scale_servos(double scale) {
  if (!own_model_) own_model_.reset(mj_copyModel(nullptr, model_.mj()));
  mjModel* mm = own_model_.get();
  const double root = std::sqrt(scale);
  for (int i = 0; i < mm->nu; ++i) {
    mm->actuator_gainprm[mjNGAIN * i] *= scale;      // kp
    mm->actuator_biasprm[mjNBIAS * i + 1] *= scale;  // −kp
    mm->actuator_biasprm[mjNBIAS * i + 2] *= root;   // −kv
  }
  for (int i = 0; i < mm->ntendon; ++i) mm->tendon_damping[i] *= root;
}

double RobotData::timestep() const { return m()->opt.timestep; }

void RobotData::reset_state(const JointVec& theta) {
  mjData* d = data_.get();
  mj_resetData(m(), d);
  for (int i = 0; i < n_; ++i) d->qpos[i] = theta(i);
  theta_ = theta;
  mj_forward(m(), d);
  com_valid_ = kinematics_valid_ = true;
}

bool RobotData::has_joint_servos() const {
  const mjModel* mm = m();
  if (mm->nu != n_) return false;
  for (int i = 0; i < n_; ++i) {
    const mjtNum* bias = mm->actuator_biasprm + mjNBIAS * i;
    if (mm->actuator_trntype[i] != mjTRN_JOINT || mm->actuator_trnid[2 * i] != i ||
        mm->actuator_gaintype[i] != mjGAIN_FIXED || mm->actuator_biastype[i] != mjBIAS_AFFINE ||
        mm->actuator_dyntype[i] != mjDYN_NONE || !(mm->actuator_gainprm[mjNGAIN * i] > 0) ||
        bias[1] != -mm->actuator_gainprm[mjNGAIN * i] || bias[2] > 0)
      return false;
  }
  return true;
}

void RobotData::set_servo_targets(const JointVec& theta_ref, const JointVec& qdot_ref) {
  const mjModel* mm = m();
  for (int i = 0; i < n_; ++i) {
    const mjtNum kp = mm->actuator_gainprm[mjNGAIN * i];
    // velocity feed-forward through the servo's kv and the joint's own damping c (the friction
    // compensation of the real drive): force + damping = kp(θ_ref − θ) + (kv + c)(θ̇_ref − θ̇)
    const mjtNum kv = -mm->actuator_biasprm[mjNBIAS * i + 2] + mm->dof_damping[i];
    data_->ctrl[i] = theta_ref(i) + (kv / kp) * qdot_ref(i);
  }
}

void RobotData::set_applied_forces(const JointVec& tau) {
  for (int i = 0; i < n_; ++i) data_->qfrc_applied[i] = tau(i);
}

void RobotData::step() {
  mj_step(m(), data_.get());
  com_valid_ = false;
  kinematics_valid_ = true;
}

JointVec RobotData::qpos() const { return Eigen::Map<const JointVec>(data_->qpos, n_); }
JointVec RobotData::qvel() const { return Eigen::Map<const JointVec>(data_->qvel, n_); }

double RobotData::max_servo_force_ratio() const {
  const mjModel* mm = m();
  double ratio = 0;
  for (int i = 0; i < mm->nu; ++i) {
    if (!mm->actuator_forcelimited[i]) continue;
    const double limit = std::max(-mm->actuator_forcerange[2 * i], mm->actuator_forcerange[2 * i + 1]);
    if (limit > 0) ratio = std::max(ratio, std::abs(data_->actuator_force[i]) / limit);
  }
  return ratio;
}

}  // namespace ikb
