// Pose reaching (task: pose_reaching): the serial chain every position solver uses against
// MuJoCo and KDL, every position solver's answers checked by FK here, the driver, determinism,
// and bad queries. The rates of the protocol itself (10 000 queries, 5 ms) are measured by
// scripts/pose_reaching.sh, not here: these use a few hundred queries and a time limit no
// query reaches, so that they do not depend on the machine's speed.
#include <gtest/gtest.h>

#include <kdl/chainfksolverpos_recursive.hpp>

#include <cmath>
#include <filesystem>
#include <string>

#include "ikb/contract/alloc_counter.hpp"
#include "ikb/core/serial_chain.hpp"
#include "ikb/kdl/kdl_peers.hpp"
#include "ikb/runner/registry.hpp"
#include "ikb/runner/run.hpp"
#include "ikb/runner/scenario.hpp"
#include "ikb/sim/model_cache.hpp"
#include "ikb/sim/model_chain.hpp"
#include "ikb/sim/robot_data.hpp"
#include "ikb/solvers/bounded_lm.hpp"

namespace fs = std::filesystem;
using namespace ikb;

namespace {

// Every robot folder with a pose-reaching scenario.
std::vector<std::string> robots() {
  std::vector<std::string> out;
  for (const auto& d : fs::directory_iterator(fs::path(IKB_SOURCE_DIR) / "scenarios"))
    if (fs::exists(d.path() / "pose_reaching.yaml")) out.push_back(d.path().filename().string());
  std::sort(out.begin(), out.end());
  return out;
}

std::string scenario_of(const std::string& robot) {
  return (fs::path(IKB_SOURCE_DIR) / "scenarios" / robot / "pose_reaching.yaml").string();
}

// The robot's pose-reaching scenario with `samples` queries and a time limit no query reaches.
Scenario small(const std::string& robot, int samples, const std::string& solver) {
  return load_scenario_with(scenario_of(robot), {{"pose_reaching.samples", std::to_string(samples)},
                                                  {"pose_reaching.time_limit_s", "1000"},
                                                  {"pose_reaching.max_iterations", "2000"},
                                                  {"solver", solver}});
}

// A query on the model's chain: its limits, the mid-range seed, `iterations`, 100 s to go.
PoseQuery query_on(const SerialChain& chain, const RobotModel& model, int iterations) {
  PoseQuery q;
  q.chain = &chain;
  q.lower = model.limits().lower;
  q.upper = model.limits().upper;
  q.seed = mid_range(q.lower, q.upper);
  q.max_iterations = iterations;
  q.deadline = PoseClock::now() + std::chrono::seconds(100);
  return q;
}

}  // namespace

TEST(PoseReaching, EveryRobotHasItsScenario) { EXPECT_EQ(robots().size(), 4u); }

// The chain reproduces MuJoCo's flange frame (position and rotation) and its Jacobian.
TEST(PoseReaching, ModelChainMatchesMujoco) {
  for (const auto& robot : robots()) {
    const Scenario sc = small(robot, 1, "bounded-lm");
    const RobotModel& model = *shared_model(sc.model);
    const int site = model.site_id(sc.site);
    const SerialChain chain = sim::model_chain(model, site);
    ASSERT_EQ(chain.dof(), model.dof()) << robot;
    RobotData data(model);
    std::uint64_t rng = 7;
    JointVec q;
    PoseJacobian J;
    PositionJacobian Jp, Jr;
    for (int k = 0; k < 200; ++k) {
      random_posture(model.limits().lower, model.limits().upper, rng, q);
      data.set_positions(q);
      const Frame f = chain.jacobian(q, J);
      EXPECT_LE((f.p - data.site_position(site)).norm(), 1e-12) << robot;
      EXPECT_LE((f.R - data.site_rotation(site)).norm(), 1e-12) << robot;
      EXPECT_LE((chain.forward(q).p - f.p).norm(), 1e-15) << robot;
      data.site_jacobian(site, Jp, Jr);
      EXPECT_LE((J.topRows<3>() - Jp).norm(), 1e-12) << robot;
      EXPECT_LE((J.bottomRows<3>() - Jr).norm(), 1e-12) << robot;
      // finite differences of the pose error (central, h = 1e-6)
      for (int i = 0; i < chain.dof(); ++i) {
        JointVec a = q, b = q;
        a(i) += 1e-6;
        b(i) -= 1e-6;
        const Eigen::Matrix<double, 6, 1> d = (pose_error(chain.forward(b), chain.forward(a))) / 2e-6;
        EXPECT_LE((d - J.col(i)).norm(), 1e-7) << robot << " joint " << i + 1;
      }
    }
  }
}

