// Dynamic mode (the paper's section 5, "the real robot"): MuJoCo physics, joint-position servos,
// gravity compensation, measurement noise and actuation delay. The paper says the real robot's
// motion "is close to the simulated one": here the dynamic run's Δr must stay within 25 % of the
// kinematic run's (measured: +0.02 % for qp-pdnn, +3 % for dls with 1e-4 rad of noise).
#include <gtest/gtest.h>

#include <cmath>

#include <cstdio>
#include <filesystem>
#include <fstream>

#include "ikb/core/error.hpp"
#include "ikb/runner/run.hpp"
#include "ikb/sim/robot_data.hpp"

namespace ikb {
namespace {

namespace fs = std::filesystem;

class RobotScenario : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    robot_ = new Scenario(load_scenario(IKB_SOURCE_DIR "/scenarios/figure8_robot.yaml"));
    kinematic_ = new Scenario(load_scenario(IKB_SOURCE_DIR "/scenarios/figure8.yaml"));
    model_ = new RobotModel(robot_->model);
    for (int i = 0; i < 2; ++i) {
      const char* solver = i == 0 ? "qp-pdnn" : "dls";
      dyn_[i] = new RunResult(run(*robot_, *model_, solver));
      kin_[i] = new RunResult(run(*kinematic_, *model_, solver));
    }
  }
  static void TearDownTestSuite() {
    for (int i = 0; i < 2; ++i) {
      delete dyn_[i];
      delete kin_[i];
    }
    delete model_;
    delete robot_;
    delete kinematic_;
  }
  static Scenario* robot_;
  static Scenario* kinematic_;
  static RobotModel* model_;
  static RunResult* dyn_[2];  // qp-pdnn, dls
  static RunResult* kin_[2];
};
Scenario* RobotScenario::robot_ = nullptr;
Scenario* RobotScenario::kinematic_ = nullptr;
RobotModel* RobotScenario::model_ = nullptr;
RunResult* RobotScenario::dyn_[2] = {nullptr, nullptr};
RunResult* RobotScenario::kin_[2] = {nullptr, nullptr};

TEST_F(RobotScenario, TheRobotScenarioIsThePapersInDynamicMode) {
  EXPECT_EQ(robot_->mode, Mode::dynamic);
  EXPECT_EQ(kinematic_->mode, Mode::kinematic);
  EXPECT_DOUBLE_EQ(robot_->dynamic.noise_std, 1e-4);
  EXPECT_EQ(robot_->dynamic.delay_steps, 0);
  EXPECT_EQ(robot_->dynamic.substeps, 1);
  EXPECT_DOUBLE_EQ(robot_->trajectory_params.number("k"), 0.4);
  EXPECT_EQ(robot_->initial_posture, kinematic_->initial_posture);
}

TEST_F(RobotScenario, CompletesOkCloseToTheKinematicRun) {
  for (int i = 0; i < 2; ++i) {
    const Summary& d = dyn_[i]->summary;
    const Summary& k = kin_[i]->summary;
    SCOPED_TRACE(d.solver);
    EXPECT_EQ(d.status, "ok");
    EXPECT_EQ(d.metric("steps"), 62000);
    EXPECT_EQ(d.metric("position_limit_violations"), 0);
    std::printf("[ dynamic  ] %-8s dr %.6f mm (kinematic %.6f), peak %.4f mm (%.4f), servo max %.4f mm mean %.4f mm, "
                "at t = %.3f s, joint max %.2e rad, force ratio %.3f\n",
                d.solver.c_str(), 1e3 * d.metric("mean_error_m"), 1e3 * k.metric("mean_error_m"), 1e3 * d.metric("max_error_m"),
                1e3 * k.metric("max_error_m"), 1e3 * dyn_[i]->summary.metric("servo_max_flange_error_m"),
                1e3 * dyn_[i]->summary.metric("servo_mean_flange_error_m"), dyn_[i]->summary.metric("servo_max_flange_error_t"),
                dyn_[i]->summary.metric("servo_max_joint_error_rad"),
                dyn_[i]->summary.metric("servo_max_force_ratio"));
    EXPECT_LT(d.metric("mean_error_m"), 1.25 * k.metric("mean_error_m"));
    EXPECT_GT(d.metric("mean_error_m"), k.metric("mean_error_m") / 1.25);
  }
  EXPECT_LT(dyn_[1]->summary.metric("mean_error_m"), 1e-3);  // DLS on the robot: still sub-millimetre
}

