// ikb_cost — the workload of the deterministic cost gate (issue 5, scripts/cost_gate.py).
//
//   ikb_cost [--steps N] [--reps R] [--scenario FILE] CASE     CASE = SOLVER | full:SOLVER | qp-set:SET
//   ikb_cost --info
//
// Loads the scenario (default scenarios/figure8.yaml), records N (default 2000) consecutive
// figure-eight control steps with dls (bench/micro/problem_recorder.hpp), then — and only then —
// starts callgrind's instrumentation and replays the sequence R times (default 1):
//   SOLVER       solver.solve() alone on each recorded Problem (as BM_SolverStep)
//   full:SOLVER  the runner's StepBuilder (kinematics, Jacobian, ṙ of eq. 30, ξ± of eq. 10) +
//                solve (as BM_FullControlStep)
//   qp-set:SET   qp-exact's solve() on each problem of the QP set SET of bench/micro/qp_sets.hpp
//                (N problems, built as for BM_QpSet; --scenario is not used), one replay in order
//                after reset(), each solve between CALLGRIND_ZERO_STATS and CALLGRIND_DUMP_STATS_AT:
//                one dump per problem, its instructions alone (run with --combine-dumps=yes to
//                get them as the parts of one file; scripts/cost_gate.py reads their tail)
// The solver is reset() once before the first replay and carries its state over the wraps.
// Before the measured region one step of a separate solver instance is run (lazy symbol binding,
// first-touch work), so the count is the steps alone. Run it under
//   valgrind --tool=callgrind --instr-atstart=no ikb_cost CASE
// Without valgrind the client requests do nothing. Prints one JSON line on stdout:
//   {"case", "steps" (= N·R), "non_ok", "checksum"} — checksum Σ|θ̇| shows the work was done.
// --info prints the compiler version, build type and flags the counts depend on.
#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <iostream>
#include <string>
#include <vector>

#if defined(IKB_HAVE_CALLGRIND)
#include <valgrind/callgrind.h>
#else
#define CALLGRIND_START_INSTRUMENTATION
#define CALLGRIND_STOP_INSTRUMENTATION
#define CALLGRIND_ZERO_STATS
#define CALLGRIND_DUMP_STATS_AT(what)
#endif

#include "ikb/sim/model_cache.hpp"
#include "ikb/runner/registry.hpp"
#include "ikb/runner/scenario.hpp"
#include "ikb/sim/robot_data.hpp"
#include "problem_recorder.hpp"
#include "qp_sets.hpp"

#ifndef IKB_SOURCE_DIR
#error "IKB_SOURCE_DIR must be defined by the build"
#endif
#ifndef IKB_BUILD_TYPE
#define IKB_BUILD_TYPE "unknown"
#endif
#ifndef IKB_CXX_FLAGS
#define IKB_CXX_FLAGS ""
#endif

namespace {

int usage() {
  std::cerr << "usage: ikb_cost [--steps N] [--reps R] [--scenario FILE] SOLVER|full:SOLVER|qp-set:SET\n"
               "       ikb_cost --info\n";
  return 2;
}

// qp-set:SET: one callgrind dump per problem (see the top of the file).
int qp_set_case(const std::string& which, const std::string& set_name, int steps) {
  using namespace ikb;
  const std::vector<micro::QpSet> sets = micro::build_qp_sets(IKB_SOURCE_DIR, steps, {set_name});
  if (sets.empty()) {
    std::cerr << "ikb_cost: no QP set " << set_name << " (bench/micro/qp_sets.hpp)\n";
    return 2;
  }
  const std::vector<Problem>& ps = sets.front().problems;
  JointVec qdot = JointVec::Zero(ps.front().dof());
  QpExact warm;  // binds symbols, touches memory; not measured
  warm.solve(ps.front(), qdot);
  QpExact solver;
  long long non_ok = 0;
  double checksum = 0;
  CALLGRIND_START_INSTRUMENTATION;
  for (const Problem& p : ps) {
    CALLGRIND_ZERO_STATS;
    const StepResult r = solver.solve(p, qdot);
    CALLGRIND_DUMP_STATS_AT("ikb_cost problem");
    non_ok += r.status != Status::ok;
    checksum += qdot.cwiseAbs().sum();
  }
  CALLGRIND_STOP_INSTRUMENTATION;
  const nlohmann::ordered_json j{{"case", which}, {"steps", static_cast<long long>(ps.size())}, {"non_ok", non_ok},
                                 {"checksum", checksum}};
  std::printf("%s\n", j.dump().c_str());
  return std::isfinite(checksum) ? 0 : 1;
}

}  // namespace

