#pragma once
// The equality-constrained subproblem of qp-exact's active-set methods (the KKT system of eqs. 5,
// 6 over the free joints F, the fixed joints A held at given values ξ_A, eq. 9's active bounds):
//   min ½θ̇ᵀHθ̇   s.t.   J_F θ̇_F = b := r − J_A ξ_A,   θ̇_A = ξ_A.
// Stationarity H_FF θ̇_F + H_FA ξ_A = J_Fᵀλ gives θ̇_F = H_FF⁻¹(J_Fᵀλ − H_FA ξ_A) and the Schur
// complement system (m × m)
//   S λ = b + J_F H_FF⁻¹ H_FA ξ_A,   S = J_F H_FF⁻¹ J_Fᵀ,
// the bound multipliers μ = Hθ̇ − Jᵀλ on A (eq. 9: μ⁻ = μᵢ at ξ⁻, μ⁺ = −μᵢ at ξ⁺).
//
// Factorisations (solvers/src/qp_kkt.cpp):
//  * diagonal H (the paper's): S = Σ_{i∈F} ĵᵢĵᵢᵀ with ĵᵢ = Jᵢ/√hᵢ computed once per step; the
//    factor of S is kept between calls and, when F gains or loses one joint, updated by a
//    rank-one update or downdate (O(m²)) instead of refactorised;
//  * dense H (M(θ)): H = LLᵀ, Ĵᵀ = L⁻¹Jᵀ and G = JWJᵀ = ĴĴᵀ (W = H⁻¹) once per step; then
//    H_FF⁻¹ = W_FF − W_FA W_AA⁻¹ W_AF (block inverse) gives S = G − P_A W_AA⁻¹ P_Aᵀ (P = JW), with
//    W's columns on A from L (uₐ = L⁻¹eₐ), a k × k Cholesky of W_AA for k = |A| fixed joints
//    (usually 0-2) and no per-set factorisation of H;
//  * either way an unpivoted LDLᵀ of S (no square roots: their latency, and that of divisions,
//    is most of a 6 × 6 factorisation; the solves multiply by 1/dₖ); a pivot below kRankTol of
//    the largest diagonal of S with every joint free (J_F loses rank; measured against the
//    whole J, so that a free set of rounding-size columns, e.g. a joint whose axis passes
//    through the point, has rank 0 and not a full rank at 1e-34) switches to a pivoted Cholesky
//    and the pseudo-inverse (rank reported).
// No heap: fixed-capacity storage for n ≤ kMaxJoints, m ≤ kMaxTask.
#include <cstdint>

#include "ikb/solvers/problem.hpp"

namespace ikb::qp {

inline constexpr int kMaxJoints = 12;
inline constexpr double kRankTol = 1e-12;  // pivot of S relative to its largest diagonal

using Mask = std::uint32_t;  // bit i set: joint i free

// N, M > 0: compile-time joint count and task dimension (the fast paths n = 7, m = 3 or 6, whose
// loops the compiler unrolls); 0: run-time n ≤ kMaxJoints, m ≤ 6.
template <int N, int M>
class Kkt {
 public:
  // Per control step: sizes, the diagonal test, and the H-only and J-only precomputation.
  enum class Init { ok, non_finite, not_convex };  // not_convex: H not positive definite
  Init init(const Problem& p);
  // The same for H = I (qp-exact's bounded least squares: S = J_F J_Fᵀ, θ̇_F = J_F⁺b), always
  // refactorised: BVLS stops when the free joints' step is zero, so the step must be exact.
  void init_identity(const Problem& p);
  bool diagonal() const { return diagonal_; }
  // max |ξ±ᵢ| and max |ṙₖ| (init): the scales of qp-exact's tolerances
  double bound_max() const { return bmax_; }
  double target_max() const { return rmax_; }
  int n() const { return N > 0 ? N : n_; }
  int m() const { return M > 0 ? M : m_; }

  // Solves the subproblem of the free set `free` with fixed joints at xfix (read for i ∉ free)
  // and task target r: x (all n joints; x_A = xfix_A) and λ (m). Returns the rank of S (m when
  // full). With rank < m the pseudo-inverse is used and J_F θ̇_F = b may not hold. With nothing
  // free, λ is the least-squares fit of Jᵀλ ≈ Hθ̇ and the rank returned 0.
  int solve(Mask free, const double* xfix, const double* r, double* x, double* lam);

  // μᵢ = (Hθ̇ − Jᵀλ)ᵢ, the bound multiplier of joint i (eq. 9) at (θ̇, λ).
  double mu(int i, const double* x, const double* lam) const;
  // Largest |Jθ̇ − r|.
  double task_residual(const double* x, const double* r) const;

 private:
  bool factor_diagonal(Mask free);   // LDLᵀ of S for F, by update/downdate of the kept factor
  bool refactor_diagonal(Mask free);
  // S → L_ (pivoted when rank-deficient); false if rank < m. Pivots below kRankTol·scale count
  // as zero (scale 0: S's own largest diagonal).
  bool factor_s(const double (&S)[6][6], double scale);
  void apply_inverse(double* b, double* lam) const;
  double hx(int i, const double* x) const;  // (Hθ̇)ᵢ
  void gram(Mask free, double (&S)[6][6]) const;  // Σ_{i∈F} ĵᵢĵᵢᵀ
  double rank_scale(Mask free);
  Mask all_free() const { return n() >= 32 ? ~Mask{0} : (Mask{1} << n()) - 1; }
  double j(int i, int k) const { return Jd_[i * m() + k]; }  // J(k, i)

  int n_ = 0, m_ = 0;
  bool diagonal_ = true;
  double bmax_ = 0.0, rmax_ = 0.0;  // max |ξ±ᵢ|, max |ṙₖ|
  const double* Jd_ = nullptr;  // the problem's J (m × n, column-major: column i at Jd_ + i·m)
  double Jh_[kMaxJoints][6];    // ĵᵢ = Jᵢ/√hᵢ (diagonal H) or row i of Ĵᵀ = L⁻¹Jᵀ (dense H)
  double h_[kMaxJoints];        // diagonal of H
  double ish_[kMaxJoints];      // 1/√hᵢ (diagonal H)
  double H_[kMaxJoints][kMaxJoints];  // H (dense)
  double LH_[kMaxJoints][kMaxJoints];  // Cholesky factor of H (dense)
  double iLH_[kMaxJoints];     // its reciprocal diagonal
  double G_[6][6];              // JH⁻¹Jᵀ = ĴĴᵀ (dense; lower triangle)
  double s_scale_ = -1.0;       // largest diagonal of S with every joint free (< 0: not yet)
  // S = LDLᵀ (unit L below the diagonal, D on it) and the free set it belongs to; pivoted form
  // when rank < m: S(π,π) = LLᵀ with L m × rank (Cholesky), and the Cholesky of LᵀL.
  double L_[6][6];
  double iL_[6];                // 1/dₖ (full rank)
  Mask factored_ = 0;
  bool have_factor_ = false;
  bool updates_ = true;         // rank-one updates allowed
  int rank_ = 0;
  int perm_[6];
  double LtL_[6][6];
  double iLtL_[6];
};

extern template class Kkt<7, 3>;
extern template class Kkt<7, 6>;
extern template class Kkt<0, 0>;

}  // namespace ikb::qp
