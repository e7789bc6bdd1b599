#include "ikb/sim/robot_data.hpp"

#include <mujoco/mujoco.h>

#include "mujoco_compat.hpp"

namespace ikb {

void RobotData::Deleter::operator()(mjData_* d) const { mj_deleteData(d); }

RobotData::RobotData(const RobotModel& model)
    : model_(model), data_(mj_makeData(model.mj())) {
  set_positions(JointVec::Zero());
}

void RobotData::set_positions(const JointVec& theta) {
  theta_ = theta;
  mjData* d = data_.get();
  for (int i = 0; i < kDof; ++i) d->qpos[i] = theta(i);
  mj_kinematics(model_.mj(), d);
  mj_comPos(model_.mj(), d);
}

Eigen::Vector3d RobotData::site_position(int site) const {
  return Eigen::Map<const Eigen::Vector3d>(data_->site_xpos + 3 * site);
}

Eigen::Matrix3d RobotData::site_rotation(int site) const {
  return Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(data_->site_xmat + 9 * site);
}

void RobotData::site_jacobian(int site, PositionJacobian& J) {
  // eq. 1: ṙ = J(θ) θ̇
  mj_jacSite(model_.mj(), data_.get(), J.data(), nullptr, site);
}

void RobotData::site_jacobian(int site, PositionJacobian& Jp, PositionJacobian& Jr) {
  mj_jacSite(model_.mj(), data_.get(), Jp.data(), Jr.data(), site);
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
  mj_crb(model_.mj(), data_.get());
  compat::full_inertia(model_.mj(), data_.get(), scratch_.data());
  M = scratch_;
}

}  // namespace ikb
