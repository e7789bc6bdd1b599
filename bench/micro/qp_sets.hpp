#pragma once
// Issue 14's microbenchmark sets for qp-exact: Problems recorded from the suite's own scenarios
// (problem_recorder.hpp, 2000 consecutive figure-eight steps from t = 0), in ten sets
//   paper, mass, pose                 figure8.yaml, figure8_mass.yaml (H = M(θ)), figure8_pose.yaml
//   paper-tight, mass-tight, pose-tight   the same with ξ± of eq. 10 scaled by one factor c, found
//                                     by bisection so that 40 % of the steps have an active bound
//                                     at the solution (pose: joint 1 only; scaling
//                                     every joint makes most pose steps infeasible)
//   paper-shuffled, mass-shuffled, pose-shuffled   the tight sets in a seeded random order, so
//                                     the warm start is unrelated to the problem
//   infeasible                        paper steps with ξ± scaled until ṙ cannot be met inside
//                                     them (every problem of the set is infeasible)
// Deterministic: the recording, the bisection and the shuffle (seed kShuffleSeed) give the same
// sets on every run. The bisection counts active bounds at qp-exact's solutions: the QP is strictly
// convex, its solution unique, so the share is the problems', not this revision's solver's.
#include <memory>
#include <string>
#include <vector>

#include "ikb/solvers/qp_exact.hpp"
#include "ikb/solvers/solver.hpp"

namespace ikb::micro {

struct QpSet {
  std::string name;
  std::vector<Problem> problems;
  double scale = 1.0;  // factor applied to ξ± (1 for the plain sets)
};

// The ten sets above, or those named in `only` (the scenarios the others need are not recorded);
// `steps` problems each. Shared by BM_QpSet (qp_bench.cpp) and ikb_cost's qp-set cases.
std::vector<QpSet> build_qp_sets(const std::string& source_dir, int steps = 2000,
                                 const std::vector<std::string>& only = {});

// BM_QpSet/<set> (qp_bench.cpp).
void register_qp_set_benchmarks(const std::string& source_dir);

}  // namespace ikb::micro
