// The paper's desired path, eq. 29: x = A sin(sin²kt), y = A cos(sin²kt), z = C + D sin 4kt,
// period π/k.
#include <cmath>
#include <numbers>

#include "ikb/trajectories/trajectory.hpp"

namespace ikb {
namespace {

class FigureEightPath final : public Trajectory {
 public:
  explicit FigureEightPath(const ParamSet& p)
      : A_(p.number("A")), C_(p.number("C")), D_(p.number("D")), k_(p.number("k")) {}

  // s = sin²(kt), ṡ = k sin 2kt, s̈ = 2k² cos 2kt. The multiple angles by the double-angle
  // formulas from sin kt, cos kt (two sin/cos evaluations per call instead of four; equal to
  // rounding, ~1e-16).
  void at(double t, Eigen::Vector3d& position, Eigen::Vector3d& velocity,
          Eigen::Vector3d& acceleration) const override {
    const double A = A_, C = C_, D = D_, k = k_;
    const double s1 = std::sin(k * t), c1 = std::cos(k * t);
    const double sin2 = 2 * s1 * c1, cos2 = (c1 - s1) * (c1 + s1);
    const double sin4 = 2 * sin2 * cos2, cos4 = (cos2 - sin2) * (cos2 + sin2);
    const double s = s1 * s1;
    const double sd = k * sin2;
    const double sdd = 2 * k * k * cos2;
    const double ss = std::sin(s), cs = std::cos(s);
    position = {A * ss, A * cs, C + D * sin4};  // eq. 29
    velocity = {A * cs * sd, -A * ss * sd, 4 * k * D * cos4};
    acceleration = {A * (cs * sdd - ss * sd * sd), -A * (ss * sdd + cs * sd * sd), -16 * k * k * D * sin4};
  }
  double period() const override { return std::numbers::pi / k_; }

 private:
  double A_, C_, D_, k_;
};

}  // namespace

const TrajectoryEntry& figure_eight_entry() {
  static const TrajectoryEntry entry{
      "figure_eight",
      "The paper's figure-eight, eq. 29: x = A sin(sin²kt), y = A cos(sin²kt), z = C + D sin 4kt; "
      "period π/k.",
      {number_param("A", 0.5, "m", "size of the figure in x and y (eq. 29)", above(0.0)),
       number_param("C", 0.6, "m", "height of its centre, z (eq. 29)"),
       number_param("D", 0.2, "m", "amplitude of the z oscillation (eq. 29)"),
       number_param("k", 0.4, "1/s", "rate; one cycle takes π/k (eq. 29)", above(0.0))},
      [](const ParamSet& p) -> std::unique_ptr<Trajectory> { return std::make_unique<FigureEightPath>(p); }};
  return entry;
}

}  // namespace ikb
