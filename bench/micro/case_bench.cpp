// BM_KinematicCase/<solver>/<path>: one whole sweep case, the paper's 60 s kinematic
// figure-eight (scenarios/figure8.yaml: 2 s approach + 60 s at Δt = 1 ms) with trace: none, as a
// sweep worker runs it (run_kinematic, the model compiled once). Time per case; the counter
// cases_per_cpu_s = 1 / (cpu_time in s). /chain is the default loop; /mujoco computes its kinematics
// with mj_kinematics and ½θ̇ᵀM(θ)θ̇ from mj_crb every step, as before issues 14 and 11 (same
// metrics to rounding): the before/after of issue 11's throughput in one run.
#include <benchmark/benchmark.h>

#include <string>

#include "ikb/runner/run.hpp"
#include "ikb/runner/scenario.hpp"

namespace ikb::micro {
namespace {

void BM_KinematicCase(benchmark::State& state, const std::string& solver, Kinematics kinematics) {
  static const Scenario scenario = load_scenario(IKB_SOURCE_DIR "/scenarios/figure8.yaml");
  static const RobotModel model{scenario.model};
  double ke = 0;
  for (auto _ : state) {
    const RunResult r = run_kinematic(scenario, model, solver, {}, TraceMode::none, kinematics);
    ke = r.summary.metric("mean_kinetic_energy_true");
    benchmark::DoNotOptimize(ke);
  }
  state.counters["mean_ke_true_J"] = ke;  // the same to rounding on both paths
  state.counters["cases_per_cpu_s"] = benchmark::Counter(1, benchmark::Counter::kIsIterationInvariantRate);
}

BENCHMARK_CAPTURE(BM_KinematicCase, qp-pdnn/chain, "qp-pdnn", Kinematics::chain)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_KinematicCase, qp-pdnn/mujoco, "qp-pdnn", Kinematics::mujoco)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_KinematicCase, dls/chain, "dls", Kinematics::chain)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_KinematicCase, dls/mujoco, "dls", Kinematics::mujoco)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace ikb::micro
