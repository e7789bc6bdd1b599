// Back and forth along a segment: r_d = a + s(t) (b − a), s(t) = (1 − cos ωt)/2, ω = 2π/period:
// from a at t = 0 to b at period/2 and back, with zero velocity at both ends. Period = period.
#include <cmath>
#include <numbers>

#include "ikb/trajectories/trajectory.hpp"
#include "vec3_param.hpp"

namespace ikb {
namespace {

class Line final : public Trajectory {
 public:
  explicit Line(const ParamSet& p)
      : from_(vec3_param(p, "from")), delta_(vec3_param(p, "to") - from_), period_(p.number("period")),
        omega_(2 * std::numbers::pi / period_) {}

  void at(double t, Eigen::Vector3d& position, Eigen::Vector3d& velocity,
          Eigen::Vector3d& acceleration) const override {
    const double c = std::cos(omega_ * t), sn = std::sin(omega_ * t);
    position = from_ + 0.5 * (1 - c) * delta_;                  // s
    velocity = 0.5 * omega_ * sn * delta_;                      // ṡ = ω sin(ωt)/2
    acceleration = 0.5 * omega_ * omega_ * c * delta_;          // s̈ = ω² cos(ωt)/2
  }
  double period() const override { return period_; }

 private:
  Eigen::Vector3d from_, delta_;
  double period_, omega_;
};

}  // namespace

const TrajectoryEntry& line_entry() {
  static const TrajectoryEntry entry{
      "line",
      "Back and forth on a segment, from → to → from, with s(t) = (1 − cos(2πt/period))/2 (at rest "
      "at both ends); period = `period`.",
      {vector_param("from", {-0.2, 0.5, 0.6}, 3, "m", "start (and end) of each cycle, t = 0"),
       vector_param("to", {0.2, 0.5, 0.6}, 3, "m", "the far end, reached at t = period/2"),
       number_param("period", 8.0, "s", "duration of one cycle there and back", above(0.0))},
      [](const ParamSet& p) -> std::unique_ptr<Trajectory> { return std::make_unique<Line>(p); }};
  return entry;
}

}  // namespace ikb
