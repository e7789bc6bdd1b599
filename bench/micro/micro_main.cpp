// ikb_micro — Google Benchmark microbenchmarks (docs/design.md, "Benchmarks"): the model and the
// paper's scenario are loaded once, a fixed sequence of kSteps consecutive figure-eight control
// steps is recorded with dls (problem_recorder.hpp), and then
//   BM_SolverStep/<name>      solver.solve() alone, every solver of ikb::solver_catalog(), over
//                             the recorded sequence (cyclic; reset() before); counters:
//                             iterations (mean per step), non_ok (share of steps not Status::ok)
//   BM_Kinematics             RobotData::set_positions + site_jacobian (3 × n); /mujoco: with
//                             MuJoCo's full mj_kinematics (before issue 14)
//   BM_KineticEnergy          set_positions + RobotData::kinetic_energy; /mujoco: mj_kinematics
//                             and M(θ) from mj_crb (before issues 14 and 11)
//   BM_FullControlStep/<name> the runner's StepBuilder (kinematics, Jacobian, ṙ of eq. 30, ξ± of
//                             eq. 10) + solve: one iteration of the control loop without the trace
//                             row and the metrics (problem_recorder.hpp, FullStep); /mujoco: with
//                             mj_kinematics
//   BM_KdlWdlsCartToJnt       KDL::ChainIkSolverVel_wdls::CartToJnt called directly, m = 3 task
//                             weights, same postures: the cost of KDL itself, without our wrapper
//   BM_PdnnEulerIteration     one Euler step of qp-pdnn's network (iterations = 1) on a fixed problem
//   BM_PdnnEulerIterationInLoop  the same step inside a solve() of 100 steps (counter s_per_iteration)
// Times are per control step. `--benchmark_format=json --benchmark_out=FILE` write JSON.
#include <benchmark/benchmark.h>

#include <iostream>
#include <memory>
#include <string>

#include <kdl/chainiksolvervel_wdls.hpp>

#include "ikb/kdl/kdl_peers.hpp"
#include "ikb/runner/registry.hpp"
#include "ikb/runner/scenario.hpp"
#include "ikb/sim/robot_data.hpp"
#include "ikb/solvers/qp_pdnn.hpp"
#include "problem_recorder.hpp"
#include "qp_sets.hpp"

#ifndef IKB_SOURCE_DIR
#error "IKB_SOURCE_DIR must be defined by the build"
#endif

