// Runs that end `diverged` say when and why in their summary (diverged_reason and the diverged_*
// metrics, hence summary.json, sweep.csv and `ikbench schema`), not only on stderr.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include "ikb/runner/metrics.hpp"
#include "ikb/runner/output.hpp"
#include "ikb/runner/run.hpp"
#include "ikb/runner/run_checks.hpp"
#include "ikb/runner/scenario.hpp"
#include "ikb/sim/model_cache.hpp"

namespace ikb {
namespace {

namespace fs = std::filesystem;

// scenarios/figure8.yaml with `extra` laid over it, loaded from a temporary file.
Scenario paper_with(const std::string& name, const std::string& extra) {
  const fs::path dir = fs::temp_directory_path() / "ikb_divergence_test";
  fs::create_directories(dir);
  const fs::path file = dir / (name + ".yaml");
  std::ofstream(file) << "extends: " IKB_SOURCE_DIR "/scenarios/figure8.yaml\n" << extra;
  return load_scenario(file.string());
}

RunResult run_one(const Scenario& sc, const std::string& solver) { return run(sc, *shared_model(sc.model), solver); }

TEST(Divergence, ADynamicRunThatLeavesTheLimitsSaysWhenAndWhichJoint) {
  // Δt = 0.2 s: the servos overshoot and a joint flies far beyond its limit (issue 12)
  const Scenario sc = paper_with("dynamic_dt", "mode: dynamic\ndt: 0.2\nduration: 20\napproach: {duration: 0}\n");
  const RunResult r = run_one(sc, "qp-pdnn");
  const Summary& s = r.summary;
  ASSERT_EQ(s.status, "diverged");
  const double t = s.metric("diverged_at_s"), joint = s.metric("diverged_joint");
  const double value = s.metric("diverged_value"), limit = s.metric("diverged_limit");
  EXPECT_GT(t, 0);
  EXPECT_LT(t, sc.duration);
  ASSERT_GE(joint, 1);
  ASSERT_LE(joint, 7);
  const JointLimits& lim = shared_model(sc.model)->limits();
  const int j = static_cast<int>(joint) - 1;
  EXPECT_TRUE(limit == lim.lower(j) || limit == lim.upper(j)) << limit;
  EXPECT_GT(std::abs(value - limit), kDivergedJointExcess) << value;
  EXPECT_GT(value > limit ? value - lim.upper(j) : lim.lower(j) - value, kDivergedJointExcess);
  EXPECT_NE(s.diverged_reason.find("joint " + std::to_string(j + 1) + " at "), std::string::npos) << s.diverged_reason;
  EXPECT_NE(s.diverged_reason.find("beyond its"), std::string::npos) << s.diverged_reason;
  // the last row is the step before: its time plus Δt is when the state was found out of range
  ASSERT_FALSE(r.trace.empty());
  EXPECT_DOUBLE_EQ(r.trace.back().t + sc.dt, t);
  const std::string json = summary_json(s);
  EXPECT_NE(json.find("\"diverged_reason\": \"joint " + std::to_string(j + 1)), std::string::npos) << json;
  EXPECT_NE(json.find("\"diverged_joint\": " + std::to_string(j + 1) + ","), std::string::npos) << json;
}

TEST(Divergence, AKinematicRunWhoseSolverOutputBlowsUpNamesTheJointAndTheValue) {
  // a tracking gain of 1e12 /s on the start's error asks for θ̇ far above 1e6 rad/s at once
  const Scenario sc = paper_with("huge_gain", "duration: 0.1\ntracking_gain: 1e12\napproach: {duration: 0}\n");
  const RunResult r = run_one(sc, "pinv");
  const Summary& s = r.summary;
  ASSERT_EQ(s.status, "diverged");
  EXPECT_EQ(s.metric("diverged_at_s"), 0.0);
  EXPECT_TRUE(r.trace.empty());  // nothing non-finite or unbounded reaches the trace
  const double value = s.metric("diverged_value");
  EXPECT_GT(std::abs(value), 1e6);
  EXPECT_EQ(s.metric("diverged_limit"), 1e6);
  const int joint = static_cast<int>(s.metric("diverged_joint"));
  EXPECT_NE(s.diverged_reason.find("the solver's output for joint " + std::to_string(joint) + " is "),
            std::string::npos) << s.diverged_reason;
  EXPECT_NE(s.diverged_reason.find("at t = 0 s, beyond ±1e+06"), std::string::npos) << s.diverged_reason;
}

// Runaway (metrics.hpp): θ̇ above 10⁴ × the velocity limit but below 1e6 rad/s ends the run at
// that row; an error beyond max(0.5 m, 2 × the start's) after the approach does too.
TEST(Divergence, AJointSpeedFarBeyondItsLimitIsARunaway) {
  // a gain of 1e6 /s on the start's 4.2 cm error asks for ~4e4 m/s: θ̇ ≫ 1e4 × 1.7 rad/s, < 1e6
  const Scenario sc = paper_with("fast", "duration: 0.1\ntracking_gain: 1e6\napproach: {duration: 0}\n");
  const Summary s = run_one(sc, "pinv").summary;
  ASSERT_EQ(s.status, "diverged");
  EXPECT_EQ(s.metric("diverged_at_s"), 0.0);
  EXPECT_EQ(s.metric("diverged_limit"), kRunawaySpeedRatio);
  EXPECT_GT(s.metric("diverged_value"), kRunawaySpeedRatio);
  EXPECT_EQ(s.diverged_reason.rfind("runaway: joint ", 0), 0u) << s.diverged_reason;
  EXPECT_NE(s.diverged_reason.find("times its velocity limit at t = 0 s, beyond 1e+04 times"), std::string::npos)
      << s.diverged_reason;
}

TEST(Divergence, AnErrorThatRunsAwayAfterTheApproachEndsTheRun) {
  // kdl-pinv (unbounded) loses the UR5e's elbow path at the stretched elbow
  const Scenario sc = load_scenario(IKB_SOURCE_DIR "/scenarios/ur5e/elbow.yaml");
  const RunResult r = run_one(sc, "kdl-pinv");
  const Summary& s = r.summary;
  ASSERT_EQ(s.status, "diverged");
  EXPECT_EQ(s.diverged_reason.rfind("runaway: the error ‖r − r_d‖ reached ", 0), 0u) << s.diverged_reason;
  EXPECT_EQ(s.metric("diverged_limit"), kRunawayError);
  EXPECT_GT(s.metric("diverged_value"), kRunawayError);
  EXPECT_LT(s.metric("completed_s"), sc.duration);
  ASSERT_FALSE(r.trace.empty());
  EXPECT_GT(r.trace.back().err, kRunawayError);  // the row that ran away is kept
  for (const auto& row : r.trace) EXPECT_LE(row.t < 0 ? 0.0 : row.err, r.trace.back().err);
}

TEST(Divergence, ARunThatDoesNotDivergeHasNoReasonAndNullFields) {
  const Scenario sc = paper_with("fine", "duration: 0.05\n");
  const Summary s = run_one(sc, "dls").summary;
  EXPECT_EQ(s.status, "ok");
  EXPECT_TRUE(s.diverged_reason.empty());
  for (const char* key : {"diverged_at_s", "diverged_joint", "diverged_value", "diverged_limit"})
    EXPECT_TRUE(std::isnan(s.metric(key))) << key;
  const std::string json = summary_json(s);
  EXPECT_NE(json.find("\"diverged_reason\": null,"), std::string::npos) << json;
  EXPECT_NE(json.find("\"diverged_joint\": null,"), std::string::npos) << json;
}

TEST(Divergence, TheSchemaListsTheReasonAndTheFields) {
  const std::string schema = metrics_schema_json();
  for (const char* key : {"\"diverged_reason\"", "\"diverged_at_s\"", "\"diverged_joint\"", "\"diverged_value\"",
                          "\"diverged_limit\""})
    EXPECT_NE(schema.find(key), std::string::npos) << key;
}

TEST(Divergence, EveryCauseIsDescribedInOneLine) {
  using C = Divergence::Cause;
  auto text = [](C cause, int joint, double value, double limit) {
    Divergence d;
    d.cause = cause;
    d.t = 1.5;
    d.joint = joint;
    d.value = value;
    d.limit = limit;
    d.margin = 0.05;
    return describe(d);
  };
  EXPECT_EQ(text(C::solver_status, -1, NAN, NAN), "the solver returned status diverged at t = 1.5 s");
  EXPECT_EQ(text(C::output_size, -1, 3, 7), "the solver returned 3 values for 7 joints at t = 1.5 s");
  EXPECT_EQ(text(C::output_value, 1, NAN, 1e6), "the solver's output for joint 2 is nan at t = 1.5 s, not finite");
  EXPECT_EQ(text(C::output_value, 1, -2e7, 1e6), "the solver's output for joint 2 is -2e+07 at t = 1.5 s, beyond ±1e+06");
  EXPECT_EQ(text(C::joint_velocity, 6, 3e6, 1e6),
            "the integrated velocity of joint 7 is 3e+06 rad/s at t = 1.5 s, beyond ±1e+06 rad/s");
  EXPECT_EQ(text(C::joint_position, 3, 12.1, 2.0944),
            "joint 4 at 12.1 rad at t = 1.5 s, beyond its upper limit 2.094 rad by more than 0.05 rad");
  EXPECT_EQ(text(C::joint_position, 3, -3, -2.0944),
            "joint 4 at -3 rad at t = 1.5 s, beyond its lower limit -2.094 rad by more than 0.05 rad");
  EXPECT_EQ(text(C::joint_position, 0, NAN, NAN), "joint 1 at nan rad at t = 1.5 s: the simulated state is not finite");
  EXPECT_EQ(text(C::runaway_error, -1, 0.84, 0.5),
            "runaway: the error ‖r − r_d‖ reached 0.84 m at t = 1.5 s, beyond 0.5 m (the larger of 0.5 m and twice "
            "the error at the start)");
  EXPECT_EQ(text(C::runaway_speed, 2, 12000, 1e4),
            "runaway: joint 3 moved at 1.2e+04 times its velocity limit at t = 1.5 s, beyond 1e+04 times");
}

TEST(Divergence, JointExcursionFindsTheFirstJointBeyondItsLimitByTheMargin) {
  JointLimits lim;
  lim.lower = JointVec::Constant(3, -1.0);
  lim.upper = JointVec::Constant(3, 1.0);
  lim.velocity = JointVec::Constant(3, 1.0);
  Divergence d;
  EXPECT_FALSE(joint_excursion(JointVec::Constant(3, 1.0 + 0.5 * kDivergedJointExcess), lim, 0.1, d));
  JointVec q = JointVec::Zero(3);
  q(1) = -1.0 - 2 * kDivergedJointExcess;
  ASSERT_TRUE(joint_excursion(q, lim, 0.3, d));
  EXPECT_EQ(d.joint, 1);
  EXPECT_EQ(d.limit, -1.0);
  EXPECT_EQ(d.t, 0.3);
  q(1) = 0, q(2) = NAN;
  ASSERT_TRUE(joint_excursion(q, lim, 0.3, d));
  EXPECT_EQ(d.joint, 2);
  EXPECT_TRUE(std::isnan(d.limit));
}

}  // namespace
}  // namespace ikb