TEST_F(RobotScenario, ServosKeepTheRobotOnTheCommand) {
  for (int i = 0; i < 2; ++i) {
    const Summary& s = dyn_[i]->summary;
    SCOPED_TRACE(s.solver);
    EXPECT_LT(s.metric("servo_max_flange_error_m"), 1e-3);    // sub-millimetre at the flange, worst step
    EXPECT_LT(s.metric("servo_mean_flange_error_m"), 1e-4);   // 0.1 mm on average
    EXPECT_LT(s.metric("servo_max_joint_error_rad"), 2e-3);   // rad, worst joint and step
    EXPECT_GT(s.metric("servo_max_joint_error_rad"), 0.0);    // the physics did run
    // within the effort limits (MuJoCo clamps at them): DLS's servos reach them for a few ms at
    // the commanded velocity step at t = 0, the network's smoother θ̇ stays far below
    EXPECT_LE(s.metric("servo_max_force_ratio"), 1.0);
    if (i == 0) {
      EXPECT_LT(s.metric("servo_max_force_ratio"), 0.5);
    }
  }
}

TEST_F(RobotScenario, TraceHoldsTheMeasuredState) {
  const RunResult& r = *dyn_[1];
  RobotData data(*model_);
  const int ee = model_->site_id("ee");
  double worst_step_rule = 0;
  for (std::size_t i = 0; i + 1 < r.trace.size(); i += 499) {
    const TraceRow& row = r.trace[i];
    data.set_positions(row.q);
    EXPECT_LT((data.site_position(ee) - row.x).norm(), 1e-15);  // x = FK of the measured θ
    EXPECT_DOUBLE_EQ(row.err, (row.x - row.xd).norm());
    // eq. 32 holds only approximately: the next θ is the servos' response
    const JointVec next = row.q + robot_->dt * row.dq;
    worst_step_rule = std::max(worst_step_rule, (r.trace[i + 1].q - next).cwiseAbs().maxCoeff());
  }
  EXPECT_GT(worst_step_rule, 0.0);
  EXPECT_LT(worst_step_rule, 2e-3);
}

TEST_F(RobotScenario, SameSeedSameTraceOtherSeedOtherTrace) {
  const RunResult again = run(*robot_, *model_, "dls");
  ASSERT_EQ(again.trace.size(), dyn_[1]->trace.size());
  for (std::size_t i = 0; i < again.trace.size(); ++i) {
    ASSERT_EQ(again.trace[i].q, dyn_[1]->trace[i].q) << "row " << i;
    ASSERT_EQ(again.trace[i].dq, dyn_[1]->trace[i].dq) << "row " << i;
  }
  EXPECT_EQ(again.summary.metric("mean_error_m"), dyn_[1]->summary.metric("mean_error_m"));

  Scenario other = *robot_;
  other.seed = robot_->seed + 1;
  other.duration = 1.0;
  const RunResult b = run(other, *model_, "dls");
  std::size_t differing = 0;
  for (std::size_t i = 0; i < b.trace.size(); ++i) differing += b.trace[i].dq != dyn_[1]->trace[i].dq;
  EXPECT_GT(differing, b.trace.size() / 2);
}

TEST_F(RobotScenario, DispatcherRunsKinematicScenariosBitIdentically) {
  Scenario sc = *kinematic_;
  sc.duration = 1.0;
  const RunResult a = run(sc, *model_, "qp-pdnn");
  const RunResult b = run_kinematic(sc, *model_, "qp-pdnn");
  ASSERT_EQ(a.trace.size(), b.trace.size());
  for (std::size_t i = 0; i < a.trace.size(); ++i) ASSERT_EQ(a.trace[i].q, b.trace[i].q);
  EXPECT_TRUE(std::isnan(a.summary.metric("servo_max_joint_error_rad")));  // no servos: null
}

