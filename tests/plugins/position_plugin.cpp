// A position solver as a plug-in (pose reaching): damped Newton on the pose error, clamped at
// the joint limits, no restarts. Built against the plug-in headers only, as an out-of-tree
// plug-in is: SerialChain, pose_error, ParamSet and number_param are the host's.
#include <Eigen/Cholesky>

#include "ikb/solvers/plugin.hpp"

namespace {

class PluginNewton final : public ikb::PositionSolver {
 public:
  explicit PluginNewton(double damping) : damping_(damping) {}
  std::string_view name() const override { return "plugin-newton"; }
  ikb::PoseOutcome solve(const ikb::PoseQuery& q, ikb::JointVec& theta) override {
    ikb::PoseOutcome out;
    theta = q.seed;
    while (out.iterations < q.max_iterations && ikb::PoseClock::now() < q.deadline) {
      const ikb::Frame f = q.chain->jacobian(theta, J_);
      const Eigen::Matrix<double, 6, 1> e = ikb::pose_error(f, q.target);
      if (q.tolerance.met(e)) {
        out.converged = true;
        break;
      }
      Eigen::Matrix<double, 6, 6> A = J_ * J_.transpose();
      A.diagonal().array() += damping_;
      theta = (theta + J_.transpose() * A.ldlt().solve(e)).cwiseMax(q.lower).cwiseMin(q.upper);
      ++out.iterations;
    }
    return out;
  }

 private:
  double damping_;
  ikb::PoseJacobian J_;
};

const ikb::PositionSolverEntry& newton_entry() {
  static const ikb::PositionSolverEntry e{
      .name = "plugin-newton",
      .description = "test plug-in: damped Newton on the pose error, clamped at the limits",
      .section = "",
      .params = {ikb::number_param("damping", 1e-6, "m^2", "damping added to J Jᵀ", ikb::at_least(0).at_most(1))},
      .make = [](const ikb::ParamSet& ps, const ikb::SolverContext&) -> std::unique_ptr<ikb::PositionSolver> {
        return std::make_unique<PluginNewton>(ps.number("damping"));
      }};
  return e;
}

void register_position(ikb::PluginRegistry& r) { r.add_position(newton_entry()); }

}  // namespace

IKBENCH_PLUGIN(register_position)
