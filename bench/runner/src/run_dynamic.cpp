// Dynamic mode, the paper's section 5 ("the real robot"): the KUKA in joint-position mode
// follows the joint positions integrated from the solver's θ̇, under MuJoCo physics. See
// run.hpp (run_dynamic) for the loop and models/kuka_lwr/scene.xml for the servos.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <random>

#include <Eigen/Geometry>

#include "ikb/core/error.hpp"
#include "ikb/runner/registry.hpp"
#include "ikb/runner/run.hpp"
#include "ikb/runner/run_checks.hpp"
#include "ikb/sim/robot_data.hpp"
#include "ikb/core/bounds.hpp"
#include "ikb/runner/step_builder.hpp"
#include "run_common.hpp"

namespace ikb {

RunResult run_dynamic(const Scenario& sc, const RobotModel& model, const std::string& solver_name,
                      const StepHook& hook, TraceMode trace) {
  if (sc.level != Level::velocity)
    throw InputError(sc.file + ": mode: dynamic supports level: velocity only");
  const SolverEntry& entry = solver_entry(solver_name);
  auto solver = make_solver(sc, solver_name);
  const DynamicSettings& dyn = sc.dynamic;
  const int nj = model.dof();

  RobotData kin(model);      // kinematics at the measured and the noisy θ, gravity torque
  RobotData physics(model);  // the simulated robot: mj_step only
  physics.set_timestep(sc.dt / dyn.substeps);
  if (dyn.stiffness_scale != 1) physics.scale_servos(dyn.stiffness_scale);
  if (!physics.has_joint_servos())
    throw InputError(sc.file + ": model: mode: dynamic needs one joint-position servo per joint in '" +
                     model.path() + "' (<general> actuator i on joint i, gaintype fixed, biastype "
                     "affine, biasprm = 0 -kp -kv; see models/kuka_lwr/scene.xml)");
  warn_far_start(sc, model);

  StepBuilder builder(sc, model, kin, sc.initial_posture);
  const int site = builder.site();
  const StepCounts& n = builder.counts();
  detail::RunRecorder rec(sc, model, solver_name, n.total, trace);

  Problem p = builder.initial_problem();
  JointVec out, tau_g, noise = JointVec::Zero(nj), theta_seen;
  const JointVec zero = JointVec::Zero(nj);
  const StepKinematics& k = builder.kinematics();

  // the command θ_cmd (eq. 32) and the delay line of (θ_cmd, θ̇) sent to the servos
  JointVec theta_cmd = sc.initial_posture;
  const std::size_t line = static_cast<std::size_t>(dyn.delay_steps) + 1;
  std::vector<JointVec> delay_q(line, sc.initial_posture), delay_v(line, zero);
  std::size_t head = 0;

  std::mt19937_64 rng(sc.seed);
  std::normal_distribution<double> gauss(0.0, 1.0);

  physics.reset_state(sc.initial_posture);
  kin.set_positions(sc.initial_posture);

  ServoSample servo;
  Divergence divergence;
  JointVec sent_q = sc.initial_posture;                // the command the servos got at the previous step
  Eigen::Vector3d sent_x = kin.site_position(site);   // and its FK
  for (long long i = 0; i < n.total; ++i) {
    const double t = static_cast<double>(i - n.approach) * sc.dt;
    // the robot's state and how far it is from what it was told to reach by now
    const JointVec theta = physics.qpos();
    const JointVec measured_v = physics.qvel();  // the realised θ̇ of the row (the solver's is the command)
    kin.set_positions(theta);
    const Eigen::Vector3d x = kin.site_position(site);
    const Eigen::Matrix3d R = kin.site_rotation(site);
    servo.tracked = i > 0;
    servo.joint_error = (theta - sent_q).cwiseAbs().maxCoeff();
    servo.flange_error = (x - sent_x).norm();

    // what the solver sees: the measured θ plus encoder noise
    if (dyn.noise_std > 0)
      for (int j = 0; j < nj; ++j) noise(j) = dyn.noise_std * gauss(rng);
    theta_seen = theta + noise;
    builder.build(t, theta_seen, zero, p);  // eqs. 30 and 10 at θ_s
    if (hook) hook(StepView{t, k.rd, k.vd, p});

    if (!rec.solve(*solver, p, out, t)) break;  // diverged: nothing non-finite reaches the trace

    const Eigen::AngleAxisd rot_err(k.Rd * R.transpose());  // the held orientation, or R_d(t)
    const double err_rot = rot_err.angle();
    // ½θ̇ᵀM(θ)θ̇ at the measured θ, from body velocities: the builder left the data at θ_s, which
    // is θ itself without noise
    if (dyn.noise_std > 0) kin.set_positions(theta);
    const double ke_true = kin.kinetic_energy(measured_v);
    const double ke = sc.h_mode == HMode::mass ? ke_true  // else H diagonal: ½ Σ hᵢ θ̇ᵢ², no n × n product
                                                : 0.5 * measured_v.dot(sc.H_diagonal.cwiseProduct(measured_v));

    theta_cmd += sc.dt * out;  // eq. 32, on the command
    if (!entry.takes_bounds)
      theta_cmd = theta_cmd.cwiseMax(model.limits().lower).cwiseMin(model.limits().upper);
    delay_q[head] = theta_cmd;
    delay_v[head] = out;
    head = (head + 1) % line;  // the oldest entry: sent `delay_steps` steps ago (or the start)
    const JointVec previous_q = sent_q;
    sent_q = delay_q[head];
    const JointVec& sent_v = delay_v[head];
    kin.set_positions(sent_q);
    sent_x = kin.site_position(site);

    servo.force_ratio = 0;
    for (int s = 0; s < dyn.substeps; ++s) {
      // the drive's interpolator: from the previous command to the new one over the control
      // period, position reference at the start of each substep, velocity feed-forward θ̇
      const double w = static_cast<double>(s) / static_cast<double>(dyn.substeps);
      physics.set_servo_targets(previous_q + w * (sent_q - previous_q), sent_v);
      kin.gravity_torque(physics.qpos(), tau_g);  // the KUKA's internal gravity compensation
      physics.set_applied_forces(tau_g);
      physics.step();
      servo.force_ratio = std::max(servo.force_ratio, physics.max_servo_force_ratio());
    }
    // the row of this step; the servo errors measured at its start refer to the previous command
    if (!rec.record(t, theta, measured_v, x, k.rd, ke, ke_true, err_rot, &servo, &out)) break;  // ran away
    // the simulation blew up or a joint left its limits: end as diverged, with the reason
    if (joint_excursion(physics.qpos(), model.limits(), t + sc.dt, divergence)) {
      rec.physics_diverged(divergence);
      break;
    }
  }
  return rec.finish();
}

}  // namespace ikb
