#pragma once
// `ikbench check-solver NAME`: the contract suite (bench/contract) on one solver, as a table;
// each part in a worker process; exit 0 when every check passes, 1 when one fails (2: bad input).
#include <string>

#include "case_limits.hpp"

namespace ikb::cli {

struct CheckSolverOptions {
  std::string solver;
  std::string scenario;  // optional: the solver's parameters and the arm from this scenario
  CaseLimits limits;     // of each part's worker (--case-timeout, --step-timeout)
};

int check_solver_command(const CheckSolverOptions& o);

}  // namespace ikb::cli
