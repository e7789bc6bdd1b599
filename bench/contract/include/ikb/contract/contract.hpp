#pragma once
// The solver contract: the checks every solver must pass, built-in or plug-in. The gtest suite
// (tests/contract_test.cpp) runs them on every catalog solver and `ikbench check-solver NAME`
// runs them on one and prints the table: one code for both. Problems are made from the paper's
// 7-joint KUKA LWR's own kinematics (MuJoCo; another robot's with check-solver --scenario), seeded,
// so every figure is reproducible.
#include <cmath>
#include <functional>
#include <memory>
#include <type_traits>
#include <random>
#include <string>
#include <vector>

#include "ikb/core/case_probe.hpp"
#include "ikb/core/param_spec.hpp"
#include "ikb/sim/robot_data.hpp"
#include "ikb/sim/robot_model.hpp"
#include "ikb/solvers/solver_entry.hpp"

namespace ikb::contract {

enum class Outcome { pass, fail, skip, info };

struct Check {
  std::string name;       // "task (position)", "bounds", ...
  Outcome outcome = Outcome::pass;
  std::string figure;     // what was measured ("worst miss 3.1e-15")
  std::string threshold;  // what passes ("< 1e-06"), or why it was skipped
};

// The solver under test: its entry (a SolverEntry, or a PositionSolverEntry for the position
// contract), checked parameter values and robot facts. make() builds a fresh instance (the
// determinism checks compare two).
// The solver as the checks call it: each solve marked in the process's CaseProbe
// (ikb/core/case_probe.hpp), so that a crash under `check-solver` names its call.
class ProbedSolver final : public Solver {
 public:
  explicit ProbedSolver(std::unique_ptr<Solver> inner) : inner_(std::move(inner)) {}
  std::string_view name() const override { return inner_->name(); }
  StepResult solve(const Problem& p, JointVec& qdot) override {
    probe_solve_begins_now(NAN);
    const StepResult r = inner_->solve(p, qdot);
    probe_solve_ends();
    return r;
  }
  void reset() override { inner_->reset(); }

 private:
  std::unique_ptr<Solver> inner_;
};

template <class Entry>
struct SubjectOf {
  const Entry* entry = nullptr;
  ParamSet params;
  SolverContext context;
  auto make() const {
    if constexpr (std::is_same_v<Entry, SolverEntry>)
      return std::unique_ptr<Solver>(std::make_unique<ProbedSolver>(entry->make(params, context)));
    else
      return entry->make(params, context);
  }
};
using Subject = SubjectOf<SolverEntry>;
// The entry with its declared defaults (the scenario loader's ParamSet for an empty section).
template <class Entry>
SubjectOf<Entry> default_subject(const Entry& entry, const SolverContext& context) {
  SubjectOf<Entry> s{&entry, ParamSet(entry.params), context};
  check_params(entry.params, s.params);
  if (entry.check) entry.check(s.params);
  return s;
}

// The problems a run would build on the arm of `scene` (an MJCF path or a URDF robot's model-cache
// key, Scenario::model): H of eq. 5 is the paper's for 7 joints, I otherwise.
class RobotProblems {
 public:
  explicit RobotProblems(const std::string& scene);
  // At θ with commanded velocity v (position task, m = 3), or the pose with angular velocity w.
  Problem at(const JointVec& theta, const Eigen::Vector3d& v, bool pose = false,
             const Eigen::Vector3d& w = Eigen::Vector3d::Zero());
  // A posture inside 70 % of each range with σ_min(J) > 0.15 (far from singularities).
  JointVec regular_posture(std::mt19937_64& rng);
  // A posture anywhere within 99 % of each range (near the limits too).
  JointVec any_posture(std::mt19937_64& rng) const;
  // A seeded problem drawn in this order on every compiler: the posture (regular or any), then
  // v = v_scale·gaussian3, then for the pose task w = w_scale·gaussian3. (Draws written as
  // arguments of one call, at(any_posture(rng), gaussian3(rng)), are unsequenced: GCC and clang
  // drew different problems.)
  Problem draw(std::mt19937_64& rng, bool regular, double v_scale, bool pose = false, double w_scale = 0.0);
  int dof() const { return model_.dof(); }
  const RobotModel& model() const { return model_; }

