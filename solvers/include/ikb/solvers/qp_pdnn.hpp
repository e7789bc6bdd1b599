#pragma once
// qp-pdnn: Zhang's primal-dual neural network for the QP of eqs. 5, 6, 9 (paper eqs. 11-19).
// The network state u = (θ̇, λ) ∈ R^{n+m} (eq. 11) is kept from one control step to the next;
// each control step integrates u̇ = γ(I + Mᵀ)(P_Ω(u − (Mu + q)) − u) (eq. 17) over
// `iterations` steps of length Δt, by forward Euler (eq. 19, the paper) or RK4.
// Output: the first n components of P_Ω(u), i.e. of u itself whenever u is inside Ω; the
// projection only removes the Euler overshoot so that θ̇ never leaves ξ±.
#include "ikb/solvers/solver.hpp"

namespace ikb {

enum class Integrator { euler, rk4 };

// Parameters of qp-pdnn (declared in qp_pdnn.cpp's catalog entry, eqs. 11-19).
struct PdnnParams {
  double gamma = 50.0;        // γ of eq. 17, 1/s (paper: 50)
  int iterations = 1;         // network integration steps per control step, each of length Δt
  Integrator integrator = Integrator::euler;  // eq. 19 (paper) or classic Runge-Kutta 4
  double dual_bound = 1e10;   // ṙ⁺ of eq. 12: "a very large number" bounding the dual part of u
};

class QpPdnn final : public Solver {
 public:
  explicit QpPdnn(const PdnnParams& params = {});
  std::string_view name() const override { return "qp-pdnn"; }
  StepResult solve(const Problem& p, JointVec& qdot) override;
  void reset() override;

  // The network state u = (x, y) = (θ̇, dual), for tests.
  const JointVec& primal() const { return x_; }
  const TaskVec& dual() const { return y_; }
  // Right-hand side of eq. 17 at u = (x, y).
  void rhs(const Problem& p, const JointVec& x, const TaskVec& y, JointVec& dx, TaskVec& dy) const;

 private:
  // `iterations` network steps with fixed sizes m = M, n = N, then θ̇ = P_Ω(u)'s first n
  // entries; false if the state became non-finite.
  template <int M, int N>
  bool integrate(const Problem& p, JointVec& qdot);
  template <int M, int N, bool Diag>  // Diag: H is diagonal
  bool integrate_h(const Problem& p, JointVec& qdot);
  template <int N>
  bool integrate_task(const Problem& p, int m, JointVec& qdot);

  PdnnParams params_;
  JointVec x_;
  TaskVec y_;
};

}  // namespace ikb