// The KDL solvers are given the same targets: their chain's flange frame must be the model's.
TEST(PoseReaching, KdlChainFrameIsTheModelFrame) {
  for (const auto& robot : robots()) {
    const Scenario sc = small(robot, 1, "kdl-nr-jl");
    const RobotModel& model = *shared_model(sc.model);
    const SerialChain chain = sim::model_chain(model, model.site_id(sc.site));
    KdlParams p;
    p.urdf = sc.urdf;
    p.base = sc.params_for("kdl").text("base");
    p.tip = sc.params_for("kdl").text("tip");
    const KDL::Chain kdl = kdl_chain_from_urdf(p);
    KDL::ChainFkSolverPos_recursive fk(kdl);
    std::uint64_t rng = 3;
    JointVec q;
    for (int k = 0; k < 100; ++k) {
      random_posture(model.limits().lower, model.limits().upper, rng, q);
      KDL::JntArray a(kdl.getNrOfJoints());
      for (int i = 0; i < q.size(); ++i) a(static_cast<unsigned>(i)) = q(i);
      KDL::Frame F;
      ASSERT_GE(fk.JntToCart(a, F), 0);
      const Frame f = chain.forward(q);
      for (int r = 0; r < 3; ++r) {
        EXPECT_NEAR(F.p(r), f.p(r), 1e-9) << robot;
        for (int c = 0; c < 3; ++c) EXPECT_NEAR(F.M(r, c), f.R(r, c), 1e-9) << robot;
      }
    }
  }
}

// Every position solver, and two velocity solvers through the driver: each answer the runner
// counts as reached is checked again here against MuJoCo's FK (pose within the tolerance, joints
// within the limits); bounded-lm reaches all of them.
TEST(PoseReaching, EverySolvedQueryIsVerifiedByFk) {
  std::vector<std::string> solvers{"qp-exact", "dls"};
  for (const auto* e : position_solver_catalog()) solvers.push_back(e->name);
  for (const auto& robot : robots()) {
    for (const auto& solver : solvers) {
      const Scenario sc = small(robot, 100, solver);
      const RobotModel& model = *shared_model(sc.model);
      const int site = model.site_id(sc.site);
      const RunResult r = run(sc, model, solver);
      ASSERT_EQ(r.queries.size(), 100u);
      RobotData data(model);
      const SerialChain chain = sim::model_chain(model, site);
      int solved = 0;
      std::uint64_t rng = sc.pose_reaching.seed;  // the runner's query set, drawn again
      JointVec target_q;
      for (const QueryRow& row : r.queries) {
        random_posture(model.limits().lower, model.limits().upper, rng, target_q);
        if (!row.solved) continue;
        ++solved;
        ASSERT_TRUE(row.q.allFinite());
        EXPECT_TRUE((row.q.array() >= model.limits().lower.array()).all() &&
                    (row.q.array() <= model.limits().upper.array()).all()) << robot << " " << solver;
        data.set_positions(target_q);
        const Eigen::Vector3d pt = data.site_position(site);
        const Eigen::Matrix3d Rt = data.site_rotation(site);
        data.set_positions(row.q);
        const Frame reached{data.site_rotation(site), data.site_position(site)};
        const Eigen::Matrix<double, 6, 1> e = pose_error(reached, Frame{Rt, pt});
        EXPECT_LE(e.head<3>().cwiseAbs().maxCoeff(), 1e-5 + 1e-12) << robot << " " << solver << " " << row.index;
        EXPECT_LE(e.tail<3>().cwiseAbs().maxCoeff(), 1e-5 + 1e-12) << robot << " " << solver << " " << row.index;
      }
      EXPECT_EQ(solved, static_cast<int>(std::lround(r.summary.metric("solve_rate") * 100))) << robot << " " << solver;
      if (solver == "bounded-lm") {
        EXPECT_EQ(solved, 100) << robot;
      }
      if (solver == "kdl-nr-jl") {
        EXPECT_GT(solved, 20) << robot;  // it works at all (published: 16-68 %)
      }
      std::printf("%-14s %-12s solved %3d / 100\n", robot.c_str(), solver.c_str(), solved);
    }
  }
}

