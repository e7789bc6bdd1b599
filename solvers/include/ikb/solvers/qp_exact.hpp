#pragma once
// qp-exact: the exact solution of the paper's velocity-level QP (eqs. 5, 6, 9)
//   min ½ θ̇ᵀHθ̇   s.t.   Jθ̇ = ṙ (eq. 6),   ξ⁻ ≤ θ̇ ≤ ξ⁺ (eq. 9, ξ± of eq. 10)
// by a dense active-set method on the box, with the equality kept in every subproblem.
//
// Method (solvers/src/qp_exact.cpp, qp_kkt.cpp, qp_exact_primal.cpp):
//  * Subproblem. For an active set A (each joint free, at ξ⁻ or at ξ⁺) the fixed joints sit at
//    their bound and the free ones F solve  min ½θ̇ᵀHθ̇  s.t.  J_F θ̇_F = ṙ − J_A θ̇_A  through the
//    Schur complement S = J_F H_FF⁻¹ J_Fᵀ (m × m), which gives θ̇, the equality's multiplier λ and
//    the bound multipliers μ = Hθ̇ − Jᵀλ on A (μ⁻ = μ at ξ⁻, μ⁺ = −μ at ξ⁺, both ≥ 0 at the
//    optimum). Diagonal H (the paper's): S = Σ_F JᵢJᵢᵀ/hᵢ, its LDLᵀ factor updated by a
//    rank-one update or downdate when one joint enters or leaves A. Dense H (M(θ)): H is
//    factorised once per step (W = H⁻¹), then S = JWJᵀ − P_A W_AA⁻¹ P_Aᵀ (P = JW) needs only a
//    |A| × |A| Cholesky per active set.
//  * Dual active-set method (Goldfarb and Idnani, with the equality in every subproblem): from a
//    dual-feasible active set (the previous step's when its multipliers still have the right
//    signs, else the cold start A = ∅; and A = ∅ at once while fewer than half of the recent
//    steps ended on their predecessor's active set: on unrelated consecutive problems a warm
//    start would cost more than it saves), fix the
//    most violated free bound; when that makes a multiplier of A change sign before the bound is
//    reached, step to the sign change (the subproblem is affine in the fixed value), free that
//    joint and go on. On a smooth trajectory the first subproblem already satisfies the KKT
//    conditions: one solve per step.
//  * Fallback (the primal method): phase 1, bounded least squares  min ‖Jθ̇ − ṙ‖²  over the box
//    (Stark and Parker's BVLS), stopping at the first point with Jθ̇ = ṙ (feasible) or at the
//    least-squares optimum (infeasible); then phase 2, the primal active-set method (Nocedal and
//    Wright, alg. 16.3) for min ½θ̇ᵀHθ̇ s.t. Jθ̇ = r* and the box. Taken at once when a row of ṙ
//    lies outside J(box) (infeasible for sure: the fast exit), when fixing a bound leaves J_F
//    rank-deficient (infeasible or degenerate) and when the dual method exceeds its budget.
//
// Anti-cycling: each method may make params.max_iter active-set changes; the dual method's
// budget exhausted, the fallback starts from its iterate with a budget of its own; that one
// exhausted too, the step ends as max_iter.
//
// Infeasible ṙ (cannot be met inside ξ±, e.g. J rank-deficient with ṙ outside its range): the
// documented compromise is the bounded least-squares fit of ṙ, and among all such fits (they
// share the same Jθ̇ = r*) the one of minimum ½θ̇ᵀHθ̇: phase 2 run with r* = Jθ̇ of phase 1.
// Phase 2's fast exit: the energy subproblem of phase 1's active set, accepted when its KKT
// conditions hold with the multiplier λ + tρ (ρ = ṙ − r*; qp_exact_primal.cpp), else the dual
// method on the energy problem (ṙ := r*) from the working set the step came with (warm: the last
// step's final set), else from A = ∅ (the two dual starts first when phase 1 stopped on a nearly
// singular J_F, where the certificate fails), so that a warm infeasible step usually costs one or
// two subproblem solves; the primal phase 2 only where the dual method meets a rank-deficient
// free set. Joints whose column of J is at rounding size do not change the fit: phase 1 keeps
// them free and still, the energy subproblem sets them. Status::infeasible. θ̇ is always inside
// ξ±.
//
// Status: ok (KKT residual ≤ kkt_tol), infeasible (the compromise above), max_iter (both budgets
// exhausted: the fallback's current iterate is returned, feasible in phase 2, the best bounded
// least-squares point so far in phase 1), degraded (the final KKT check failed by rounding, e.g.
// near a singularity, or H is not positive definite), diverged (non-finite input; θ̇ = 0 clamped
// into ξ±). Never NaN. StepResult::iterations = number of subproblem solves in the step.
//
// Any joint count n = p.lower.size() ≤ kMaxJoints. solve() allocates nothing on the heap: all
// storage is fixed-capacity (n ≤ 12, m ≤ 6) on the stack.
#include <array>
#include <cstdint>

#include "ikb/solvers/solver.hpp"

namespace ikb {

// Parameters of qp-exact (eqs. 5, 6, 9; declared in qp_exact.cpp's catalog entry).
struct QpExactParams {
  int max_iter = 50;          // active-set changes per control step (per method, see above)
  double kkt_tol = 1e-10;     // KKT residual accepted as solved
  bool warm_start = true;     // start from the previous step's active set
};

class QpExact final : public Solver {
 public:
  // Per joint: free, at ξ⁻ or at ξ⁺.
  enum Bound : std::int8_t { kFree = 0, kLower = -1, kUpper = 1 };
  static constexpr int kMaxJoints = 12;
  using ActiveSet = std::array<std::int8_t, kMaxJoints>;

  explicit QpExact(const QpExactParams& params = {});
  std::string_view name() const override { return "qp-exact"; }
  StepResult solve(const Problem& p, JointVec& qdot) override;
  void reset() override;

  // For tests: after solve(), the multiplier λ of Jθ̇ = ṙ (stationarity Hθ̇ − Jᵀλ − μ⁻ + μ⁺ = 0),
  // the final active set, and the number of active-set changes of the last step.
  const TaskVec& multiplier() const { return lambda_; }
  const ActiveSet& active_set() const { return active_; }
  int changes() const { return changes_; }

 private:
  template <int N, int M>  // N, M > 0: compile-time sizes (fast paths); 0: run-time
  StepResult solve_sized(const Problem& p, JointVec& qdot);

  QpExactParams params_;
  ActiveSet active_{};   // final active set of the last step = warm start of the next one
  int active_m_ = -1;    // task dimension and joint count the active set belongs to (-1: none)
  int active_n_ = -1;
  double warm_worth_ = 1.0;  // running share of steps that ended on the last step's active set
  bool infeasible_last_ = false;  // the last step was infeasible: start the next in BVLS
  std::array<double, kMaxJoints> last_x_{};  // the last step's θ̇ (BVLS start)
  TaskVec lambda_;
  int changes_ = 0;
};

}  // namespace ikb
