#pragma once
// The in-house solvers, one line each: X(function returning the solver's SolverEntry), defined
// beside the solver. Adding a solver = its files + one line here. IKB_EXTRA_LIST names a header
// that adds lines (the seam test's throw-away solver, tests/seams/).
#ifdef IKB_EXTRA_LIST
#include IKB_EXTRA_LIST
#endif
#ifndef IKB_EXTRA_SOLVERS
#define IKB_EXTRA_SOLVERS(X)
#endif
#define IKB_BUILTIN_SOLVERS(X) \
  X(qp_pdnn_entry)             \
  X(qp_exact_entry)            \
  X(dls_entry)                 \
  X(pinv_entry)                \
  X(transpose_entry)           \
  X(rtk_entry)                 \
  X(nullspace_ke_entry)        \
  IKB_EXTRA_SOLVERS(X)
