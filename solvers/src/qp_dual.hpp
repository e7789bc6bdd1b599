#pragma once
// qp-exact's dual active-set method (qp_exact.hpp: Goldfarb and Idnani with the equality in every
// subproblem), shared by the step (qp_exact.cpp) and the infeasible steps' energy problem
// (qp_exact_primal.cpp).
#include <algorithm>
#include <cmath>
#include <cstdint>

#include "qp_exact_primal.hpp"
#include "qp_kkt.hpp"

namespace ikb::qp {

constexpr double kSnap = 100.0;  // a bound violation ≤ kSnap·ftol is rounding at a degenerate vertex

inline double bound_of(const Problem& p, int i, std::int8_t s) { return s < 0 ? p.lower(i) : p.upper(i); }
inline bool locked(const Problem& p, int i) { return !(p.lower(i) < p.upper(i)); }  // ξ⁻ = ξ⁺

// A row k of ṙ outside [min, max] of (Jθ̇)ₖ over the box: infeasible for sure.
inline bool outside_reach(const Problem& p, const double* r, int n, double tol) {
  for (int k = 0; k < p.task_dim(); ++k) {
    double lo = 0.0, hi = 0.0;
    for (int i = 0; i < n; ++i) {
      const double a = p.J(k, i) * p.lower(i), b = p.J(k, i) * p.upper(i);
      lo += std::min(a, b);
      hi += std::max(a, b);
    }
    if (r[k] < lo - tol || r[k] > hi + tol) return true;
  }
  return false;
}

// The dual active-set method (qp_exact.hpp). State: st, x, λ and μ (bound multipliers on A)
// solving the subproblem of st; dual feasible throughout. Returns true at the optimum, false
// for the fallback (rank-deficient free set, a bound that cannot be reached, budget).
template <class K>
struct Dual {
  const Problem& p;
  K& kkt;
  const Tolerances& tol;
  int n, m;
  std::int8_t* st;
  double* x;
  double* lam;
  const double* r;  // the task target (p.rdot, or an infeasible step's fit r*)
  double mu[kMaxJoints] = {};
  double xfix[kMaxJoints] = {};
  Mask free = 0;

  // Solves the subproblem of st; false if S is rank-deficient or μ has a wrong sign on A.
  bool start() {
    free = 0;
    for (int i = 0; i < n; ++i) {
      if (st[i] == kFree) free |= 1u << i;
      else xfix[i] = bound_of(p, i, st[i]);
    }
    if (kkt.solve(free, xfix, r, x, lam) < m) return false;
    for (int i = 0; i < n; ++i) {
      if (st[i] == kFree || locked(p, i)) continue;
      mu[i] = kkt.mu(i, x, lam);
      if ((st[i] == kLower ? -mu[i] : mu[i]) > tol.dtol) return false;
    }
    return true;
  }

  // KKT residual at the optimum of run(): stationarity on F holds by construction of the
  // subproblem's solution, so the equality, the bounds and the signs of μ on A.
  double residual() const {
    double res = kkt.task_residual(x, r);
    for (int i = 0; i < n; ++i) {
      res = std::max({res, p.lower(i) - x[i], x[i] - p.upper(i)});
      if (st[i] != kFree && !locked(p, i)) res = std::max(res, st[i] == kLower ? -mu[i] : mu[i]);
    }
    return res;
  }

  bool run(int budget, Counters& count) {
    double xn[kMaxJoints], ln[6], mun[kMaxJoints];
    for (bool first = true;; first = false) {
      int q = -1;  // the most violated free bound
      double worst = tol.ftol;
      for (int i = 0; i < n; ++i) {
        if (st[i] != kFree) continue;
        const double v = std::max(p.lower(i) - x[i], x[i] - p.upper(i));
        if (v > worst) worst = v, q = i;
      }
      if (q < 0) return true;
      // the fast exit: a row of ṙ out of reach inside the box (tested once a bound is violated)
      if (first && outside_reach(p, r, n, tol.feas_tol)) return false;
      const std::int8_t side = x[q] < p.lower(q) ? kLower : kUpper;
      mu[q] = 0.0;
      xfix[q] = bound_of(p, q, side);
      while (true) {
        if (++count.changes > budget) return false;
        const Mask fr = free & ~(1u << q);
        ++count.solves;
        if (kkt.solve(fr, xfix, r, xn, ln) < m) {
          // A violation at rounding level where fixing q leaves J_F rank-deficient: a degenerate
          // vertex (θ̇_q on its bound up to the subproblem's rounding); q is clamped there, the
          // final KKT check judges the rest. Else the fast exit.
          if (!(worst <= kSnap * tol.ftol)) return false;
          x[q] = xfix[q];
          break;
        }
        mun[q] = kkt.mu(q, xn, ln);
        if (!((side == kLower ? mun[q] : -mun[q]) > 0.0)) return false;  // q cannot be reached
        double t = 1.0;
        int block = -1;
        for (int j = 0; j < n; ++j) {
          if (st[j] == kFree || locked(p, j)) continue;
          mun[j] = kkt.mu(j, xn, ln);
          const double s = st[j] == kLower ? 1.0 : -1.0;
          const double now = std::max(s * mu[j], 0.0), next = s * mun[j];
          if (next < 0.0 && now / (now - next) < t) t = now / (now - next), block = j;
        }
        if (block < 0) {  // full step: q joins A at its bound
          std::copy(xn, xn + n, x);
          std::copy(ln, ln + m, lam);
          for (int j = 0; j < n; ++j)
            if (st[j] != kFree || j == q) mu[j] = mun[j];
          st[q] = side;
          free = fr;
          break;
        }
        // partial step to where μ_block = 0; block leaves A (it stays at its bound, now free)
        for (int i = 0; i < n; ++i) x[i] += t * (xn[i] - x[i]);
        for (int k = 0; k < m; ++k) lam[k] += t * (ln[k] - lam[k]);
        for (int j = 0; j < n; ++j)
          if (st[j] != kFree || j == q) mu[j] += t * (mun[j] - mu[j]);
        st[block] = kFree;
        mu[block] = 0.0;
        free |= 1u << block;
      }
    }
  }
};

}  // namespace ikb::qp
