// The orientation path of `trajectory.orientation:` (orientation.hpp): one axis, the `line`
// profile φ(t) = angle (1 − cos ωt)/2, ω = 2π/period.
#include "ikb/trajectories/orientation.hpp"

#include <Eigen/Geometry>
#include <cmath>
#include <numbers>

#include "vec3_param.hpp"

namespace ikb {

OrientationPath::OrientationPath(const ParamSet& p)
    : flange_frame_(p.text("frame") == "flange"), angle_(p.number("angle")),
      omega_(2 * std::numbers::pi / p.number("period")) {
  const Eigen::Vector3d a = vec3_param(p, "axis");
  const double largest = a.cwiseAbs().maxCoeff();
  if (!(largest > 0.0)) throw ParamError("axis", "must be a non-zero vector (the rotation axis), got [0, 0, 0]");
  axis_ = (a / largest).normalized();  // scaled first: no underflow for a tiny axis
}

void OrientationPath::angle_at(double t, double& phi, double& dphi, double& ddphi) const {
  if (t < 0) {
    phi = dphi = ddphi = 0;
    return;
  }
  const double c = std::cos(omega_ * t), s = std::sin(omega_ * t);
  phi = 0.5 * angle_ * (1 - c);
  dphi = 0.5 * angle_ * omega_ * s;
  ddphi = 0.5 * angle_ * omega_ * omega_ * c;
}

Eigen::Vector3d OrientationPath::world_axis(const Eigen::Matrix3d& R_start) const {
  return flange_frame_ ? Eigen::Vector3d(R_start * axis_) : axis_;
}

void OrientationPath::at(double t, const Eigen::Matrix3d& R_start, Eigen::Matrix3d& R, Eigen::Vector3d& omega,
                         Eigen::Vector3d& omega_dot) const {
  double phi = 0, dphi = 0, ddphi = 0;
  angle_at(t, phi, dphi, ddphi);
  const Eigen::Vector3d a = world_axis(R_start);
  R = Eigen::AngleAxisd(phi, a).toRotationMatrix() * R_start;
  omega = dphi * a;
  omega_dot = ddphi * a;
}

namespace {

ParamSpec required_number(ParamSpec s) {
  s.def.clear();
  s.required = true;
  return s;
}

}  // namespace

const std::vector<ParamSpec>& orientation_params() {
  static const std::vector<ParamSpec> specs{
      vector_param("axis", {}, 3, "", "rotation axis (non-zero; normalised), in `frame`"),
      choice_param("frame", "world", {"world", "flange"},
                   "frame of `axis`: the world, or the flange's orientation at the start"),
      required_number(number_param("angle", 0.0, "rad",
                                   "φ at period/2: the rotation away from the start orientation and back")),
      number_param("period", 8.0, "s", "duration of one rotation there and back", above(0.0))};
  return specs;
}

std::unique_ptr<OrientationPath> make_orientation(const ParamSet& params) {
  check_params(orientation_params(), params);
  return std::make_unique<OrientationPath>(params);
}

}  // namespace ikb
