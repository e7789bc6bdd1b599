// Singular paths (issue 9): the arm's reach (sim/arm_reach.hpp), the scenarios/<robot>/reach.yaml
// and elbow.yaml lines built on it, every solver driven 5 cm beyond the reach and back, and the
// wrist.yaml orientation paths through each arm's wrist alignment.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <Eigen/SVD>
#include <cmath>
#include <iostream>
#include <numbers>
#include <random>

#include "ikb/runner/registry.hpp"
#include "ikb/runner/robots.hpp"
#include "ikb/runner/run.hpp"
#include "ikb/runner/scenario.hpp"
#include "ikb/sim/model_cache.hpp"
#include "ikb/sim/robot_data.hpp"

namespace ikb {
namespace {

// Every robot of models/ (robot_folders): each must have its reach, elbow and wrist scenarios.
const std::vector<std::string> kRobots = [] {
  std::vector<std::string> names;
  for (const RobotFolder& r : robot_folders(IKB_MODELS_DIR)) names.push_back(r.name);
  return names;
}();

Scenario reach_scenario(const std::string& robot) {
  return load_scenario(IKB_SOURCE_DIR "/scenarios/" + robot + "/reach.yaml");
}

Eigen::Vector3d vec3(const ParamSet& p, const char* key) {
  const auto& v = p.values(key);
  return {v[0], v[1], v[2]};
}

// The LWR's stretched reach is the sum of its link lengths (0.4 + 0.39 + 0.078 m, its README);
// no sampled configuration of any arm gets farther from the shoulder than R.
TEST(ArmReach, IsTheLargestShoulderToFlangeDistance) {
  EXPECT_NEAR(shared_model(reach_scenario("kuka_lwr").model)->reach().radius, 0.868, 1e-6);
  std::mt19937 rng(3);
  for (const auto& robot : kRobots) {
    SCOPED_TRACE(robot);
    const auto model = shared_model(reach_scenario(robot).model);
    const ArmReach& reach = model->reach();
    RobotData data(*model);
    const int ee = model->site_id("ee");
    double farthest = 0;
    for (int trial = 0; trial < 5000; ++trial) {
      JointVec q(model->dof());
      for (int i = 0; i < model->dof(); ++i)
        q(i) = std::uniform_real_distribution<double>(model->limits().lower(i), model->limits().upper(i))(rng);
      data.set_positions(q);
      farthest = std::max(farthest, (data.site_position(ee) - reach.shoulder_at(q(0))).norm());
    }
    EXPECT_LE(farthest, reach.radius + 1e-7);
    EXPECT_GT(farthest, 0.8 * reach.radius);  // the sampling covers the workspace
  }
}

// Each reach.yaml is what its header says: from inside, to R + 5 cm on the same ray.
TEST(ReachScenario, RunsFromInsideToFiveCentimetresBeyondTheReach) {
  for (const auto& robot : kRobots) {
    SCOPED_TRACE(robot);
    const Scenario sc = reach_scenario(robot);
    ASSERT_EQ(sc.trajectory_type, "line");
    const ArmReach& reach = shared_model(sc.model)->reach();
    const Eigen::Vector3d from = vec3(sc.trajectory_params, "from") - reach.shoulder;
    const Eigen::Vector3d to = vec3(sc.trajectory_params, "to") - reach.shoulder;
    EXPECT_LT(reach.beyond(vec3(sc.trajectory_params, "from")), -0.1);
    EXPECT_NEAR(reach.beyond(vec3(sc.trajectory_params, "to")), 0.05, 1e-3);
    EXPECT_LT(from.normalized().cross(to.normalized()).norm(), 1e-3);  // radial
    EXPECT_EQ(sc.solvers.size(), solver_catalog().size());
  }
}

// A run of a solver that ignores ξ± may lose the path near a singularity: it then ends as
// diverged by the runaway rule (metrics.hpp: the error beyond 0.5 m or the joint speed beyond
// 10⁴ × the limit), its trace finite up to there. Returns true for such a run (nothing more to
// check); any other divergence, or one of a solver that honours ξ±, fails.
bool ran_away(const RunResult& r, const std::string& solver) {
  if (r.summary.status != "diverged") return false;
  EXPECT_FALSE(solver_entry(solver).takes_bounds) << r.summary.diverged_reason;
  EXPECT_EQ(r.summary.diverged_reason.rfind("runaway: ", 0), 0u) << r.summary.diverged_reason;
  for (const auto& row : r.trace) EXPECT_TRUE(row.q.allFinite() && row.dq.allFinite()) << row.t;
  return true;
}

// elbow.yaml: the same ray, to just inside the reach: reachable throughout, through the
// stretched elbow; every solver without NaN, the bounded ones within their limits.
TEST(ElbowScenario, StaysJustInsideTheReachAndEverySolverRuns) {
  for (const auto& robot : kRobots) {
    SCOPED_TRACE(robot);
    const Scenario sc = load_scenario(IKB_SOURCE_DIR "/scenarios/" + robot + "/elbow.yaml");
    const auto model = shared_model(sc.model);
    const ArmReach& reach = model->reach();
    const double inside = -reach.beyond(vec3(sc.trajectory_params, "to"));
    EXPECT_GT(inside, 0);
    EXPECT_LT(inside, 2e-4);
    if (robot != "kuka_lwr" && robot != "ur5e") continue;
    for (const auto& name : sc.solvers) {
      SCOPED_TRACE(name);
      const RunResult r = run_kinematic(sc, *model, name);
      if (ran_away(r, name)) continue;
      for (const auto& row : r.trace) ASSERT_TRUE(row.q.allFinite() && row.dq.allFinite()) << row.t;
      EXPECT_EQ(r.summary.metric("time_unreachable_s"), 0);
      if (solver_entry(name).takes_bounds) {
        EXPECT_EQ(r.summary.metric("position_limit_violations"), 0);
        EXPECT_LE(r.summary.metric("peak_joint_speed_ratio"), 1 + 1e-9);
      }
    }
  }
}

class EverySolverOnReach : public ::testing::TestWithParam<std::string> {};

// No NaN and no divergence but a runaway of an unbounded solver (ran_away); the bounded ones stay within ξ± (no position or
// velocity limit crossed); the target leaves the reach by 5 cm, and no solver can be closer to
// it than that: Δr outside the reach ≥ how far beyond the reach r_d is, row by row.
TEST_P(EverySolverOnReach, NoNanBoundsHeldErrorAtLeastTheOvershoot) {
  const Scenario sc = reach_scenario(GetParam());
  const auto model = shared_model(sc.model);
  const ArmReach& reach = model->reach();
  for (const auto& name : sc.solvers) {
    SCOPED_TRACE(name);
    const RunResult r = run_kinematic(sc, *model, name);
    if (ran_away(r, name)) continue;
    ASSERT_EQ(r.summary.metric("completed_s"), sc.duration);
    double beyond_sum = 0, error_sum = 0;
    long long outside = 0;
    for (const auto& row : r.trace) {
      ASSERT_TRUE(row.q.allFinite() && row.dq.allFinite()) << row.t;
      const double beyond = reach.beyond(row.xd);
      if (row.t < 0 || beyond <= 0) continue;
      EXPECT_GE(row.err, beyond - 1e-6) << row.t;  // R is found to ~1e-7 m
      beyond_sum += beyond;
      error_sum += row.err;
      ++outside;
    }
    ASSERT_GT(outside, 0);
    EXPECT_NEAR(r.summary.metric("time_unreachable_s"), static_cast<double>(outside) * sc.dt, 1e-9);
    EXPECT_NEAR(r.summary.metric("mean_error_unreachable_m"), error_sum / static_cast<double>(outside), 1e-12);
    EXPECT_GE(r.summary.metric("mean_error_unreachable_m"), beyond_sum / static_cast<double>(outside));
    EXPECT_NEAR(r.summary.metric("max_beyond_reach_m"), 0.05, 1e-3);
    EXPECT_GE(r.summary.metric("max_error_unreachable_m"), 0.049);
    EXPECT_TRUE(std::isfinite(r.summary.metric("mean_error_reachable_m")));
    EXPECT_GT(r.summary.metric("peak_joint_speed_ratio"), 0);
    if (solver_entry(name).takes_bounds) {
      EXPECT_EQ(r.summary.metric("position_limit_violations"), 0);
      EXPECT_EQ(r.summary.metric("velocity_limit_violations"), 0);
      EXPECT_LE(r.summary.metric("peak_joint_speed_ratio"), 1 + 1e-9);
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Robots, EverySolverOnReach, ::testing::Values("kuka_lwr", "ur5e", "franka_panda"));

// wrist.yaml: the wrist joint whose value aligns two wrist axes (0-based) and that value: KUKA θ6
// = 0 (joints 5 and 7 coincide), Panda θ6 = π (joints 5 and 7 parallel, 0.088 m apart), UR5e θ5 =
// 0 (joints 4 and 6 coincide).
int wrist_joint(const std::string& robot) { return robot == "ur5e" ? 4 : 5; }
double wrist_aligned(const std::string& robot) { return robot == "franka_panda" ? std::numbers::pi : 0.0; }

Scenario wrist_scenario(const std::string& robot) {
  return load_scenario(IKB_SOURCE_DIR "/scenarios/" + robot + "/wrist.yaml");
}

// Each wrist.yaml is what its header says: the pose task, the flange held in place, and the exact
// QP's solution (qp-exact) crosses the wrist alignment twice (out and back) while tracking the
// orientation path. Prints the smallest singular value of the 6 × n Jacobian along the run: on the
// 6-joint UR5e it goes to 0 (a true singularity); the 7-joint arms keep rank 6 through their
// redundancy (σ_min small, not 0).
TEST(WristScenario, TheExactSolutionCrossesTheWristAlignment) {
  for (const auto& robot : kRobots) {
    SCOPED_TRACE(robot);
    const Scenario sc = wrist_scenario(robot);
    ASSERT_EQ(sc.task, Task::pose);
    ASSERT_TRUE(sc.orientation);
    EXPECT_EQ(sc.solvers.size(), solver_catalog().size());
    const auto model = shared_model(sc.model);
    RobotData data(*model);
    const int ee = model->site_id(sc.site), w = wrist_joint(robot);
    data.set_positions(sc.initial_posture);
    EXPECT_LT((data.site_position(ee) - vec3(sc.trajectory_params, "from")).norm(), 1e-5);  // from: the flange, to 1e-5 m
    EXPECT_EQ(vec3(sc.trajectory_params, "from"), vec3(sc.trajectory_params, "to"));
    const RunResult r = run_kinematic(sc, *model, "qp-exact");
    ASSERT_EQ(r.summary.metric("completed_s"), sc.duration);
    int crossings = 0;
    double closest = INFINITY, sigma_min = INFINITY, sigma_start = NAN, at = NAN;
    PositionJacobian Jp, Jr;
    Eigen::Matrix<double, 6, Eigen::Dynamic> J(6, model->dof());
    for (std::size_t i = 0; i < r.trace.size(); ++i) {
      const double off = r.trace[i].q(w) - wrist_aligned(robot);
      if (i > 0 && off * (r.trace[i - 1].q(w) - wrist_aligned(robot)) <= 0) ++crossings;
      closest = std::min(closest, std::abs(off));
      data.set_positions(r.trace[i].q);
      data.site_jacobian(ee, Jp, Jr);
      J << Jp, Jr;
      const double s = Eigen::JacobiSVD<Eigen::MatrixXd>(J).singularValues().minCoeff();
      if (i == 0) sigma_start = s;
      if (s < sigma_min) sigma_min = s, at = r.trace[i].t;
    }
    std::cout << robot << " wrist: joint " << w + 1 << " crosses " << wrist_aligned(robot) << " " << crossings
              << " times (closest " << closest << " rad); sigma_min of J: " << sigma_start << " at t = 0, "
              << sigma_min << " at t = " << at << " s; qp-exact max rotation error "
              << r.summary.metric("max_rotation_error_rad") << " rad\n";
    EXPECT_EQ(crossings, 2);
    EXPECT_LT(closest, 2e-4);  // one step's motion of the joint
    EXPECT_LT(sigma_min, 0.5 * sigma_start);
    if (robot == "ur5e") {
      EXPECT_LT(sigma_min, 1e-3);
    }
    EXPECT_LT(r.summary.metric("max_rotation_error_rad"), robot == "ur5e" ? 0.02 : 1e-3);
  }
}

// The pose task tracks the orientation path (ω_d fed forward, g·e_rot for the rest): on the LWR
// qp-exact and dls stay within 0.5 mrad of R_d(t), which turns 1 rad away and back, and within
// 0.05 mm of the held point.
TEST(WristScenario, PoseTaskTracksTheOrientationPath) {
  const Scenario sc = wrist_scenario("kuka_lwr");
  const auto model = shared_model(sc.model);
  for (const std::string name : {"qp-exact", "dls"}) {
    SCOPED_TRACE(name);
    const RunResult r = run_kinematic(sc, *model, name, {}, TraceMode::none);
    EXPECT_LT(r.summary.metric("max_rotation_error_rad"), 5e-4);
    EXPECT_GT(r.summary.metric("max_rotation_error_rad"), 0);
    EXPECT_LT(r.summary.metric("max_error_m"), 5e-5);
  }
  // At the acceleration level (kp = 100, kd = 20) ω̇_d is fed forward too: without it the lag
  // would be about max|φ̈|/kp = 3e-3 rad; qp-exact stays within 1e-4 rad (3.1e-5 measured).
  const Scenario accel = load_scenario_with(IKB_SOURCE_DIR "/scenarios/kuka_lwr/wrist.yaml",
                                            {{"level", "acceleration"}, {"solver", "qp-exact"}});
  const RunResult r = run_kinematic(accel, *model, "qp-exact", {}, TraceMode::none);
  EXPECT_LT(r.summary.metric("max_rotation_error_rad"), 1e-4);
}

class EverySolverOnWrist : public ::testing::TestWithParam<std::string> {};

// Through the wrist alignment: no NaN and no divergence but a runaway (ran_away), the bounded ones within
// ξ± (no position or velocity limit crossed); the unbounded ones are whatever they do. The first
// half period only (out to the far end, through the first crossing), to keep the test short.
TEST_P(EverySolverOnWrist, NoNanBoundedSolversStayWithinTheirBounds) {
  const Scenario sc =
      load_scenario_with(IKB_SOURCE_DIR "/scenarios/" + GetParam() + "/wrist.yaml", {{"duration", "4"}});
  const auto model = shared_model(sc.model);
  for (const auto& name : sc.solvers) {
    SCOPED_TRACE(name);
    const RunResult r = run_kinematic(sc, *model, name);
    if (ran_away(r, name)) continue;
    ASSERT_EQ(r.summary.metric("completed_s"), sc.duration);
    for (const auto& row : r.trace)
      ASSERT_TRUE(row.q.allFinite() && row.dq.allFinite() && std::isfinite(row.err_rot)) << row.t;
    EXPECT_TRUE(std::isfinite(r.summary.metric("max_rotation_error_rad")));
    if (solver_entry(name).takes_bounds) {
      EXPECT_EQ(r.summary.metric("position_limit_violations"), 0);
      EXPECT_EQ(r.summary.metric("velocity_limit_violations"), 0);
      EXPECT_LE(r.summary.metric("peak_joint_speed_ratio"), 1 + 1e-9);
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Robots, EverySolverOnWrist, ::testing::Values("kuka_iiwa14", "ur5e"));

}  // namespace
}  // namespace ikb
