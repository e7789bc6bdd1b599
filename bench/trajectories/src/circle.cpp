// A circle: r_d = c + ρ (cos θ u + sin θ v), θ = ω t + φ, in the plane through c normal to n.
// The in-plane basis is fixed by n alone: u is the world axis least aligned with n̂ (the smallest
// |n̂_i|, the first on a tie) projected onto the plane and normalised, v = n̂ × u; so (u, v, n̂)
// is right-handed, ω > 0 turns counter-clockwise seen from the tip of n̂, and n = z gives u = x,
// v = y; n = x gives u = y, v = z. Period 2π/|ω|.
#include <Eigen/Geometry>  // cross
#include <cmath>
#include <numbers>

#include "ikb/trajectories/trajectory.hpp"
#include "vec3_param.hpp"

namespace ikb {
namespace {

class Circle final : public Trajectory {
 public:
  explicit Circle(const ParamSet& p)
      : center_(vec3_param(p, "center")), radius_(p.number("radius")), rate_(p.number("rate")),
        phase_(p.number("phase")) {
    const Eigen::Vector3d n = vec3_param(p, "normal");
    const double largest = n.cwiseAbs().maxCoeff();
    if (!(largest > 0.0)) throw ParamError("normal", "must be a non-zero vector, got [0, 0, 0]");
    if (rate_ == 0.0) throw ParamError("rate", "must be non-zero (rad/s), got 0");
    const Eigen::Vector3d nh = (n / largest).normalized();  // scaled first: no underflow for tiny n
    Eigen::Index axis = 0;
    nh.cwiseAbs().minCoeff(&axis);  // the first index of the smallest |n̂_i|
    const Eigen::Vector3d e = Eigen::Vector3d::Unit(axis);
    u_ = (e - e.dot(nh) * nh).normalized();
    v_ = nh.cross(u_);
  }

  void at(double t, Eigen::Vector3d& position, Eigen::Vector3d& velocity,
          Eigen::Vector3d& acceleration) const override {
    const double th = rate_ * t + phase_;
    const Eigen::Vector3d radial = std::cos(th) * u_ + std::sin(th) * v_;
    const Eigen::Vector3d tangent = -std::sin(th) * u_ + std::cos(th) * v_;
    position = center_ + radius_ * radial;
    velocity = radius_ * rate_ * tangent;
    acceleration = -radius_ * rate_ * rate_ * radial;
  }
  double period() const override { return 2 * std::numbers::pi / std::abs(rate_); }

 private:
  Eigen::Vector3d center_, u_, v_;
  double radius_, rate_, phase_;
};

}  // namespace

const TrajectoryEntry& circle_entry() {
  static const TrajectoryEntry entry{
      "circle",
      "A circle of the given radius about `center` in the plane normal to `normal`, at a constant "
      "angular rate; period 2π/|rate|. In-plane axes: u = the world axis least aligned with the "
      "normal n (first on a tie), projected onto the plane; v = n × u; θ = rate·t + phase is "
      "measured from u towards v (n = z: u = x, v = y).",
      {vector_param("center", {0.0, 0.5, 0.6}, 3, "m", "center of the circle"),
       number_param("radius", 0.1, "m", "radius", above(0.0)),
       vector_param("normal", {0.0, 0.0, 1.0}, 3, "", "normal of the plane (non-zero; normalised)"),
       number_param("rate", 0.5, "rad/s", "angular rate dθ/dt, non-zero; negative turns clockwise about the normal"),
       number_param("phase", 0.0, "rad", "θ at t = 0")},
      [](const ParamSet& p) -> std::unique_ptr<Trajectory> { return std::make_unique<Circle>(p); }};
  return entry;
}

}  // namespace ikb
