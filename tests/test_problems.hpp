#pragma once
// Seeded random QP problems for the solver tests: a random well-conditioned J, a diagonal
// H > 0, bounds around zero and a task velocity ṙ = Jθ̇* reachable inside the bounds.
#include <algorithm>
#include <cmath>
#include <random>

#include "ikb/contract/kkt.hpp"
#include "ikb/core/bounds.hpp"
#include "ikb/solvers/problem.hpp"

namespace ikb {
// The paper's KUKA LWR, the arm most tests use.
inline constexpr int kLwrDof = 7;
}  // namespace ikb

namespace ikb::test {

// A posture drawn uniformly within the joint limits.
inline JointVec random_posture(const JointLimits& limits, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  JointVec q(limits.lower.size());
  for (int i = 0; i < q.size(); ++i) q(i) = limits.lower(i) + (limits.upper(i) - limits.lower(i)) * u(rng);
  return q;
}

using contract::kkt_residual;  // bench/contract: the contract suite's KKT check uses it too

inline Problem random_problem(std::mt19937_64& rng, int m = 3, double active_share = 0.5) {
  std::uniform_real_distribution<double> u(-1.0, 1.0), pos(0.1, 1.0), share(0.0, 1.0);
  Problem p(kLwrDof, m);
  p.J.resize(m, kLwrDof);
  for (int r = 0; r < m; ++r)
    for (int c = 0; c < kLwrDof; ++c) p.J(r, c) = u(rng);
  JointVec h(kLwrDof);
  for (int i = 0; i < kLwrDof; ++i) h(i) = pos(rng);
  p.H = h.asDiagonal();
  for (int i = 0; i < kLwrDof; ++i) {
    p.lower(i) = -pos(rng);
    p.upper(i) = pos(rng);
  }
  // θ* inside the bounds, ṙ = Jθ*; a share of problems get a ṙ pushed towards the bounds so
  // that the minimum-norm solution hits some of them.
  JointVec star(kLwrDof);
  for (int i = 0; i < kLwrDof; ++i) star(i) = p.lower(i) + (p.upper(i) - p.lower(i)) * share(rng);
  if (share(rng) < active_share)
    for (int i = 0; i < kLwrDof; ++i) star(i) = share(rng) < 0.5 ? p.lower(i) : p.upper(i);
  p.rdot = p.J * star;
  p.dt = 1e-3;
  return p;
}

}  // namespace ikb::test
