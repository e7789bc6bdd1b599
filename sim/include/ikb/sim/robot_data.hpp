#pragma once
// Per-run kinematic state (MuJoCo's mjData) with preallocated Eigen outputs. One per thread.
// Nothing here allocates after construction.
#include <Eigen/Core>
#include <memory>

#include "ikb/sim/robot_model.hpp"
#include "ikb/solvers/types.hpp"

struct mjData_;

namespace ikb {

using PositionJacobian = Eigen::Matrix<double, 3, kDof, Eigen::RowMajor>;

class RobotData {
 public:
  explicit RobotData(const RobotModel& model);

  // θ, then forward kinematics (mj_kinematics + mj_comPos): every output below refers to it.
  void set_positions(const JointVec& theta);
  const JointVec& positions() const { return theta_; }

  // World position of a site, metres.
  Eigen::Vector3d site_position(int site) const;
  // World rotation of a site (columns: the site's axes in the world frame).
  Eigen::Matrix3d site_rotation(int site) const;
  // 3 × 7 position Jacobian of a site, ∂x/∂θ (eq. 1), by mj_jacSite.
  void site_jacobian(int site, PositionJacobian& J);
  // Position and rotation Jacobians (ω = Jr θ̇, world frame) of a site.
  void site_jacobian(int site, PositionJacobian& Jp, PositionJacobian& Jr);
  // J̇θ̇ of a site (position rows, then rotation rows) at the current θ, by central differences
  // of the Jacobian along θ̇: (J(θ + hθ̇) − J(θ − hθ̇)) θ̇ / 2h. Leaves the state at θ.
  void site_bias_acceleration(int site, const JointVec& qdot, Eigen::Vector3d& linear,
                              Eigen::Vector3d& angular);
  // 7 × 7 joint-space inertia matrix M(θ), by mj_crb + mj_fullM.
  void inertia(JointMat& M);

  mjData_* mj() { return data_.get(); }

 private:
  struct Deleter {
    void operator()(mjData_* d) const;
  };
  const RobotModel& model_;
  std::unique_ptr<mjData_, Deleter> data_;
  JointVec theta_ = JointVec::Zero();
  Eigen::Matrix<double, kDof, kDof, Eigen::RowMajor> scratch_;
};

}  // namespace ikb
