// Placement, the keys every trajectory type takes: `center`, `scale` and `rotation` move, size and
// turn the type's path as a rigid body (ikbench place writes them): r = c + s·R·(r₀ − b₀), with r₀
// the type's own path, b₀ the midpoint of its bounding box over one period, c = `center` (b₀ if
// not given), s = `scale` and R = Rot(`rotation`) (a rotation vector: axis × angle, rad).
// Velocities and accelerations follow: ṙ = s·R·ṙ₀, r̈ = s·R·r̈₀.
#include "placement.hpp"

#include <Eigen/Geometry>
#include <algorithm>

#include "vec3_param.hpp"

namespace ikb {
namespace {

class PlacedPath final : public Trajectory {
 public:
  PlacedPath(std::unique_ptr<Trajectory> inner, const Eigen::Vector3d& from, const Eigen::Vector3d& to,
             const ParamSet& p)
      : inner_(std::move(inner)), from_(from), to_(to), scale_(p.number("scale")) {
    const Eigen::Vector3d w = vec3_param(p, "rotation");
    const double angle = w.norm();
    rotation_ = angle > 0 ? Eigen::AngleAxisd(angle, w / angle).toRotationMatrix() : Eigen::Matrix3d::Identity();
    map_ = scale_ * rotation_;
  }
  void at(double t, Eigen::Vector3d& position, Eigen::Vector3d& velocity,
          Eigen::Vector3d& acceleration) const override {
    inner_->at(t, position, velocity, acceleration);
    position = to_ + map_ * (position - from_);
    velocity = map_ * velocity;
    acceleration = map_ * acceleration;
  }
  double period() const override { return inner_->period(); }
  bool periodic() const override { return inner_->periodic(); }

 private:
  std::unique_ptr<Trajectory> inner_;
  Eigen::Vector3d from_, to_;
  double scale_;
  Eigen::Matrix3d rotation_, map_;
};

}  // namespace

const std::vector<ParamSpec>& placement_params() {
  static const std::vector<ParamSpec> specs = [] {
    ParamSpec center = vector_param("center", {}, 3, "m",
                                    "where the midpoint of the path's bounding box (over one period) is put; "
                                    "default: where the type's own keys put it");
    center.required = false;  // optional: absent means "not moved"
    return std::vector<ParamSpec>{
        center,
        number_param("scale", 1.0, "", "size factor about that midpoint (positions, speeds and accelerations)",
                     above(0.0)),
        vector_param("rotation", {0.0, 0.0, 0.0}, 3, "rad",
                     "rotation of the path about that midpoint, as a rotation vector (unit axis × angle; "
                     "[0, 0, 1.57] turns it a quarter turn about the world z axis)")};
  }();
  return specs;
}

Eigen::Vector3d bounding_box_center(const Trajectory& path) {
  constexpr int kSamples = 4096;
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(INFINITY), hi = -lo;
  for (int i = 0; i <= kSamples; ++i) {
    const Eigen::Vector3d p = path.position(path.period() * i / kSamples);
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  return 0.5 * (lo + hi);
}

std::unique_ptr<Trajectory> place_trajectory(std::unique_ptr<Trajectory> path, const ParamSet& p, bool own_center) {
  if (own_center) {  // the type's `center` is its bounding box's midpoint already (circle, lissajous)
    if (!p.given("scale") && !p.given("rotation")) return path;
    const Eigen::Vector3d c = vec3_param(p, "center");
    return std::make_unique<PlacedPath>(std::move(path), c, c, p);
  }
  if (!p.given("center") && !p.given("scale") && !p.given("rotation")) return path;
  const Eigen::Vector3d box = bounding_box_center(*path);
  return std::make_unique<PlacedPath>(std::move(path), box, p.given("center") ? vec3_param(p, "center") : box, p);
}

}  // namespace ikb