// With a time limit no query reaches, a run is a function of the scenario: the same θ twice.
TEST(PoseReaching, RunsAreDeterministic) {
  for (const char* solver : {"bounded-lm", "qp-exact", "kdl-nr-jl"}) {
    const Scenario sc = small("kuka_lwr", 60, solver);
    const RobotModel& model = *shared_model(sc.model);
    const RunResult a = run(sc, model, solver), b = run(sc, model, solver);
    ASSERT_EQ(a.queries.size(), b.queries.size());
    for (std::size_t i = 0; i < a.queries.size(); ++i) {
      EXPECT_EQ(a.queries[i].solved, b.queries[i].solved) << solver;
      EXPECT_EQ(a.queries[i].iterations, b.queries[i].iterations) << solver;
      EXPECT_TRUE(a.queries[i].q == b.queries[i].q) << solver << " query " << i;
    }
  }
}

// Bad queries: an unreachable target, a NaN target, a deadline already passed. No crash, no
// claim of success, a finite answer within the limits, and the solver stops.
TEST(PoseReaching, BadQueriesFailCleanly) {
  const Scenario sc = small("kuka_lwr", 1, "bounded-lm");
  const RobotModel& model = *shared_model(sc.model);
  const SerialChain chain = sim::model_chain(model, model.site_id(sc.site));
  BoundedLm lm{BoundedLmParams{}};
  PoseQuery q = query_on(chain, model, 2000);
  JointVec theta;
  q.target.p = Eigen::Vector3d(3, 0, 0);  // 3 m away: beyond the LWR's reach
  PoseOutcome o = lm.solve(q, theta);
  EXPECT_FALSE(o.converged);
  EXPECT_EQ(o.iterations, 2000);
  EXPECT_GT(o.restarts, 0);
  EXPECT_TRUE(theta.allFinite());
  EXPECT_TRUE((theta.array() >= q.lower.array()).all() && (theta.array() <= q.upper.array()).all());

  q.target.p = Eigen::Vector3d(NAN, 0, 0);
  o = lm.solve(q, theta);
  EXPECT_FALSE(o.converged);

  q.target = chain.forward(q.upper);  // reachable, but no time at all
  q.deadline = PoseClock::now();
  o = lm.solve(q, theta);
  EXPECT_FALSE(o.converged);
  EXPECT_EQ(o.iterations, 0);

  VelocityDriver driver(make_solver(sc, "dls"), VelocityDriverParams{});
  q.target.p = Eigen::Vector3d(3, 0, 0);
  q.deadline = PoseClock::now() + std::chrono::seconds(100);
  o = driver.solve(q, theta);
  EXPECT_FALSE(o.converged);
  EXPECT_TRUE(theta.allFinite());
}

// A position solver is refused outside pose reaching, and every position solver of the catalog
// can be built for every robot.
TEST(PoseReaching, PositionSolversOnlyInPoseReaching) {
  const std::string lwr = (fs::path(IKB_SOURCE_DIR) / "scenarios/kuka_lwr/figure8.yaml").string();
  try {
    load_scenario_with(lwr, {{"solver", "bounded-lm"}});
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("'bounded-lm' is a position solver"), std::string::npos) << e.what();
  }
  for (const auto& robot : robots())
    for (const auto* e : position_solver_catalog()) EXPECT_NE(make_position_solver(small(robot, 1, e->name), e->name), nullptr);
}

// No heap allocation inside a query of the driver around an allocation-free velocity solver,
// over 50 queries after one warm-up query (the position solvers' own check is the position
// contract's, tests/contract_test.cpp).
TEST(PoseReaching, DriverQueriesDoNotAllocate) {
  const Scenario sc = small("kuka_iiwa14", 1, "qp-exact");
  const RobotModel& model = *shared_model(sc.model);
  const SerialChain chain = sim::model_chain(model, model.site_id(sc.site));
  VelocityDriver driver(make_solver(sc, "qp-exact"), VelocityDriverParams{});
  PoseQuery q = query_on(chain, model, 500);
  std::uint64_t rng = 11;
  JointVec posture, theta = q.seed;
  std::size_t allocations = 0;
  for (int k = 0; k < 51; ++k) {
    random_posture(q.lower, q.upper, rng, posture);
    q.target = chain.forward(posture);
    contract::alloc_counter_start();
    driver.solve(q, theta);
    if (k > 0) allocations += contract::alloc_counter_stop();  // k = 0: the warm-up
  }
  EXPECT_EQ(allocations, 0u);
}
