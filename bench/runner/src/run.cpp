#include "ikb/runner/run.hpp"

#include <algorithm>
#include <cmath>

#include "ikb/runner/registry.hpp"
#include "ikb/runner/step_builder.hpp"
#include "ikb/sim/robot_data.hpp"
#include "ikb/runner/run_checks.hpp"
#include "run_common.hpp"

namespace ikb {

double Summary::metric(const std::string& key) const { return values.at(metric_index(key)); }

RunResult run_kinematic(const Scenario& sc, const RobotModel& model, const std::string& solver_name,
                        const StepHook& hook, TraceMode trace, Kinematics kinematics) {
  const SolverEntry& entry = solver_entry(solver_name);
  auto solver = make_solver(sc, solver_name);
  warn_far_start(sc, model);
  RobotData data(model);
  data.use_mujoco_kinematics(kinematics == Kinematics::mujoco);
  const bool accel = sc.level == Level::acceleration;
  StepBuilder builder(sc, model, data, sc.initial_posture);
  const StepCounts& n = builder.counts();
  detail::RunRecorder rec(sc, model, solver_name, n.total, trace);

  Problem p = builder.initial_problem();
  const bool mass = sc.h_mode == HMode::mass, massless = !model.massless_links().empty();
  JointVec theta = sc.initial_posture, qdot = JointVec::Zero(model.dof()), out;
  JointVec next(model.dof()), realised(model.dof());  // θ of the next row, (next − θ)/Δt
  const StepKinematics& k = builder.kinematics();

  for (long long i = 0; i < n.total; ++i) {
    const double t = static_cast<double>(i - n.approach) * sc.dt;
    builder.build(t, theta, qdot, p);  // eqs. 30 and 10 (or 21 and 26); data is at θ
    if (hook) hook(StepView{t, k.rd, k.vd, p});

    if (!rec.solve(*solver, p, out, t)) break;  // diverged: nothing non-finite reaches the trace

    // θ̇ of this row: the solver's output, or at the acceleration level θ̇ + Δt θ̈ (semi-implicit
    // Euler, so that θ of the next row is θ + Δt θ̇ as at the velocity level)
    qdot = accel ? JointVec(qdot + sc.dt * out) : out;
    if (accel && !rec.velocity_bounded(qdot, t)) break;
    // eq. 32; a solver that does not honour ξ± is held at the position limits by the runner, so
    // the joints move at the realised (next − θ)/Δt, not at the commanded θ̇ where one is clamped
    next = theta + sc.dt * qdot;
    realised = qdot;  // bit for bit where no limit holds the joint
    if (!entry.takes_bounds)
      for (int j = 0; j < next.size(); ++j) {
        const double held = std::clamp(next(j), model.limits().lower(j), model.limits().upper(j));
        if (held != next(j)) realised(j) = (held - theta(j)) / sc.dt, next(j) = held;
      }
    // ½θ̇ᵀM(θ)θ̇ of the realised θ̇: with H = M(θ) at the velocity level the builder has M in p.H,
    // else from the body velocities (no M needed); NaN when the model's inertias are placeholders
    // (a URDF without <inertial>)
    const double ke_true =
        massless ? NAN : mass && !accel ? 0.5 * realised.dot(p.H * realised) : data.kinetic_energy(realised);
    // H diagonal: ½ Σ hᵢ θ̇ᵢ², no n × n product
    const double ke = mass ? ke_true : 0.5 * realised.dot(sc.H_diagonal.cwiseProduct(realised));
    if (!rec.record(t, theta, realised, k.r, k.rd, ke, ke_true, k.rot_error, nullptr, &qdot)) break;  // ran away
    theta = next;
  }
  return rec.finish();
}

RunResult run(const Scenario& sc, const RobotModel& model, const std::string& solver,
              const StepHook& hook, TraceMode trace) {
  if (sc.task == Task::pose_reaching) return run_pose_reaching(sc, model, solver, trace, static_cast<bool>(hook));
  return sc.mode == Mode::dynamic ? run_dynamic(sc, model, solver, hook, trace)
                                  : run_kinematic(sc, model, solver, hook, trace);
}

}  // namespace ikb
