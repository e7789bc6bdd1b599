#pragma once
// rtk: the inverse kinematics of LASA's Robot ToolKit (IKSubSolver), the paper's baseline in the
// form the toolkit implements it (dls.hpp is eq. 3 as the paper states it).
//
// With joint weights W (diagonal, 1 for a free joint, 0 for a locked one) the toolkit computes
//   θ̇ = W Vᵣ Dᵣ⁻¹ Vᵣᵀ (JW)ᵀ ṙ,     (JW)ᵀ(JW) = V D Vᵀ, eigenvalues λ₀ ≥ λ₁ ≥ … (7 × 7),
// keeping the directions whose "condition number" λᵢ/λ₀ ≥ cut (rank cut) and multiplying the
// inverse eigenvalue 1/λᵢ (i ≥ 1) by (λᵢ/λ₀ − cut)/(fade − cut) when λᵢ/λ₀ < fade.
// Here the equivalent m × m decomposition (JW)(JW)ᵀ = U D Uᵀ is used: the nonzero eigenvalues of
// (JW)ᵀ(JW) and (JW)(JW)ᵀ are the same σᵢ², with vᵢ = (JW)ᵀuᵢ/σᵢ, so
//   Vᵣ Dᵣ⁻¹ Vᵣᵀ (JW)ᵀ ṙ = Σᵢ vᵢ σᵢ uᵢᵀṙ / λᵢ = (JW)ᵀ Uᵣ Dᵣ⁻¹ Uᵣᵀ ṙ,
// and W(JW)ᵀ = (JW)ᵀ since W² = W. With nothing cut or faded this is J⁺ṙ (eq. 2).
// Note the ratios are of eigenvalues σᵢ², not of singular values: cut = 0.001 drops directions
// with σᵢ/σ₀ < 0.0316. NaN in the output → zero output (status `degraded`), as the toolkit does.
//
// Joint limits, as the toolkit's users drive it: a joint whose θᵢ + Δt θ̇ᵢ would cross its
// position limit (moving outwards) is locked (weight 0, θ̇ᵢ = 0) and the others are re-solved,
// until no free joint would cross (at most 7 locking rounds). `degraded` whenever a direction was
// cut or faded or a joint locked; `iterations` = number of solves. clamps_at_limits() is true as
// a safety net (θ + Δt θ̇ may still cross by round-off).
#include "ikb/solvers/params.hpp"
#include "ikb/solvers/solver.hpp"

namespace ikb {

class Rtk final : public Solver {
 public:
  explicit Rtk(const RtkParams& params = {}) : params_(params) {}
  std::string_view name() const override { return "rtk"; }
  StepResult solve(const Problem& p, JointVec& qdot) override;
  bool clamps_at_limits() const override { return true; }

  // The joints locked at the last solve() (true = locked), for tests and traces.
  const Eigen::Matrix<bool, kDof, 1>& locked() const { return locked_; }

 private:
  RtkParams params_;
  Eigen::Matrix<bool, kDof, 1> locked_ = Eigen::Matrix<bool, kDof, 1>::Constant(false);
};

}  // namespace ikb