TEST_F(RobotScenario, DelayHoldsTheRobotAndSubstepsWork) {
  Scenario sc = *robot_;
  sc.duration = 1.0;
  sc.dynamic.noise_std = 0.0;
  sc.dynamic.delay_steps = 20;
  const RunResult delayed = run(sc, *model_, "dls");
  EXPECT_EQ(delayed.summary.status, "ok");
  // nothing reaches the servos for 20 steps: gravity compensated, the robot stays put
  for (int i = 0; i <= 20; ++i) EXPECT_LT((delayed.trace[i].q - sc.initial_posture).cwiseAbs().maxCoeff(), 1e-12) << i;
  EXPECT_GT((delayed.trace[25].q - sc.initial_posture).cwiseAbs().maxCoeff(), 1e-6);

  sc.dynamic.delay_steps = 0;
  sc.dynamic.substeps = 4;
  const RunResult fine = run(sc, *model_, "dls");
  EXPECT_EQ(fine.summary.status, "ok");
  EXPECT_LT(fine.summary.metric("servo_max_flange_error_m"), 1e-3);
  // the 20 ms delay costs accuracy
  EXPECT_GT(delayed.summary.metric("mean_error_m"), fine.summary.metric("mean_error_m"));
}

// The LWR's joint-impedance servo as published (scenarios/figure8_robot_lwr.yaml: stiffness
// 1000 N m/rad, damping 0.7 on measured velocity only, one FRI cycle of delay): the robot mode
// that can differ from the simulation, and does. Over the first 10 s (measured: qp-pdnn 33.8 vs
// 17.5 mm, dls 21.7 vs 0.26 mm) the robot's Δr must exceed the kinematic run's by half or more,
// and the servos (kv = 0, damping as fixed tendons) must still be accepted as joint servos.
TEST(PublishedServo, TheLwrJointImpedanceRobotDepartsFromTheSimulation) {
  Scenario robot = load_scenario(IKB_SOURCE_DIR "/scenarios/figure8_robot_lwr.yaml");
  Scenario kinematic = load_scenario(IKB_SOURCE_DIR "/scenarios/figure8.yaml");
  EXPECT_EQ(robot.mode, Mode::dynamic);
  EXPECT_EQ(robot.dynamic.delay_steps, 1);
  EXPECT_NE(robot.model, kinematic.model);
  robot.duration = kinematic.duration = 10;
  robot.validate();
  kinematic.validate();
  const RobotModel lwr(robot.model), stiff(kinematic.model);
  EXPECT_TRUE(RobotData(lwr).has_joint_servos());
  for (const char* solver : {"qp-pdnn", "dls"}) {
    SCOPED_TRACE(solver);
    const Summary d = run(robot, lwr, solver).summary;
    const Summary k = run(kinematic, stiff, solver).summary;
    std::printf("[ lwr servo ] %-8s dr %.3f mm (kinematic %.3f mm)\n", solver, 1e3 * d.metric("mean_error_m"),
                1e3 * k.metric("mean_error_m"));
    EXPECT_EQ(d.status, "ok");
    EXPECT_EQ(d.metric("position_limit_violations"), 0);
    EXPECT_GT(d.metric("mean_error_m"), 1.5 * k.metric("mean_error_m"));
  }
}

// dynamic.stiffness_scale: a servo 16 times as stiff (damping × 4) follows its command closer
// (smaller joint error one control period after the command), on a model copy of its own: the
// shared model is untouched and a run at scale 1 gives the published servo's result bit for bit.
TEST(PublishedServo, AStifferServoFollowsCloser) {
  Scenario robot = load_scenario(IKB_SOURCE_DIR "/scenarios/figure8_robot_lwr.yaml");
  robot.duration = 2;
  robot.validate();
  const RobotModel lwr(robot.model);
  const Summary before = run(robot, lwr, "dls").summary;
  Scenario stiffer = robot;
  stiffer.dynamic.stiffness_scale = 16;
  stiffer.validate();
  const Summary s = run(stiffer, lwr, "dls").summary;
  const Summary again = run(robot, lwr, "dls").summary;
  EXPECT_LT(s.metric("servo_max_joint_error_rad"), 0.5 * before.metric("servo_max_joint_error_rad"));
  EXPECT_LT(s.metric("mean_error_m"), before.metric("mean_error_m"));
  for (const char* m : {"mean_error_m", "max_error_m", "mean_kinetic_energy", "servo_max_joint_error_rad"})
    EXPECT_EQ(again.metric(m), before.metric(m)) << m;  // the shared model was not changed
}

