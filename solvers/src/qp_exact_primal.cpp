// qp-exact's primal fallback: BVLS (phase 1) and the primal active-set method (phase 2), see
// qp_exact_primal.hpp. Used for infeasible steps, rank-deficient free sets and when the dual
// method runs out of its change budget.
#include "qp_exact_primal.hpp"

#include "qp_dual.hpp"

#include <algorithm>
#include <cmath>

namespace ikb::qp {
namespace {

constexpr double kStartSnap = 1e-6;  // BVLS start: distance to a bound, relative to the box width

void clamp(const Problem& p, int n, double* x) {
  for (int i = 0; i < n; ++i) x[i] = std::min(std::max(x[i], p.lower(i)), p.upper(i));
}

// Makes the working set linearly independent of the equality (Nocedal and Wright's condition for
// unique multipliers): frees fixed joints until rank J_F = rank J, by Gram-Schmidt on the columns
// of J, taking the fixed column with the largest part outside range(J_F) first. θ̇ is unchanged
// (the freed joints stay at their bound, now as free variables). Without this, a start at a
// degenerate vertex (phase 1 often ends at one) leaves λ undetermined and phase 2 may cycle.
void make_independent(const Problem& p, std::int8_t* st) {
  const int m = p.task_dim(), n = static_cast<int>(p.lower.size());
  double Q[6][6];
  int k = 0;
  double scale = 0.0;
  for (int i = 0; i < n; ++i) scale = std::max(scale, p.J.col(i).norm());
  const double tol = 1e-6 * scale;
  // part of column i of J outside span(Q), in v; returns its norm
  auto residual = [&](int i, double* v) {
    for (int r = 0; r < m; ++r) v[r] = p.J(r, i);
    for (int rep = 0; rep < 2; ++rep)  // twice: re-orthogonalisation
      for (int q = 0; q < k; ++q) {
        double d = 0.0;
        for (int r = 0; r < m; ++r) d += Q[q][r] * v[r];
        for (int r = 0; r < m; ++r) v[r] -= d * Q[q][r];
      }
    double s = 0.0;
    for (int r = 0; r < m; ++r) s += v[r] * v[r];
    return std::sqrt(s);
  };
  auto push = [&](const double* v, double norm) {
    for (int r = 0; r < m; ++r) Q[k][r] = v[r] / norm;
    ++k;
  };
  double v[6];
  for (int i = 0; i < n && k < m; ++i) {
    if (st[i] != kFree) continue;
    const double nv = residual(i, v);
    if (nv > tol) push(v, nv);
  }
  while (k < m) {
    int best = -1;
    double best_norm = tol;
    for (int i = 0; i < n; ++i) {
      if (st[i] == kFree || !(p.lower(i) < p.upper(i))) continue;
      const double nv = residual(i, v);
      if (nv > best_norm) best_norm = nv, best = i;
    }
    if (best < 0) break;  // rank J_F = rank J already
    residual(best, v);
    push(v, best_norm);
    st[best] = kFree;
  }
}

// Joints whose column of J is below 1e-9 of J's largest entry (bit i set).
Mask inert_joints(const Problem& p, int n) {
  const int m = p.task_dim();
  double jmax = 0.0;
  for (int i = 0; i < n; ++i)
    for (int k = 0; k < m; ++k) jmax = std::max(jmax, std::abs(p.J(k, i)));
  Mask inert = 0;
  for (int i = 0; i < n; ++i) {
    double c = 0.0;
    for (int k = 0; k < m; ++k) c = std::max(c, std::abs(p.J(k, i)));
    if (c <= 1e-9 * jmax) inert |= 1u << i;
  }
  return inert;
}

// Phase 1: BVLS from x (clamped), stops at the first point with Jθ̇ = ṙ. False: the least-squares
// optimum has a nonzero residual (infeasible). capped: the budget ran out.
template <class K>
bool bounded_least_squares(const Problem& p, K& kkt, K& lsq, const Tolerances& tol, int budget,
                           Counters& count, double* x, std::int8_t* st, bool& capped) {
  const int n = kkt.n(), m = kkt.m();
  clamp(p, n, x);
  // A joint whose column of J is at rounding size (the LWR's joint 7 for a point on its axis) does
  // not change the fit: it stays free where it is and takes no step (else the pseudo-inverse's
  // rounding drives it onto a bound, and phase 2 needs ~10 changes to bring it back).
  const Mask inert = inert_joints(p, n);
  // A joint within kStartSnap of its box width from a bound starts on it: the last step left it
  // there and the bound has since moved by ~1e-10; started free, BVLS's first steps would push it
  // out at once (a step of ~1e-11 per solve: steps 2-12 of the recorded infeasible set, 2 solves).
  // BVLS frees it again if the fit pulls it inwards.
  for (int i = 0; i < n; ++i) {
    const double near = kStartSnap * (p.upper(i) - p.lower(i));
    st[i] = inert >> i & 1u ? kFree : x[i] <= p.lower(i) + near ? kLower : x[i] >= p.upper(i) - near ? kUpper : kFree;
    if (st[i] != kFree) x[i] = bound_of(p, i, st[i]);
  }
  std::uint32_t tried = 0;  // joints freed without progress since the last step (Stark-Parker)
  int just_freed = -1;
  const double* rdot = p.rdot.data();
  double res[6], step[kMaxJoints], y[6], zero[kMaxJoints] = {};
  auto residual = [&] {
    for (int k = 0; k < m; ++k) {
      double s = rdot[k];
      for (int i = 0; i < n; ++i) s -= p.J(k, i) * x[i];
      res[k] = s;
    }
  };
  while (true) {
    // Step s = J_F⁺(ṙ − Jθ̇): the least-squares minimiser on the free joints nearest to θ̇.
    residual();
    Mask free = 0;
    for (int i = 0; i < n; ++i)
      if (st[i] == kFree) free |= 1u << i;
    free &= ~inert;
    if (free) {
      lsq.solve(free, zero, res, step, y);
      ++count.solves;
    } else {
      std::fill(step, step + n, 0.0);
    }
    double alpha = 1.0, smax = 0.0;
    int block = -1;
    for (int i = 0; i < n; ++i) {
      if (st[i] != kFree) continue;
      smax = std::max(smax, std::abs(step[i]));
      const double to = x[i] + step[i];
      double ai = 1.0;
      if (to < p.lower(i) - tol.ftol) ai = (p.lower(i) - x[i]) / step[i];
      else if (to > p.upper(i) + tol.ftol) ai = (p.upper(i) - x[i]) / step[i];
      if (ai < alpha) alpha = ai, block = i;
    }
    if (block >= 0) {
      if (block == just_freed && alpha * std::abs(step[block]) <= tol.ftol) {
        // the freed joint would leave the box at once: fix it again, try another one
        st[block] = x[block] <= p.lower(block) + tol.ftol ? kLower : kUpper;
        x[block] = bound_of(p, block, st[block]);
        tried |= 1u << block;
      } else {
        alpha = std::max(alpha, 0.0);
        for (int i = 0; i < n; ++i) x[i] += alpha * step[i];
        st[block] = step[block] < 0.0 ? kLower : kUpper;
        x[block] = bound_of(p, block, st[block]);
        clamp(p, n, x);
        tried = 0;
        just_freed = -1;
        if (++count.changes > budget) return capped = true;
        continue;
      }
    } else {
      for (int i = 0; i < n; ++i) x[i] += step[i];
      clamp(p, n, x);
      if (smax > tol.ftol) tried = 0;
    }
    residual();
    double rmax = 0.0, jmax = 0.0;
    for (int k = 0; k < m; ++k) rmax = std::max(rmax, std::abs(res[k]));
    if (rmax <= tol.feas_tol) return true;  // a feasible point: Jθ̇ = ṙ
    // optimality of the least-squares fit: w = Jᵀ(ṙ − Jθ̇) must not point into the box
    for (int i = 0; i < n; ++i)
      for (int k = 0; k < m; ++k) jmax = std::max(jmax, std::abs(p.J(k, i)));
    const double gtol = 1e-12 * (1.0 + jmax) * (1.0 + rmax);
    int best = -1;
    double most = gtol;
    for (int i = 0; i < n; ++i) {
      if ((tried >> i & 1u) || st[i] == kFree || !(p.lower(i) < p.upper(i))) continue;
      double w = 0.0;
      for (int k = 0; k < m; ++k) w += p.J(k, i) * res[k];
      const double push = st[i] == kLower ? w : -w;
      if (push > most) most = push, best = i;
    }
    if (best < 0) return false;  // least-squares optimum with a nonzero residual
    st[best] = kFree;
    just_freed = best;
    if (++count.changes > budget) return capped = true;
  }
}

}  // namespace

template <class K>
bool subproblem(const Problem& p, K& kkt, const std::int8_t* st, const double* r, double cons_tol,
                double* x, double* lam) {
  const int n = kkt.n(), m = kkt.m();
  Mask free = 0;
  double xfix[kMaxJoints] = {};
  for (int i = 0; i < n; ++i) {
    if (st[i] == kFree) free |= 1u << i;
    else xfix[i] = bound_of(p, i, st[i]);
  }
  return (kkt.solve(free, xfix, r, x, lam) == m && free != 0) || kkt.task_residual(x, r) <= cons_tol;
}

// The KKT conditions of phase 2 at the subproblem solution (xh, lh) of the working set st: free
// joints inside the box and stationary, fixed ones with multipliers of the right sign, λ finite.
template <class K>
bool kkt_holds(const Problem& p, const K& kkt, const std::int8_t* st, const double* xh, const double* lh,
               const Tolerances& tol, double jmax) {
  const int n = kkt.n(), m = kkt.m();
  for (int k = 0; k < m; ++k)
    if (!std::isfinite(lh[k])) return false;
  for (int i = 0; i < n; ++i) {
    if (!std::isfinite(xh[i])) return false;
    if (!(p.lower(i) < p.upper(i))) continue;
    const double g = kkt.mu(i, xh, lh);
    const bool ok = st[i] == kFree ? xh[i] >= p.lower(i) - tol.ftol && xh[i] <= p.upper(i) + tol.ftol && std::abs(g) <= tol.dtol
                                   : (st[i] == kLower ? -g : g) <= tol.dtol;
    if (!ok) return false;
    // a column of rounding size (a joint that does not move the point) must not carry
    // stationarity: |Jᵢᵀλ| would be rounding times a large λ (S near-singular)
    double c = 0.0, jl = 0.0;
    for (int k = 0; k < m; ++k) {
      c = std::max(c, std::abs(p.J(k, i)));
      jl += p.J(k, i) * lh[k];
    }
    if (st[i] == kFree && c <= 1e-9 * jmax && !(std::abs(jl) <= tol.dtol)) return false;
  }
  return true;
}

template <class K>
PrimalOutcome primal_path(const Problem& p, K& kkt, K& lsq, const Tolerances& tol, int budget,
                          Counters& count, double* x, double* lam, std::int8_t* st) {
  const int n = kkt.n(), m = kkt.m();
  PrimalOutcome out;
  double target[6];
  std::int8_t entry[kMaxJoints];  // the working set we came with (warm: the last step's final one)
  std::copy(st, st + n, entry);
  out.feasible = bounded_least_squares(p, kkt, lsq, tol, budget, count, x, st, out.capped);
  for (int k = 0; k < m; ++k) {
    double s = 0.0;
    for (int i = 0; i < n; ++i) s += p.J(k, i) * x[i];
    target[k] = out.feasible ? p.rdot(k) : s;  // r*: the bounded least-squares fit of ṙ
  }
  if (out.capped) {
    std::fill(lam, lam + m, 0.0);
    return out;  // no feasible iterate for phase 2: the best bounded least-squares point so far
  }
  if (!out.feasible) {
    // The fast exit of infeasible steps: the energy subproblem of BVLS's active set for Jθ̇ = r*
    // (pseudo-inverse when J_F is rank-deficient, e.g. a joint that does not move the point),
    // then a multiplier certificate. λ of Jθ̇ = r* is not unique when J_F is rank-deficient:
    // λ + tρ, ρ = ṙ − r* the fit's residual (J_Fᵀρ = 0 at the fit), keeps stationarity on F and
    // moves each μᵢ by −t·wᵢ, w = Jᵀρ the fit's gradient, which points out of the box at every
    // fixed joint: t ≥ 0 large enough gives every μ± its sign. Free joints inside the box and
    // such a t: the KKT conditions of phase 2 hold, x is the minimum-energy fit. Else phase 2.
    double xh[kMaxJoints], lh[6], rho[6], w[kMaxJoints] = {};
    double jmax = 0.0, rmax = 0.0;
    for (int k = 0; k < m; ++k) {
      rho[k] = p.rdot(k) - target[k];
      rmax = std::max(rmax, std::abs(rho[k]));
      for (int i = 0; i < n; ++i) jmax = std::max(jmax, std::abs(p.J(k, i)));
    }
    // a gradient below wtol is rounding (e.g. a joint whose axis passes through the point): it
    // cannot fix a sign
    const double wtol = 1e-9 * (1.0 + jmax) * (1.0 + rmax);
    bool illcond = false;  // a free joint with a gradient: BVLS's J_F is nearly singular
    for (int i = 0; i < n; ++i) {
      for (int k = 0; k < m; ++k) w[i] += p.J(k, i) * rho[k];
      illcond |= st[i] == kFree && std::abs(w[i]) > wtol;
    }
    auto fast_exit = [&] {
      bool ok = subproblem(p, kkt, st, target, 1e3 * tol.cons_tol, xh, lh);
      ++count.solves;
      double t = 0.0;
      for (int i = 0; i < n && ok; ++i) {
        ok = std::isfinite(xh[i]);
        if (!ok || st[i] == kFree || !(p.lower(i) < p.upper(i))) continue;
        const double sign = st[i] == kLower ? 1.0 : -1.0;  // μ⁻ = μ ≥ 0, μ⁺ = −μ ≥ 0
        const double now = sign * kkt.mu(i, xh, lh), gain = -sign * w[i];  // sμ(t) = now + t·gain
        if (now < 0.0 && gain > wtol) t = std::max(t, -now / gain);
      }
      // the shift must not act through a rounding-level gradient (it would "certify" anything)
      for (int i = 0; i < n && ok; ++i) ok = !(std::abs(w[i]) <= wtol) || t * std::abs(w[i]) <= tol.dtol;
      if (!ok) return false;
      for (int k = 0; k < m; ++k) lh[k] += t * rho[k];
      return kkt_holds(p, kkt, st, xh, lh, tol, jmax);
    };
    // The dual method on the energy problem itself (ṙ := r*, reachable), with the same
    // subproblems and rank-one updates as a feasible step, from the working set the step came
    // with (warm: the last step's final one, which at a degenerate vertex keeps joints with zero
    // multipliers free at their bound) or from A = ∅. It stops where fixing a bound leaves J_F
    // rank-deficient, as at most fits on the edge of J(box); it succeeds where the fit's vertex is
    // degenerate (joints at their bound with zero gradient, e.g. near the stretched start), which
    // the primal phase 2 steps through one joint at a time.
    std::int8_t sd[kMaxJoints];
    auto dual_energy = [&](bool warm) {
      for (int i = 0; i < n; ++i) sd[i] = locked(p, i) ? std::int8_t{kLower} : warm ? entry[i] : std::int8_t{kFree};
      Dual<K> dual{p, kkt, tol, n, m, sd, xh, lh, target};
      ++count.solves;
      const bool ok = dual.start() && dual.run(budget, count) && dual.residual() <= 10.0 * tol.dtol &&
                      kkt_holds(p, kkt, sd, xh, lh, tol, jmax);
      if (ok) std::copy(sd, sd + n, st);
      return ok;
    };
    // The fast exit first, then the dual method from the step's working set when that is another
    // than BVLS's and fixes a joint (usually the last step's optimum again: one solve), then from
    // A = ∅, then phase 2. When a free joint keeps a gradient above wtol, BVLS stopped on a nearly
    // rank-deficient J_F (its solve truncated a σ ~1e-7): the certificate's shift t would act
    // through that gradient and the fast exit fails, so the dual starts go first (on the recorded
    // infeasible set: steps 1-12 one solve fewer, the cold first step 5 → 4, none more).
    // A dual start with fewer than m free joints has a rank-deficient subproblem for sure: not
    // tried. (dual_energy is called from one place per start: with four call sites GCC outlined
    // it, and an infeasible step cost ~550 instructions more, callgrind on BM_QpSet/infeasible.)
    const bool other = !std::equal(entry, entry + n, st) && std::any_of(entry, entry + n, [](std::int8_t e) { return e != kFree; });
    bool ok = !illcond && fast_exit();
    if (!ok) {
      int free_warm = 0, free_cold = 0;
      for (int i = 0; i < n; ++i) {
        free_cold += !locked(p, i);
        free_warm += !locked(p, i) && entry[i] == kFree;
      }
      if (other && free_warm >= m) ok = dual_energy(true);
      if (!ok && free_cold >= m) ok = dual_energy(false);
      if (!ok && illcond) ok = fast_exit();
    }
    if (ok) {
      for (int i = 0; i < n; ++i) x[i] = xh[i];
      clamp(p, n, x);
      std::copy(lh, lh + m, lam);
      out.optimal = true;
      return out;
    }
  }
  // Phase 2 from the feasible x, st ⊆ active, made independent of the equality.
  make_independent(p, st);
  bool polish = false;
  // Anti-cycling: a joint freed and fixed again at once without a step (its multiplier's sign
  // and the step disagree: S near-singular) is not freed again until a step is taken.
  std::uint32_t tabu = 0;
  int dropped = -1;
  double xh[kMaxJoints], here[6];
  while (true) {
    // Step form: the subproblem keeps Jθ̇ at its current value (= target up to rounding), so that
    // θ̇̂ = θ̇ exactly when the free set has no null-space direction; rounding is never
    // "corrected" into a spurious step that leaves the box at a degenerate point.
    for (int k = 0; k < m; ++k) {
      double s = 0.0;
      for (int i = 0; i < n; ++i) s += p.J(k, i) * x[i];
      here[k] = s;
    }
    subproblem(p, kkt, st, here, 1e3 * tol.cons_tol, xh, lam);
    ++count.solves;
    polish = true;
    // Ratio test. A step below 1e-9 as a whole is rounding of a zero step (no null-space
    // direction): θ̇ stays and the multipliers decide. A component below 1e-9 of the largest is
    // rounding of a zero component (a free joint resting on its bound at a degenerate point):
    // it does not block, the joint is clamped instead (blocking on it would cycle).
    double pmax = 0.0, xmax = 0.0;
    for (int i = 0; i < n; ++i) {
      pmax = std::max(pmax, std::abs(xh[i] - x[i]));
      xmax = std::max(xmax, std::abs(x[i]));
    }
    if (pmax <= 1e-9 * (1.0 + xmax)) {
      for (int i = 0; i < n; ++i)
        if (st[i] == kFree) xh[i] = x[i];
      pmax = 0.0;
    }
    double alpha = 1.0;
    int block = -1;
    for (int i = 0; i < n; ++i) {
      if (st[i] != kFree) continue;
      const double d = xh[i] - x[i];
      if (std::abs(d) <= 1e-9 * pmax) continue;
      double ai = 1.0;
      if (xh[i] < p.lower(i) - tol.ftol) ai = (p.lower(i) - x[i]) / d;
      else if (xh[i] > p.upper(i) + tol.ftol) ai = (p.upper(i) - x[i]) / d;
      if (ai < alpha) alpha = ai, block = i;
    }
    if (block < 0) {
      for (int i = 0; i < n; ++i) x[i] = xh[i];
      clamp(p, n, x);
      // the most negative bound multiplier μ± (eq. 9) below −dtol leaves the working set
      int drop = -1;
      double most = tol.dtol;
      for (int i = 0; i < n; ++i) {
        if (st[i] == kFree || (tabu >> i & 1u)) continue;
        const double g = kkt.mu(i, x, lam);
        const double wrong = st[i] == kLower ? -g : g;
        if (wrong > most) most = wrong, drop = i;
      }
      if (drop < 0) {
        out.optimal = true;
        break;
      }
      if (++count.changes > budget) return out.capped = true, out;
      st[drop] = kFree;
      dropped = drop;
    } else {
      if (++count.changes > budget) return out.capped = true, out;
      alpha = std::max(alpha, 0.0);
      if (alpha * pmax > tol.ftol) tabu = 0;
      else if (block == dropped) tabu |= 1u << block;
      dropped = -1;
      for (int i = 0; i < n; ++i)
        if (st[i] == kFree) x[i] += alpha * (xh[i] - x[i]);
      st[block] = xh[block] < p.lower(block) ? kLower : kUpper;
      x[block] = bound_of(p, block, st[block]);
      clamp(p, n, x);
    }
  }
  if (out.optimal && polish) {
    // Polish: the final active set's subproblem for the true target (removes the rounding of
    // Jθ̇ − r* accumulated over the steps), kept when it stays inside the bounds.
    double lp[6];
    subproblem(p, kkt, st, target, 1e3 * tol.cons_tol, xh, lp);
    ++count.solves;
    bool ok = true;
    for (int i = 0; i < n; ++i)
      ok = ok && std::isfinite(xh[i]) && xh[i] >= p.lower(i) - tol.ftol && xh[i] <= p.upper(i) + tol.ftol;
    for (int k = 0; k < m; ++k) ok = ok && std::isfinite(lp[k]);
    if (ok) {
      for (int i = 0; i < n; ++i) x[i] = xh[i];
      clamp(p, n, x);
      std::copy(lp, lp + m, lam);
    }
  }
  return out;
}

#define IKB_QP_INSTANTIATE(...)                                                                  \
  template PrimalOutcome primal_path(const Problem&, __VA_ARGS__&, __VA_ARGS__&, const Tolerances&, int, Counters&,  \
                                     double*, double*, std::int8_t*);                           \
  template bool subproblem(const Problem&, __VA_ARGS__&, const std::int8_t*, const double*, double, double*, \
                           double*);
IKB_QP_INSTANTIATE(Kkt<7, 3>)
IKB_QP_INSTANTIATE(Kkt<7, 6>)
IKB_QP_INSTANTIATE(Kkt<0, 0>)
#undef IKB_QP_INSTANTIATE

}  // namespace ikb::qp