// A solver that ignores ξ± (dls) on the joint-limit scenario: the runner holds joint 4 at its
// limit, so the row's θ̇ (what kinetic energy, speeds and violations are computed from) is the
// realised one, 0 for the held joint, while cmd_dq keeps the solver's command; where no joint is
// held the two are the same bits.
TEST(RealisedVelocity, AJointHeldAtItsLimitMovesAtZeroWhileItsCommandIsKept) {
  const ikb::Scenario sc = ikb::load_scenario(IKB_SOURCE_DIR "/scenarios/figure8_limit.yaml");
  const auto model = ikb::shared_model(sc.model);
  const ikb::RunResult r = ikb::run_kinematic(sc, *model, "dls");
  const double upper = model->limits().upper(3);
  int held = 0, free_rows = 0;
  for (const auto& row : r.trace) {
    const bool at_limit = row.q(3) == upper && row.dq_cmd(3) > 0;
    if (at_limit) {
      ++held;
      EXPECT_EQ(row.dq(3), 0) << "t = " << row.t;
      EXPECT_NEAR(row.ke, 0.5 * row.dq.dot(sc.H_diagonal.asDiagonal() * row.dq), 1e-15) << "t = " << row.t;
    } else if (row.q(3) < upper - 0.01) {
      ++free_rows;
      ASSERT_TRUE(row.dq == row.dq_cmd) << "t = " << row.t;
    }
  }
  EXPECT_GT(held, 100);  // the held interval (about 7 s of this run)
  EXPECT_GT(free_rows, 10000);
}
