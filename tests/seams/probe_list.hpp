#pragma once
// The registration lines of the seam test's throw-away entries, as a new built-in's would be
// added to solvers/src/solver_list.hpp and bench/trajectories/src/catalog.cpp.
#define IKB_EXTRA_SOLVERS(X) X(probe_descent_entry)
#define IKB_EXTRA_TRAJECTORY_TYPES(X) X(probe_bob)