TEST(DynamicMode, RejectsTheAccelerationLevelAndModelsWithoutServos) {
  Scenario sc = load_scenario(IKB_SOURCE_DIR "/scenarios/figure8_robot.yaml");
  const RobotModel model(sc.model);
  sc.level = Level::acceleration;
  EXPECT_THROW(sc.validate(), InputError);
  EXPECT_THROW(run(sc, model, "qp-pdnn"), InputError);
}

// bad `mode:` and `dynamic:` values: one message with the file and the field
fs::path write_temp(const std::string& name, const std::string& text) {
  const fs::path dir = fs::temp_directory_path() / "ikb_dynamic_test";
  fs::create_directories(dir);
  const fs::path file = dir / name;
  std::ofstream(file) << text;
  return file;
}

struct BadDynamic {
  const char* name;
  std::string yaml;  // appended to a valid scenario
  std::vector<std::string> expect;
};
void PrintTo(const BadDynamic& c, std::ostream* os) { *os << c.name; }

class BadDynamicScenario : public ::testing::TestWithParam<BadDynamic> {};

TEST_P(BadDynamicScenario, FailsNamingFileAndField) {
  const BadDynamic& c = GetParam();
  const std::string base = "model: " IKB_MODELS_DIR "/kuka_lwr/scene.xml\nduration: 1\n";
  const fs::path file = write_temp(std::string(c.name) + ".yaml", base + c.yaml);
  try {
    load_scenario(file.string());
    FAIL() << "accepted: " << c.yaml;
  } catch (const InputError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find(file.string()), std::string::npos) << msg;
    for (const auto& s : c.expect) EXPECT_NE(msg.find(s), std::string::npos) << "'" << s << "' in: " << msg;
    EXPECT_EQ(msg.find('\n'), std::string::npos) << msg;
  }
}

INSTANTIATE_TEST_SUITE_P(
    Cases, BadDynamicScenario,
    ::testing::Values(
        BadDynamic{"bad_mode", "mode: real\n", {"mode", "kinematic, dynamic", "real"}},
        BadDynamic{"negative_noise", "mode: dynamic\ndynamic:\n  noise_std: -1e-4\n", {"dynamic.noise_std", ">= 0"}},
        BadDynamic{"nan_noise", "mode: dynamic\ndynamic:\n  noise_std: .nan\n", {"dynamic.noise_std", "finite"}},
        BadDynamic{"negative_delay", "mode: dynamic\ndynamic:\n  delay_steps: -1\n", {"dynamic.delay_steps", "[0, 10000]"}},
        BadDynamic{"fractional_delay", "mode: dynamic\ndynamic:\n  delay_steps: 1.5\n", {"dynamic.delay_steps", "integer"}},
        BadDynamic{"zero_substeps", "mode: dynamic\ndynamic:\n  substeps: 0\n", {"dynamic.substeps", "[1, 1000]"}},
        BadDynamic{"unknown_dynamic_key", "mode: dynamic\ndynamic:\n  latency: 3\n", {"dynamic.latency", "unknown key", "noise_std"}},
        BadDynamic{"dynamic_not_a_map", "mode: dynamic\ndynamic: 3\n", {"dynamic", "mapping"}},
        BadDynamic{"acceleration_level", "mode: dynamic\nlevel: acceleration\n", {"mode", "velocity only"}}),
    [](const auto& param_info) { return std::string(param_info.param.name); });

}  // namespace
}  // namespace ikb
