#include "ikb/solvers/rtk.hpp"

#include <memory>

#include "ikb/solvers/solver_entry.hpp"

#include <Eigen/Eigenvalues>
#include <cmath>

namespace ikb {
namespace {

// One IKSubSolver solve for the weighted Jacobian JW (locked columns zeroed), through the m × m
// decomposition (JW)(JW)ᵀ = U D Uᵀ (see rtk.hpp for the equivalence with the toolkit's 7 × 7
// (JW)ᵀ(JW)). Returns true when a direction was cut or faded.
bool sub_solve(const TaskJacobian& JW, const TaskVec& rdot, const RtkParams& prm, JointVec& qdot) {
  const Eigen::SelfAdjointEigenSolver<TaskMat> eig(JW * JW.transpose());
  const auto& lambda = eig.eigenvalues();  // ascending: λ₀, the largest, is the last
  const auto& U = eig.eigenvectors();
  const int m = static_cast<int>(lambda.size());
  const double l0 = lambda(m - 1);
  TaskVec c = U.transpose() * rdot;
  if (eig.info() != Eigen::Success || !(std::abs(l0) > 0.0) || !std::isfinite(l0)) {
    // the toolkit: eigen-decomposition failed or λ₀ ≈ 0 → all condition numbers 0 → rank 0
    qdot.setZero(JW.cols());
    return true;
  }
  bool reduced = false;
  for (int k = 0; k < m; ++k) {
    const int i = m - 1 - k;                     // k-th largest eigenvalue
    const double ratio = k == 0 ? 1.0 : std::abs(lambda(i) / l0);  // condition number λᵢ/λ₀
    if (ratio < prm.cut) {                       // rank cut
      c(i) = 0.0;
      reduced = true;
      continue;
    }
    double inv = 1.0 / lambda(i);
    if (k > 0 && ratio < prm.fade) {             // smoothing close to singular
      inv *= (ratio - prm.cut) / (prm.fade - prm.cut);
      reduced = true;
    }
    c(i) *= inv;
  }
  // θ̇ = (JW)ᵀ Uᵣ Dᵣ⁻¹ Uᵣᵀ ṙ  (= W Vᵣ Dᵣ⁻¹ Vᵣᵀ (JW)ᵀ ṙ)
  qdot.noalias() = JW.transpose() * (U * c);
  return reduced;
}

}  // namespace

StepResult Rtk::solve(const Problem& p, JointVec& qdot) {
  const int n = p.dof();
  locked_.setConstant(n, false);
  TaskJacobian JW = p.J;
  bool degraded = false;
  int solves = 0;
  for (int round = 0; round <= n; ++round) {  // the first solve, then at most n lockings
    degraded |= sub_solve(JW, p.rdot, params_, qdot);
    ++solves;
    if (!qdot.allFinite()) {  // the toolkit's sanity check: NaN → zero output
      qdot.setZero(n);
      return {Status::degraded, solves};
    }
    // lock every free joint that θ + Δt θ̇ would carry beyond its limit, moving outwards
    bool locked_now = false;
    for (int j = 0; j < n; ++j) {
      if (locked_(j)) continue;
      const double next = p.theta(j) + p.dt * qdot(j);
      if ((qdot(j) > 0.0 && next > p.q_upper(j)) || (qdot(j) < 0.0 && next < p.q_lower(j))) {
        locked_(j) = true;
        JW.col(j).setZero();
        locked_now = true;
      }
    }
    if (!locked_now) break;
    degraded = true;
  }
  // A locked joint's column is zero, so its θ̇ⱼ is already 0; make it exact after the last round.
  for (int j = 0; j < n; ++j)
    if (locked_(j)) qdot(j) = 0.0;
  return {degraded ? Status::degraded : Status::ok, solves};
}

const SolverEntry& rtk_entry() {
  static const RtkParams d;
  static const SolverEntry e{
      .name = "rtk", .description = "LASA Robot ToolKit IKSubSolver: eigenvalue cut/fade, locks joints at their limits",
      .takes_bounds = false, .kind = SolverKind::damped, .solves_qp = false,
      .params = {number_param("cut", d.cut, "", "eigenvalue ratio λᵢ/λ₀ below which a direction is dropped", at_least(0)),
                 number_param("fade", d.fade, "", "ratio below which the inverse eigenvalue fades linearly (> cut)", above(0))},
      .make = [](const ParamSet& ps, const SolverContext&) -> std::unique_ptr<Solver> {
        return std::make_unique<Rtk>(RtkParams{ps.number("cut"), ps.number("fade")});
      },
      .check = [](const ParamSet& ps) {
        if (!(ps.number("fade") > ps.number("cut"))) throw ParamError("fade", "must be > cut");
      },
      .step_ns = 1100};
  return e;
}

}  // namespace ikb
