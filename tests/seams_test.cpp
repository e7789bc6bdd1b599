// The open seams of docs/design.md: the one step builder is what every caller sees, and the
// run-time joint count runs a 6-joint arm through the same loop as the paper's 7-joint one.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "ikb/runner/metrics.hpp"
#include "ikb/runner/registry.hpp"
#include "ikb/runner/run.hpp"
#include "ikb/runner/scenario.hpp"
#include "ikb/runner/step_builder.hpp"
#include "ikb/sim/model_cache.hpp"
#include "problem_recorder.hpp"

namespace ikb {
namespace {

struct Recorded {
  double t;
  Problem p;
};

void expect_same(const Problem& a, const Problem& b) {
  EXPECT_EQ(a.J, b.J);
  EXPECT_EQ(a.rdot, b.rdot);
  EXPECT_EQ(a.lower, b.lower);
  EXPECT_EQ(a.upper, b.upper);
  EXPECT_EQ(a.H, b.H);
  EXPECT_EQ(a.theta, b.theta);
  EXPECT_EQ(a.q_lower, b.q_lower);
  EXPECT_EQ(a.q_upper, b.q_upper);
  EXPECT_EQ(a.dt, b.dt);
}

// The Problems a loop hands its solver (through the step hook), from t = 0 on.
std::vector<Recorded> problems_of(const Scenario& sc, const RobotModel& model, const std::string& solver) {
  std::vector<Recorded> out;
  run(sc, model, solver, [&](const StepView& v) {
    if (v.t >= 0) out.push_back({v.t, v.problem});
  });
  return out;
}

// Kinematic loop, dynamic loop (noise off), and FullStep — the full control step ikb_micro's
// BM_FullControlStep and ikb_cost's full:SOLVER time — build bit-identical Problems at the same
// (t, θ): all go through StepBuilder::build.
TEST(StepBuilder, TheLoopsAndTheBenchmarksSeeTheSameProblem) {
  for (const char* file : {"figure8.yaml", "figure8_pose.yaml", "figure8_mass.yaml"}) {
    SCOPED_TRACE(file);
    Scenario sc = load_scenario(std::string(IKB_SOURCE_DIR "/scenarios/") + file);
    sc.duration = 0.05;
    sc.approach_duration = 0.01;
    const auto model = shared_model(sc.model);
    const auto kinematic = problems_of(sc, *model, "dls");
    Scenario dyn = sc;
    dyn.mode = Mode::dynamic;
    dyn.dynamic.noise_std = 0;
    const auto dynamic = problems_of(dyn, *model, "dls");
    ASSERT_EQ(kinematic.size(), 50u);
    ASSERT_EQ(dynamic.size(), 50u);

    micro::FullStep full(sc, *model);  // what the benchmarks time
    RobotData data(*model);
    StepBuilder direct(sc, *model, data, sc.initial_posture);
    Problem p = direct.initial_problem();
    const JointVec zero = JointVec::Zero(model->dof());
    auto solver = solver_entry("dls").make(ParamSet(solver_entry("dls").params), {model->dof(), sc.urdf});
    JointVec qdot;
    for (const auto& list : {kinematic, dynamic}) {
      for (const auto& r : list) {
        full(*solver, micro::RecordedStep{r.t, {}, {}, r.p}, qdot);
        expect_same(full.problem(), r.p);
        direct.build(r.t, r.p.theta, zero, p);
        expect_same(p, r.p);
      }
    }
  }
}

// A 6-joint arm (the UR5e) through the kinematic loop with two solvers, sized by the model.
TEST(SixJointArm, RunsThroughTheKinematicLoopWithTwoSolvers) {
  Scenario sc = load_scenario(IKB_SOURCE_DIR "/scenarios/ur5e/figure8.yaml");
  ASSERT_EQ(sc.dof, 6);
  sc.duration = 2.0;
  const auto model = shared_model(sc.model);
  for (const char* solver : {"qp-pdnn", "dls"}) {
    SCOPED_TRACE(solver);
    const RunResult r = run_kinematic(sc, *model, solver);
    EXPECT_EQ(r.summary.status, "ok");
    ASSERT_EQ(r.trace.size(), static_cast<std::size_t>(std::llround((sc.duration + sc.approach_duration) / sc.dt)));
    EXPECT_EQ(r.trace.front().q.size(), 6);
    EXPECT_EQ(r.trace.front().dq.size(), 6);
    EXPECT_EQ(r.summary.metric("position_limit_violations"), 0);
    // tracks the figure-eight: DLS to a millimetre, the network within its lag (≈ 2 cm)
    EXPECT_LT(r.summary.metric("mean_error_m"), std::string(solver) == "dls" ? 1e-3 : 3e-2);
    EXPECT_TRUE(std::isfinite(r.summary.metric("peak_joint_acceleration")));
  }
}

// A size mismatch with the model is an input error naming the field and n.
TEST(SixJointArm, PostureAndHAreSizedByTheModel) {
  const std::string dir = IKB_SOURCE_DIR "/scenarios/ur5e/";
  for (const auto& [key, value, fragment] :
       std::vector<std::tuple<std::string, std::string, std::string>>{
           {"initial_posture", "[0, 0, 0, 0, 0, 0, 0]", "list of 6 numbers"},
           {"H", "[1, 1, 1, 1, 1, 1, 1]", "list of 6 numbers"},
           {"H", "paper", "7-joint"}}) {
    try {
      load_scenario_with(dir + "figure8.yaml", {{key, value}});
      ADD_FAILURE() << key << " accepted";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
    }
  }
}

// Every metric of the table is written; kinematic runs leave the servo metrics undefined, and a
// path that stays within the reach the outside-the-reach ones, a run that did not diverge
// the diverged_* ones, and a tracking run the pose-reaching ones.
TEST(MetricsTable, EveryEntryHasAValueAndTheServoOnesAreNullWithoutServos) {
  Scenario sc = load_scenario(IKB_SOURCE_DIR "/scenarios/figure8.yaml");
  sc.duration = 0.2;
  const auto model = shared_model(sc.model);
  const RunResult r = run_kinematic(sc, *model, "qp-pdnn");
  ASSERT_EQ(r.summary.values.size(), metric_table().size());
  for (std::size_t i = 0; i < metric_table().size(); ++i) {
    const std::string& key = metric_table()[i].key;
    const bool undefined = key.rfind("servo_", 0) == 0 || key.rfind("diverged_", 0) == 0 ||
                           key == "mean_error_unreachable_m" || key == "max_error_unreachable_m" ||
                           key == "max_beyond_reach_m" || key == "peak_joint_speed_ratio_unreachable" ||
                           metric_table()[i].scope == MetricScope::pose_reaching;
    EXPECT_EQ(std::isnan(r.summary.values[i]), undefined) << key;
  }
  // peak ‖θ̈‖ is the largest backward difference of θ̇ between rows of [0, T]
  double peak = 0;
  for (std::size_t i = 1; i < r.trace.size(); ++i)
    if (r.trace[i - 1].t >= 0) peak = std::max(peak, (r.trace[i].dq - r.trace[i - 1].dq).norm() / sc.dt);
  EXPECT_DOUBLE_EQ(r.summary.metric("peak_joint_acceleration"), peak);
  EXPECT_DOUBLE_EQ(r.summary.metric("time_ok_s"), static_cast<double>(r.summary.status_counts[0]) * sc.dt);
  EXPECT_EQ(r.summary.metric("time_unreachable_s"), 0);
  EXPECT_DOUBLE_EQ(r.summary.metric("mean_error_reachable_m"), r.summary.metric("mean_error_m"));
  // peak |θ̇ᵢ|/θ̇maxᵢ over the rows of [0, T]
  double ratio = 0;
  for (const auto& row : r.trace)
    if (row.t >= 0) ratio = std::max(ratio, row.dq.cwiseAbs().cwiseQuotient(model->limits().velocity).maxCoeff());
  EXPECT_DOUBLE_EQ(r.summary.metric("peak_joint_speed_ratio"), ratio);
  // all of this path is reachable: the reachable peak is the peak; the stall needs a still arm
  EXPECT_DOUBLE_EQ(r.summary.metric("peak_joint_speed_ratio_reachable"), ratio);
  EXPECT_EQ(r.summary.metric("longest_stall_s"), 0);
}

}  // namespace
}  // namespace ikb
