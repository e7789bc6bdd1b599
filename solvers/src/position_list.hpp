#pragma once
// The in-house position solvers (pose reaching), one line each: X(function returning the
// solver's PositionSolverEntry), defined beside the solver.
#define IKB_BUILTIN_POSITION_SOLVERS(X) \
  X(bounded_lm_entry)