namespace ikb::micro {
namespace {

constexpr int kSteps = 2000;  // N consecutive control steps (2 s at Δt = 1 ms) from t = 0
const std::string kScenarioPath = IKB_SOURCE_DIR "/scenarios/figure8.yaml";

struct Fixture {
  Scenario scenario = load_scenario(kScenarioPath);
  RobotModel model{scenario.model};
  int site = model.site_id(scenario.site);
  std::vector<RecordedStep> steps = record_figure_eight(scenario, model, kSteps);
};

// Loaded once, on first use (after main has parsed the flags).
Fixture& fixture() {
  static Fixture f;
  return f;
}

void BM_SolverStep(benchmark::State& state, const std::string& name) {
  Fixture& f = fixture();
  auto solver = make_solver(f.scenario, name);
  solver->reset();
  JointVec qdot = JointVec::Zero(f.model.dof());
  std::size_t i = 0;
  long long iterations = 0, non_ok = 0;
  for (auto _ : state) {
    const StepResult r = solver->solve(f.steps[i].problem, qdot);
    benchmark::DoNotOptimize(qdot.data());
    benchmark::ClobberMemory();
    iterations += r.iterations;
    non_ok += r.status != Status::ok;
    if (++i == f.steps.size()) i = 0;  // cyclic; the solver's state carries over the wrap
  }
  state.counters["iterations"] = benchmark::Counter(static_cast<double>(iterations), benchmark::Counter::kAvgIterations);
  state.counters["non_ok"] = benchmark::Counter(static_cast<double>(non_ok), benchmark::Counter::kAvgIterations);
}

void BM_Kinematics(benchmark::State& state, bool mujoco) {
  Fixture& f = fixture();
  RobotData data(f.model);
  data.use_mujoco_kinematics(mujoco);
  PositionJacobian J;
  std::size_t i = 0;
  for (auto _ : state) {
    data.set_positions(f.steps[i].problem.theta);
    data.site_jacobian(f.site, J);
    benchmark::DoNotOptimize(J.data());
    benchmark::ClobberMemory();
    if (++i == f.steps.size()) i = 0;
  }
}
BENCHMARK_CAPTURE(BM_Kinematics, , false);
BENCHMARK_CAPTURE(BM_Kinematics, mujoco, true);  // mj_kinematics, as before issue 14

// set_positions at a recorded θ, then ½θ̇ᵀM(θ)θ̇: the chain frames and the energy from body
// velocities, or (/mujoco, as before issues 14 and 11) mj_kinematics, then mj_comPos + mj_crb +
// mj_fullM and the quadratic form. Minus BM_Kinematics: the energy's own cost.
void BM_KineticEnergy(benchmark::State& state, bool mujoco) {
  Fixture& f = fixture();
  RobotData data(f.model);
  data.use_mujoco_kinematics(mujoco);
  const JointVec qdot = JointVec::Constant(f.model.dof(), 0.3);
  std::size_t i = 0;
  for (auto _ : state) {
    data.set_positions(f.steps[i].problem.theta);
    benchmark::DoNotOptimize(data.kinetic_energy(qdot));
    if (++i == f.steps.size()) i = 0;
  }
}
BENCHMARK_CAPTURE(BM_KineticEnergy, , false);
BENCHMARK_CAPTURE(BM_KineticEnergy, mujoco, true);

void BM_FullControlStep(benchmark::State& state, const std::string& name, bool mujoco) {
  Fixture& f = fixture();
  auto solver = make_solver(f.scenario, name);
  solver->reset();
  FullStep full(f.scenario, f.model, mujoco);  // the runner's StepBuilder, then the solve
  JointVec qdot = JointVec::Zero(f.model.dof());
  std::size_t i = 0;
  long long non_ok = 0;
  for (auto _ : state) {
    const StepResult res = full(*solver, f.steps[i], qdot);
    benchmark::DoNotOptimize(qdot.data());
    benchmark::ClobberMemory();
    non_ok += res.status != Status::ok;
    if (++i == f.steps.size()) i = 0;
  }
  state.counters["non_ok"] = benchmark::Counter(static_cast<double>(non_ok), benchmark::Counter::kAvgIterations);
}

void BM_KdlWdlsCartToJnt(benchmark::State& state) {
  Fixture& f = fixture();
  const ParamSet& ps = f.scenario.solver_params.at("kdl");
  KdlParams kp;
  kp.urdf = f.scenario.urdf;
  kp.base = ps.text("base");
  kp.tip = ps.text("tip");
  kp.lambda = ps.number("lambda");
  const KDL::Chain chain = kdl_chain_from_urdf(kp);
  KDL::ChainIkSolverVel_wdls ik(chain);
  ik.setLambda(kp.lambda);
  Eigen::MatrixXd ts = Eigen::MatrixXd::Zero(6, 6);
  ts.diagonal().head<3>().setOnes();  // m = 3: track the position only
  ik.setWeightTS(ts);
  const unsigned n = chain.getNrOfJoints();
  KDL::JntArray q(n), qdot(n);
  KDL::Twist twist = KDL::Twist::Zero();
  std::size_t i = 0;
  for (auto _ : state) {
    const Problem& p = f.steps[i].problem;
    for (unsigned j = 0; j < n; ++j) q(j) = p.theta(static_cast<int>(j));
    twist.vel = KDL::Vector(p.rdot(0), p.rdot(1), p.rdot(2));
    benchmark::DoNotOptimize(ik.CartToJnt(q, twist, qdot));
    benchmark::ClobberMemory();
    if (++i == f.steps.size()) i = 0;
  }
}
BENCHMARK(BM_KdlWdlsCartToJnt);

void BM_PdnnEulerIteration(benchmark::State& state) {
  Fixture& f = fixture();
  PdnnParams params;
  params.gamma = f.scenario.solver_params.at("qp-pdnn").number("gamma");
  params.iterations = 1;
  params.integrator = Integrator::euler;
  QpPdnn pdnn(params);
  const Problem& p = f.steps[f.steps.size() / 2].problem;  // a fixed problem, mid-sequence
  JointVec qdot;
  for (auto _ : state) {
    pdnn.solve(p, qdot);
    benchmark::DoNotOptimize(qdot.data());
    benchmark::ClobberMemory();
  }
}
BENCHMARK(BM_PdnnEulerIteration);

// The same Euler iteration without the per-call work (copies in, projection out): one solve()
// of `iterations` = 100 network steps; the counter s_per_iteration divides by 100.
void BM_PdnnEulerIterationInLoop(benchmark::State& state) {
  Fixture& f = fixture();
  PdnnParams params;
  params.gamma = f.scenario.solver_params.at("qp-pdnn").number("gamma");
  params.iterations = 100;
  params.integrator = Integrator::euler;
  QpPdnn pdnn(params);
  const Problem& p = f.steps[f.steps.size() / 2].problem;
  JointVec qdot;
  for (auto _ : state) {
    pdnn.solve(p, qdot);
    benchmark::DoNotOptimize(qdot.data());
    benchmark::ClobberMemory();
  }
  // seconds per network step (printed with an SI prefix, e.g. "50n")
  state.counters["s_per_iteration"] = benchmark::Counter(
      100.0, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_PdnnEulerIterationInLoop);

}  // namespace
}  // namespace ikb::micro

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  try {
    for (const auto* info : ikb::solver_catalog()) {
      const std::string name(info->name);
      benchmark::RegisterBenchmark(("BM_SolverStep/" + name).c_str(), ikb::micro::BM_SolverStep, name);
      benchmark::RegisterBenchmark(("BM_FullControlStep/" + name).c_str(), ikb::micro::BM_FullControlStep, name, false);
      if (name == "qp-pdnn" || name == "qp-exact")  // issue 14: with mj_kinematics, as before
        benchmark::RegisterBenchmark(("BM_FullControlStep/" + name + "/mujoco-kinematics").c_str(),
                                     ikb::micro::BM_FullControlStep, name, true);
    }
    ikb::micro::register_qp_set_benchmarks(IKB_SOURCE_DIR);  // issue 14: qp_bench.cpp
    ikb::micro::fixture();  // load and record before any timing; fail early on bad input
  } catch (const std::exception& e) {
    std::cerr << "ikb_micro: " << e.what() << "\n";
    return 1;
  }
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
