// The contract's problems: what the runner's step builder would make on the paper's arm.
#include <cmath>
#include <Eigen/Dense>

#include "ikb/contract/contract.hpp"
#include "ikb/core/bounds.hpp"
#include "ikb/core/error.hpp"
#include "ikb/sim/model_cache.hpp"

namespace ikb::contract {

RobotProblems::RobotProblems(const std::string& scene)
    : shared_(shared_model(scene)), model_(*shared_), data_(model_), ee_(model_.site_id("ee")) {}

Problem RobotProblems::at(const JointVec& theta, const Eigen::Vector3d& v, bool pose, const Eigen::Vector3d& w) {
  const int n = dof(), m = pose ? 6 : 3;
  data_.set_positions(theta);
  PositionJacobian Jp, Jr;
  data_.site_jacobian(ee_, Jp, Jr);
  Problem p(n, m);
  p.J.topRows<3>() = Jp;
  p.rdot.head<3>() = v;
  if (pose) {
    p.J.bottomRows<3>() = Jr;
    p.rdot.tail<3>() = w;
  }
  if (n == 7) p.H = (JointVec(n) << 1, 1, 1, 1, 0.1, 0.1, 0.1).finished().asDiagonal();  // eq. 5, the paper's
  else p.H.setIdentity();
  p.theta = theta;
  p.q_lower = model_.limits().lower;
  p.q_upper = model_.limits().upper;
  velocity_bounds(theta, model_.limits(), 25.0, p.lower, p.upper);  // eq. 10, μ_p = 25 /s
  return p;
}

double RobotProblems::span(int i) const {
  const double upper = model_.limits().upper(i);
  return std::isfinite(upper) ? upper : M_PI;  // a continuous joint: one turn
}

JointVec RobotProblems::regular_posture(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(-0.7, 0.7);
  for (;;) {
    JointVec q(dof());
    for (int i = 0; i < dof(); ++i) q(i) = u(rng) * span(i);
    const Problem p = at(q, Eigen::Vector3d::Zero());
    Eigen::JacobiSVD<Eigen::MatrixXd> svd{Eigen::MatrixXd(p.J)};
    if (svd.singularValues().minCoeff() > 0.15) return q;
  }
}

JointVec RobotProblems::any_posture(std::mt19937_64& rng) const {
  std::uniform_real_distribution<double> u(-0.99, 0.99);
  JointVec q(dof());
  for (int i = 0; i < dof(); ++i) q(i) = u(rng) * span(i);
  return q;
}

Problem RobotProblems::draw(std::mt19937_64& rng, bool regular, double v_scale, bool pose, double w_scale) {
  const JointVec q = regular ? regular_posture(rng) : any_posture(rng);
  const Eigen::Vector3d v = v_scale * gaussian3(rng);
  const Eigen::Vector3d w = pose ? Eigen::Vector3d(w_scale * gaussian3(rng)) : Eigen::Vector3d::Zero();
  return at(q, v, pose, w);
}

Eigen::Vector3d gaussian3(std::mt19937_64& rng) {
  std::normal_distribution<double> n(0.0, 1.0);
  const double x = n(rng), y = n(rng), z = n(rng);  // sequenced: the same draws on every compiler
  return {x, y, z};
}

}  // namespace ikb::contract
