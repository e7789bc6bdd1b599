// Singular paths (issue 9): the arm's reach (sim/arm_reach.hpp), the scenarios/<robot>/reach.yaml
// and elbow.yaml lines built on it, and every solver driven 5 cm beyond the reach and back.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <random>

#include "ikb/runner/registry.hpp"
#include "ikb/runner/run.hpp"
#include "ikb/runner/scenario.hpp"
#include "ikb/sim/model_cache.hpp"
#include "ikb/sim/robot_data.hpp"

namespace ikb {
namespace {

const std::vector<std::string> kRobots{"kuka_lwr", "kuka_iiwa14", "franka_panda", "ur5e"};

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
      farthest = std::max(farthest, (data.site_position(ee) - reach.shoulder).norm());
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
    EXPECT_LT(from.norm(), reach.radius - 0.1);
    EXPECT_NEAR(to.norm() - reach.radius, 0.05, 1e-3);
    EXPECT_LT(from.normalized().cross(to.normalized()).norm(), 1e-3);  // radial
    EXPECT_EQ(sc.solvers.size(), solver_catalog().size());
  }
}

// elbow.yaml: the same ray, to just inside the reach: reachable throughout, through the
// stretched elbow; every solver without NaN, the bounded ones within their limits.
TEST(ElbowScenario, StaysJustInsideTheReachAndEverySolverRuns) {
  for (const auto& robot : kRobots) {
    SCOPED_TRACE(robot);
    const Scenario sc = load_scenario(IKB_SOURCE_DIR "/scenarios/" + robot + "/elbow.yaml");
    const auto model = shared_model(sc.model);
    const ArmReach& reach = model->reach();
    const double inside = reach.radius - (vec3(sc.trajectory_params, "to") - reach.shoulder).norm();
    EXPECT_GT(inside, 0);
    EXPECT_LT(inside, 2e-4);
    if (robot != "kuka_lwr" && robot != "ur5e") continue;
    for (const auto& name : sc.solvers) {
      SCOPED_TRACE(name);
      const RunResult r = run_kinematic(sc, *model, name);
      EXPECT_NE(r.summary.status, "diverged") << r.summary.diverged_reason;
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

// No NaN and no divergence for any solver; the bounded ones stay within ξ± (no position or
// velocity limit crossed); the target leaves the reach by 5 cm, and no solver can be closer to
// it than that: Δr outside the reach ≥ how far beyond the reach r_d is, row by row.
TEST_P(EverySolverOnReach, NoNanBoundsHeldErrorAtLeastTheOvershoot) {
  const Scenario sc = reach_scenario(GetParam());
  const auto model = shared_model(sc.model);
  const ArmReach& reach = model->reach();
  for (const auto& name : sc.solvers) {
    SCOPED_TRACE(name);
    const RunResult r = run_kinematic(sc, *model, name);
    EXPECT_NE(r.summary.status, "diverged") << r.summary.diverged_reason;
    ASSERT_EQ(r.summary.metric("completed_s"), sc.duration);
    double beyond_sum = 0, error_sum = 0;
    long long outside = 0;
    for (const auto& row : r.trace) {
      ASSERT_TRUE(row.q.allFinite() && row.dq.allFinite()) << row.t;
      const double beyond = (row.xd - reach.shoulder).norm() - reach.radius;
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

}  // namespace
}  // namespace ikb