 private:
  // The upper limit of joint i, the scale of its draws (π for a joint without limits).
  double span(int i) const;
  std::shared_ptr<const RobotModel> shared_;  // from the model cache: an MJCF path or a URDF robot's key
  const RobotModel& model_;
  RobotData data_;
  int ee_;
};

// Three independent N(0, 1) draws, in order.
Eigen::Vector3d gaussian3(std::mt19937_64& rng);

// One control step as the contract's task checks count it: reset, then solve() on the same
// problem until a call moves θ̇ by at most kSettled·(1 + |θ̇|∞) (its fixed point) or
// entry.settle_calls calls. A network's convergence rate varies by orders of magnitude from one
// problem to the next (qp-pdnn: ~2·10⁴ calls on most problems, 2·10⁶ on one whose free joints'
// Jacobian is nearly rank-deficient), so a fixed count is either too short or far too slow.
inline constexpr double kSettled = 1e-14;
StepResult settled_step(const SolverEntry& entry, Solver& s, const Problem& p, JointVec& qdot);

// Jθ̇ ≈ ṙ on 100 random regular problems: relative miss < 1e-6 (exact), < 0.05 (damped), or
// Jθ̇·ṙ > 0 (descent).
Check task_position(const Subject& s, RobotProblems& robot);
// The same for the 6-D pose task on 30 problems with cond(J) < 10 (those with an active bound
// not counted; damped: < 0.1).
Check task_pose(const Subject& s, RobotProblems& robot);
// Solvers whose entry says takes_bounds: ξ⁻ − 1e-12 ≤ θ̇ ≤ ξ⁺ + 1e-12 on 200 problems near the
// limits with often infeasible ṙ (skipped otherwise: the runner clamps θ instead).
Check bounds(const Subject& s, RobotProblems& robot);
// At θ = 0 (stretched out, J loses rank): θ̇ finite and |θ̇|∞ < 100 rad/s, or `diverged` reported.
Check singular(const Subject& s, RobotProblems& robot);
// The same 40-step sequence three times: a fresh instance, again after reset(), a second fresh
// instance; every θ̇ bit-identical.
Check determinism(const Subject& s, RobotProblems& robot);
// Heap allocations in 20 steps after a warm-up pass over them: 0.
Check allocations(const Subject& s, RobotProblems& robot);
// Solvers whose entry says solves_qp: θ̇ within 1e-6 rad/s of qp-exact's minimiser and its KKT
// residual (with qp-exact's multiplier) < 1e-6, on 40 problems qp-exact solves.
Check kkt(const Subject& s, RobotProblems& robot);

struct StepTiming {
  std::string solver;
  double median_ns = 0, p99_ns = 0, max_ns = 0;
};
// What the subject did on each call of the timed loop (every call looked at).
struct CallAudit {
  std::size_t calls = 0, allocations = 0;
  std::size_t bad_output = 0, first_bad = 0;  // calls whose θ̇ is not n finite values; the first (1-based)
  std::size_t fp_changed = 0, first_fp = 0;   // calls that left the FP environment changed
  std::string fp_what;                        // how the first one changed it
};
// Wall time per solve() on a 1000-step smooth joint path, the subject, dls and qp-exact in
// turns of the same loop (`rounds` passes each; fewer once the subject has taken 2 s: a solver
// far slower than the control period): median, p99 and max. `audit`: the subject's
// every call (allocations, output, the FP environment: restored after a call changes it).
std::vector<StepTiming> step_times(const Subject& s, RobotProblems& robot, int rounds = 5, CallAudit* audit = nullptr);
// The timed loop's rows: output on every call, heap allocations on every call, FP environment
// (each: fail on one call), time per call (p99 below the control period), time per step (info).
std::vector<Check> every_call_checks(const Subject& s, RobotProblems& robot, double period_s);

// The contract as named parts (check-solver runs each in its own worker process, so that a
// crash names its part): table order, one or more rows each.
struct NamedCheck {
  std::string name;
  std::function<std::vector<Check>(const Subject&, RobotProblems&)> run;
};
std::vector<NamedCheck> contract_checks(double period_s = 1e-3);
// Every part in table order. `period_s`: the control period the time per call is held to.
std::vector<Check> run_contract(const Subject& s, RobotProblems& robot, double period_s = 1e-3);

// A row that passes when `ok`; a figure from a printf format of one number.
Check make(std::string name, bool ok, std::string figure, std::string threshold);
std::string fmt(const char* format, double value);

// The table check-solver prints: check, result, measured, threshold.
std::string contract_table(const std::vector<Check>& checks);
bool passed(const std::vector<Check>& checks);
const char* outcome_name(Outcome o);

}  // namespace ikb::contract
