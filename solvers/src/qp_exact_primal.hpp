#pragma once
// qp-exact's primal fallback (qp_exact.hpp): phase 1, bounded least squares min ½‖Jθ̇ − ṙ‖² over
// the box (Stark and Parker's BVLS), then phase 2, the primal active-set method (Nocedal and
// Wright, alg. 16.3) for min ½θ̇ᵀHθ̇ s.t. Jθ̇ = r*, box (eqs. 5, 6, 9), r* = ṙ when feasible and
// the bounded least-squares fit Jθ̇ of phase 1 otherwise.
#include <cstdint>

#include "qp_kkt.hpp"

namespace ikb::qp {

enum : std::int8_t { kFree = 0, kLower = -1, kUpper = 1 };  // = QpExact::Bound

struct Tolerances {
  double ftol;      // bound snapping
  double dtol;      // multiplier sign
  double cons_tol;  // consistency of the equality (rank-deficient S)
  double feas_tol;  // Jθ̇ = ṙ reached in phase 1
};

struct Counters {
  int changes = 0;  // active-set changes of the step
  int solves = 0;   // subproblem solves of the step
};

struct PrimalOutcome {
  bool feasible = true;  // false: the bounded least-squares compromise
  bool capped = false;   // the change budget ran out
  bool optimal = false;  // phase 2 met its optimality test
};

// From θ̇ = x (clamped into the box): phase 1, then phase 2. On return x, lam, st are the result
// (x inside the box). kkt is initialised for p, lsq by init_identity(p).
template <class K>
PrimalOutcome primal_path(const Problem& p, K& kkt, K& lsq, const Tolerances& tol, int budget,
                          Counters& count, double* x, double* lam, std::int8_t* st);

// Subproblem of the active set st for target r (fixed joints at their bound); false when S is
// rank-deficient and J_F θ̇_F = b is not met to cons_tol.
template <class K>
bool subproblem(const Problem& p, K& kkt, const std::int8_t* st, const double* r, double cons_tol,
                double* x, double* lam);

}  // namespace ikb::qp
