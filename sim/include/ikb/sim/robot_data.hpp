#pragma once
// Per-run kinematic state (MuJoCo's mjData) with preallocated Eigen outputs. One per thread.
// Nothing here allocates after construction (set_timestep allocates once, at set-up).
// The physics part (dynamic mode) is at the end: state, servo targets, applied forces, mj_step.
#include <Eigen/Core>
#include <memory>

#include "ikb/sim/robot_model.hpp"
#include "ikb/core/types.hpp"

struct mjData_;

namespace ikb {
namespace sim {
class ChainKinematics;
}

// 3 × n, row-major as MuJoCo writes it.
using PositionJacobian = Eigen::Matrix<double, 3, Eigen::Dynamic, Eigen::RowMajor, 3, kMaxDof>;

class RobotData {
 public:
  explicit RobotData(const RobotModel& model);

  // θ, then forward kinematics: every output below refers to it. For a chain of hinges only the
  // body and site frames, joint axes and anchors (sim/src/chain_kinematics.hpp); MuJoCo's full
  // mj_kinematics runs when the inertia, the gravity torque or mj() needs it.
  void set_positions(const JointVec& theta);
  const JointVec& positions() const { return theta_; }
  // Always run MuJoCo's full mj_kinematics in set_positions and take kinetic_energy from M(θ)
  // (the behaviour before issues 14 and 11; for side-by-side benchmarks and cross-checks).
  void use_mujoco_kinematics(bool on);

  // World position of a site, metres.
  Eigen::Vector3d site_position(int site) const;
  // World rotation of a site (columns: the site's axes in the world frame).
  Eigen::Matrix3d site_rotation(int site) const;
  // 3 × n position Jacobian of a site, ∂x/∂θ (eq. 1), from the joint axes and anchors.
  void site_jacobian(int site, PositionJacobian& J);
  // Position and rotation Jacobians (ω = Jr θ̇, world frame) of a site.
  void site_jacobian(int site, PositionJacobian& Jp, PositionJacobian& Jr);
  // J̇θ̇ of a site (position rows, then rotation rows) at the current θ, by central differences
  // of the Jacobian along θ̇: (J(θ + hθ̇) − J(θ − hθ̇)) θ̇ / 2h. Leaves the state at θ.
  void site_bias_acceleration(int site, const JointVec& qdot, Eigen::Vector3d& linear,
                              Eigen::Vector3d& angular);
  // The same two Jacobians by MuJoCo's mj_jacSite (for tests and cross-checks).
  void site_jacobian_mujoco(int site, PositionJacobian& Jp, PositionJacobian& Jr);
  // n × n joint-space inertia matrix M(θ), by mj_comPos + mj_crb + mj_fullM.
  void inertia(JointMat& M);
  // ½θ̇ᵀM(θ)θ̇ at the current θ: for a chain of hinges from the body velocities without M
  // (sim/src/chain_kinematics.hpp, equal to the quadratic form to rounding, tests/sim_test.cpp);
  // with use_mujoco_kinematics(true) or another model, from inertia().
  double kinetic_energy(const JointVec& qdot);

  // τ_g(θ): the gravity part of MuJoCo's bias force (what qfrc_bias holds at zero velocity),
  // by mj_rne with θ̇ = 0 and no acceleration. Sets θ (as set_positions) and leaves this data's
  // velocities zero: call it on a kinematic data, not on the one that runs the physics.
  void gravity_torque(const JointVec& theta, JointVec& tau);

  // ---- physics (dynamic mode) ----
  // Physics step h, s: this data gets its own copy of the model with opt.timestep = h (the
  // shared RobotModel stays untouched). Allocates; call once at set-up.
  void set_timestep(double h);
  // The servos' stiffness (position actuators' kp) × `scale`, their damping (kv and the fixed
  // tendons' damping, the joint-impedance law's D ∝ √k) × √scale: on this data's own model copy,
  // at set-up (allocates once).
  void scale_servos(double scale);
  double timestep() const;
  // qpos = θ, qvel = 0, time 0, controls and applied forces 0, then mj_forward.
  void reset_state(const JointVec& theta);
  // The model's servos (one actuator per joint, actuator i on joint i, force =
  // kp·ctrl − kp·θ − kv·θ̇, see models/kuka_lwr/scene.xml): true if the model has them.
  bool has_joint_servos() const;
  // Servo targets θ_ref, θ̇_ref: ctrl = θ_ref + ((kv + c)/kp) θ̇_ref with c the joint damping, so
  // that the actuator force is kp(θ_ref − θ) + kv(θ̇_ref − θ̇) + c θ̇_ref (clamped to its
  // forcerange by MuJoCo): a PD servo with velocity feed-forward that also cancels the joint's
  // viscous damping at the reference velocity (the drive's friction compensation).
  void set_servo_targets(const JointVec& theta_ref, const JointVec& qdot_ref);
  // Generalised forces added by the user (MuJoCo's qfrc_applied), N·m.
  void set_applied_forces(const JointVec& tau);
  // One mj_step of timestep(). Invalidates the kinematic outputs above until set_positions.
  void step();
  JointVec qpos() const;  // θ of the physics state
  JointVec qvel() const;  // θ̇ of the physics state
  // max over actuators of |actuator force| / its force limit after the last step (0 if unlimited)
  double max_servo_force_ratio() const;

  mjData_* mj() {
    ensure_kinematics();
    return data_.get();
  }

 private:
  struct Deleter {
    void operator()(mjData_* d) const;
  };
  struct ModelDeleter {
    void operator()(mjModel_* m) const;
  };
  struct ChainDeleter {
    void operator()(sim::ChainKinematics* c) const;
  };
  const mjModel_* m() const;
  const RobotModel& model_;
  std::unique_ptr<mjModel_, ModelDeleter> own_model_;  // set by set_timestep / scale_servos only
  std::unique_ptr<mjData_, Deleter> data_;
  void ensure_com();  // mj_comPos once per set_positions, when needed
  void ensure_kinematics();  // the full mj_kinematics once per set_positions, when needed
  int n_;
  JointVec theta_;
  bool com_valid_ = false;
  std::unique_ptr<sim::ChainKinematics, ChainDeleter> chain_kin_;  // when it applies to the model
  bool chain_ = false;              // set_positions uses chain_kin_
  bool kinematics_valid_ = false;   // the full mj_kinematics ran for θ
  Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor, kMaxDof, kMaxDof> scratch_;
  JointMat scratch_kinetic_;  // M(θ) for kinetic_energy's MuJoCo path
};

}  // namespace ikb
