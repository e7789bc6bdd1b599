// my-wpinv: the weighted pseudo-inverse θ̇ = W⁻¹Jᵀ(JW⁻¹Jᵀ)⁻¹ṙ, the θ̇ of least ½θ̇ᵀWθ̇ with
// Jθ̇ = ṙ. W = H (the problem's kinetic-energy weight, eq. 5: the paper's QP without its
// bounds) or W = I (the minimum-norm solution, eq. 2). With H = LLᵀ and θ̇ = L⁻ᵀy the problem
// becomes min |y|² s.t. (JL⁻ᵀ)y = ṙ: y = (JL⁻ᵀ)⁺ṙ by an SVD that cuts singular values below
// rank_tol · σ_max, so θ̇ stays bounded where J loses rank. Fixed-size Eigen storage: solve()
// allocates nothing. It ignores ξ±: the runner clamps θ at the joint limits for it.
#include <Eigen/Cholesky>
#include <Eigen/SVD>

#include <memory>

#include "ikb/solvers/plugin.hpp"

namespace {

class WeightedPinv final : public ikb::Solver {
 public:
  WeightedPinv(bool kinetic, double rank_tol) : kinetic_(kinetic), rank_tol_(rank_tol) {}
  std::string_view name() const override { return "my-wpinv"; }

  ikb::StepResult solve(const ikb::Problem& p, ikb::JointVec& qdot) override {
    ikb::TaskJacobian Js = p.J;  // J L⁻ᵀ
    if (kinetic_) {
      llt_.compute(p.H);
      if (llt_.info() != Eigen::Success) return fail(p, qdot);  // H not positive definite
      Js = llt_.matrixL().solve(p.J.transpose()).transpose();
    }
    svd_.compute(Js, Eigen::ComputeFullU | Eigen::ComputeFullV);
    svd_.setThreshold(rank_tol_);
    qdot = svd_.solve(p.rdot);
    if (kinetic_) qdot = llt_.matrixU().solve(qdot);
    if (!qdot.allFinite()) return fail(p, qdot);
    return {svd_.rank() < p.task_dim() ? ikb::Status::degraded : ikb::Status::ok, 1};
  }

 private:
  static ikb::StepResult fail(const ikb::Problem& p, ikb::JointVec& qdot) {
    qdot.setZero(p.dof());
    return {ikb::Status::diverged, 1};
  }
  bool kinetic_;
  double rank_tol_;
  Eigen::LLT<ikb::JointMat> llt_;
  Eigen::JacobiSVD<ikb::TaskJacobian> svd_;
};

const ikb::SolverEntry& my_wpinv_entry() {
  static const ikb::SolverEntry e{
      .name = "my-wpinv",
      .description = "weighted pseudo-inverse W⁻¹Jᵀ(JW⁻¹Jᵀ)⁻¹ṙ, W = H or I, clamped at the limits (plug-in example)",
      .takes_bounds = false, .kind = ikb::SolverKind::exact, .solves_qp = false,
      .params = {ikb::boolean_param("kinetic", true, "W = H (least kinetic energy, eq. 5) if true, else W = I (eq. 2)"),
                 ikb::number_param("rank_tol", 1e-6, "", "singular values of JL⁻ᵀ below rank_tol · σ_max are cut",
                                   ikb::above(0).below(1))},
      .make = [](const ikb::ParamSet& ps, const ikb::SolverContext&) -> std::unique_ptr<ikb::Solver> {
        return std::make_unique<WeightedPinv>(ps.boolean("kinetic"), ps.number("rank_tol"));
      }};
  return e;
}

void register_solvers(ikb::PluginRegistry& registry) { registry.add(my_wpinv_entry()); }

}  // namespace

IKBENCH_PLUGIN(register_solvers)
