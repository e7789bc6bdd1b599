#include "ikb/core/serial_chain.hpp"

#include <cmath>

#include <Eigen/Geometry>

namespace ikb {

void SerialChain::add_joint(const Frame& fixed_before, const Eigen::Vector3d& axis, double reference) {
  fixed_.push_back(fixed_before);
  axis_.push_back(axis.normalized());
  reference_.push_back(reference);
}

Eigen::Matrix3d axis_rotation(const Eigen::Vector3d& a, double phi) {
  const double c = std::cos(phi), s = std::sin(phi), v = 1 - c;
  Eigen::Matrix3d R;
  R << c + a.x() * a.x() * v, a.x() * a.y() * v - a.z() * s, a.x() * a.z() * v + a.y() * s,  //
      a.y() * a.x() * v + a.z() * s, c + a.y() * a.y() * v, a.y() * a.z() * v - a.x() * s,     //
      a.z() * a.x() * v - a.y() * s, a.z() * a.y() * v + a.x() * s, c + a.z() * a.z() * v;
  return R;
}

Frame SerialChain::forward(const JointVec& theta) const {
  Frame T;
  for (std::size_t i = 0; i < axis_.size(); ++i) {
    T = T * fixed_[i];
    T.R = T.R * axis_rotation(axis_[i], theta(static_cast<Eigen::Index>(i)) - reference_[i]);
  }
  return T * tip_;
}

Frame SerialChain::jacobian(const JointVec& theta, PoseJacobian& J) const {
  const int n = dof();
  Eigen::Matrix<double, 3, kMaxDof> axes, origins;
  Frame T;
  for (int i = 0; i < n; ++i) {
    T = T * fixed_[static_cast<std::size_t>(i)];
    axes.col(i) = T.R * axis_[static_cast<std::size_t>(i)];
    origins.col(i) = T.p;
    T.R = T.R * axis_rotation(axis_[static_cast<std::size_t>(i)], theta(i) - reference_[static_cast<std::size_t>(i)]);
  }
  const Frame flange = T * tip_;
  J.resize(6, n);
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector3d a = axes.col(i);
    J.col(i).head<3>() = a.cross(flange.p - origins.col(i));
    J.col(i).tail<3>() = a;
  }
  return flange;
}

Eigen::Matrix<double, 6, 1> pose_error(const Frame& current, const Frame& target) {
  Eigen::Matrix<double, 6, 1> e;
  e.head<3>() = target.p - current.p;
  const Eigen::AngleAxisd rot(Eigen::Matrix3d(target.R * current.R.transpose()));
  e.tail<3>() = rot.angle() * rot.axis();
  return e;
}

}  // namespace ikb
