// One contract, every solver in the catalog (new solvers join automatically): on problems made
// from the robot's own kinematics, Jθ̇ ≈ ṙ when feasible and far from singularities, bounded
// solvers never leave ξ±, no NaN or unbounded θ̇ at the stretched-out singular posture,
// bit-identical steps after reset(), no heap allocation in a step, the QP solvers at qp-exact's
// minimiser. The checks live in bench/contract (ikb::contract), shared with `ikbench check-solver`.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <random>

#include "ikb/contract/alloc_counter.hpp"
#include "ikb/contract/contract.hpp"
#include "ikb/contract/position_contract.hpp"
#include "ikb/runner/registry.hpp"
#include "ikb/runner/run.hpp"
#include "test_solvers.hpp"

namespace ikb {
namespace {

bool in_house(std::string_view name) { return name.substr(0, 4) != "kdl-"; }

// Every check of ikb::contract (bench/contract) on the solver with its declared defaults: the
// same code `ikbench check-solver` runs.
class SolverContract : public ::testing::TestWithParam<std::string> {
 protected:
  static contract::RobotProblems& robot() {
    static contract::RobotProblems r(IKB_MODELS_DIR "/kuka_lwr/scene.xml");
    return r;
  }
  contract::Subject subject() const {
    return contract::default_subject(solver_entry(GetParam()), SolverContext{kLwrDof, test::kLwrUrdf});
  }
  static void expect_pass(const contract::Check& c) {
    EXPECT_NE(c.outcome, contract::Outcome::fail) << c.name << ": " << c.figure << ", allowed " << c.threshold;
  }
};

// The contract's problems are the same on every compiler: draw() takes the posture, then v, then
// w, as written (when they were arguments of one call GCC drew v first and clang the posture, and
// clang's problems held one on which qp-pdnn needed 2·10⁶ calls to settle).
TEST(ContractProblems, AreDrawnInTheOrderWritten) {
  contract::RobotProblems robot(IKB_MODELS_DIR "/kuka_lwr/scene.xml");
  std::mt19937_64 a(600), b(600);
  for (int i = 0; i < 6; ++i) {
    const bool regular = i % 3 == 0, pose = i % 2 == 1;
    const Problem p = robot.draw(a, regular, 0.3, pose, 0.05);
    const JointVec q = regular ? robot.regular_posture(b) : robot.any_posture(b);
    const Eigen::Vector3d v = 0.3 * contract::gaussian3(b);
    const Eigen::Vector3d w = pose ? Eigen::Vector3d(0.05 * contract::gaussian3(b)) : Eigen::Vector3d::Zero();
    EXPECT_EQ(p.theta, q) << "draw " << i;
    EXPECT_EQ(Eigen::Vector3d(p.rdot.head<3>()), v) << "draw " << i;
    if (pose) {
      EXPECT_EQ(Eigen::Vector3d(p.rdot.tail<3>()), w) << "draw " << i;
    }
  }
}

TEST_P(SolverContract, MeetsTheTaskWhenFeasibleAndRegular) { expect_pass(contract::task_position(subject(), robot())); }
TEST_P(SolverContract, MeetsThePoseTaskWhenFeasibleAndRegular) { expect_pass(contract::task_pose(subject(), robot())); }

TEST_P(SolverContract, BoundedSolversNeverLeaveTheBounds) {
  const auto c = contract::bounds(subject(), robot());
  if (c.outcome == contract::Outcome::skip) GTEST_SKIP() << c.threshold;
  expect_pass(c);
}

TEST_P(SolverContract, NoNaNNorUnboundedVelocityAtTheStretchedSingularPosture) {
  expect_pass(contract::singular(subject(), robot()));
}

TEST_P(SolverContract, IsDeterministicAndHonoursReset) { expect_pass(contract::determinism(subject(), robot())); }

TEST_P(SolverContract, QpSolversMeetTheKktConditionsOfQpExact) {
  const auto c = contract::kkt(subject(), robot());
  if (c.outcome == contract::Outcome::skip) GTEST_SKIP() << c.threshold;
  expect_pass(c);
}

TEST_P(SolverContract, AStepAllocatesNothingOnTheHeap) {
  const auto c = contract::allocations(subject(), robot());
  if (in_house(GetParam())) {
    expect_pass(c);
  } else {  // KDL allocates in its solvers: reported (check-solver fails it too), not hidden
    std::printf("%s: %s (KDL peer, reported)\n", GetParam().c_str(), c.figure.c_str());
  }
}

TEST(AllocCounter, SeesOperatorNewAndEigenAllocations) {
  contract::alloc_counter_start();
  auto* v = new std::vector<int>(100);
  Eigen::MatrixXd big = Eigen::MatrixXd::Random(50, 50);
  const std::size_t seen = contract::alloc_counter_stop();
  delete v;
  EXPECT_GE(seen, 3u) << big.sum();
}

TEST(ControlLoop, AllocatesNothingPerStep) {
  // Allocation count of a whole run does not grow with its length: everything the loop needs
  // is allocated before it starts.
  Scenario sc = load_scenario(IKB_SOURCE_DIR "/scenarios/figure8.yaml");
  const RobotModel model(sc.model);
  for (const auto& info : solver_catalog()) {
    const std::string name(info->name);
    auto allocations = [&](double duration) {
      sc.duration = duration;
      contract::alloc_counter_start();
      RunResult r = run_kinematic(sc, model, name);
      return contract::alloc_counter_stop();
    };
    allocations(0.1);  // first use of lazily initialised library state
    const std::size_t short_run = allocations(0.2), long_run = allocations(1.0);
    if (in_house(name)) {
      EXPECT_EQ(short_run, long_run) << name;
    } else {
      std::printf("%s: %.2f heap allocations per control step (KDL peer, reported)\n", name.c_str(),
                  static_cast<double>(long_run - short_run) / 800.0);
    }
  }
}

std::vector<std::string> all_solvers() {
  std::vector<std::string> names;
  for (const auto* s : solver_catalog()) names.emplace_back(s->name);
  return names;
}

INSTANTIATE_TEST_SUITE_P(EverySolver, SolverContract, ::testing::ValuesIn(all_solvers()),
                         [](const auto& param_info) {
                           std::string n = param_info.param;
                           std::replace(n.begin(), n.end(), '-', '_');
                           return n;
                         });

// The position contract (pose reaching) on every entry of the position catalog: the in-house
// solvers pass every check; KDL's LMA has no joint limits (its answers may leave them, and its
// claim is then not a reach) and allocates inside KDL: reported, not hidden (check-solver fails it).
std::vector<std::string> all_position_solvers() {
  std::vector<std::string> names;
  for (const auto* s : position_solver_catalog()) names.emplace_back(s->name);
  return names;
}

class PositionContract : public ::testing::TestWithParam<std::string> {};

TEST_P(PositionContract, PassesEveryCheck) {
  const PositionSolverEntry& entry = *find_position_solver(GetParam());
  const RobotModel model(IKB_MODELS_DIR "/kuka_lwr/scene.xml");
  const auto checks = contract::run_position_contract(
      contract::default_subject(entry, SolverContext{kLwrDof, test::kLwrUrdf}), model, "ee");
  ASSERT_EQ(checks.size(), 7u);
  for (const auto& c : checks) {
    const bool lma_known = GetParam() == "kdl-lma" && (c.name == "answers" || c.name == "claims" || c.name == "heap allocations");
    if (lma_known)
      std::printf("%s: %s: %s (KDL's LMA, reported)\n", GetParam().c_str(), c.name.c_str(), c.figure.c_str());
    else
      EXPECT_NE(c.outcome, contract::Outcome::fail) << GetParam() << ": " << c.name << ": " << c.figure;
  }
}

INSTANTIATE_TEST_SUITE_P(EveryPositionSolver, PositionContract, ::testing::ValuesIn(all_position_solvers()),
                         [](const auto& param_info) {
                           std::string n = param_info.param;
                           std::replace(n.begin(), n.end(), '-', '_');
                           return n;
                         });

}  // namespace
}  // namespace ikb