int main(int argc, char** argv) {
  int steps = 2000, reps = 1;
  std::string scenario_path = IKB_SOURCE_DIR "/scenarios/figure8.yaml", which;
  for (int a = 1; a < argc; ++a) {
    const std::string arg = argv[a];
    if (arg == "--info") {
#if defined(__clang__)
      const char* compiler = "clang";
#elif defined(__GNUC__)
      const char* compiler = "gcc";
#else
      const char* compiler = "unknown";
#endif
#if defined(IKB_HAVE_CALLGRIND)
      const bool callgrind = true;
#else
      const bool callgrind = false;
#endif
      const nlohmann::ordered_json j{{"compiler", std::string(compiler) + " " + __VERSION__},
                                     {"build_type", IKB_BUILD_TYPE}, {"flags", IKB_CXX_FLAGS}, {"callgrind", callgrind}};
      std::printf("%s\n", j.dump().c_str());
      return 0;
    } else if ((arg == "--steps" || arg == "--reps" || arg == "--scenario") && a + 1 < argc) {
      const std::string v = argv[++a];
      if (arg == "--scenario") {
        scenario_path = v;
      } else {
        char* end = nullptr;
        const long n = std::strtol(v.c_str(), &end, 10);
        if (*end != '\0' || n < 1 || n > 10000000) return usage();
        (arg == "--steps" ? steps : reps) = static_cast<int>(n);
      }
    } else if (!arg.empty() && arg[0] != '-' && which.empty()) {
      which = arg;
    } else {
      return usage();
    }
  }
  if (which.empty()) return usage();
  if (which.rfind("qp-set:", 0) == 0) {
    try {
      return qp_set_case(which, which.substr(7), steps);
    } catch (const std::exception& e) {
      std::cerr << "ikb_cost: " << e.what() << "\n";
      return 2;
    }
  }
  const bool full = which.rfind("full:", 0) == 0;
  const std::string name = full ? which.substr(5) : which;

  try {
    using namespace ikb;
    const Scenario sc = load_scenario(scenario_path);
    const RobotModel& model = *shared_model(sc.model);  // compiled once, by the loader
    model.site_id(sc.site);  // unknown site: fail before recording
    const auto rec = micro::record_figure_eight(sc, model, steps);

    auto solver = make_solver(sc, name);
    micro::FullStep full_step(sc, model);  // the runner's StepBuilder, then the solve
    JointVec qdot = JointVec::Zero(model.dof());
    long long non_ok = 0;
    double checksum = 0;

    {  // warm-up on a separate instance: binds symbols, touches memory; not measured
      auto warm = make_solver(sc, name);
      warm->reset();
      if (full) full_step(*warm, rec[0], qdot);
      else warm->solve(rec[0].problem, qdot);
    }
    solver->reset();
    qdot.setZero();

    CALLGRIND_START_INSTRUMENTATION;
    for (int rep = 0; rep < reps; ++rep) {
      for (const auto& r : rec) {
        const StepResult res = full ? full_step(*solver, r, qdot) : solver->solve(r.problem, qdot);
        non_ok += res.status != Status::ok;
        checksum += qdot.cwiseAbs().sum();
      }
    }
    CALLGRIND_STOP_INSTRUMENTATION;

    const nlohmann::ordered_json j{{"case", which}, {"steps", static_cast<long long>(steps) * reps}, {"non_ok", non_ok},
                                   {"checksum", checksum}};
    std::printf("%s\n", j.dump().c_str());
    return std::isfinite(checksum) ? 0 : 1;
  } catch (const std::exception& e) {
    std::cerr << "ikb_cost: " << e.what() << "\n";
    return 2;
  }
}
