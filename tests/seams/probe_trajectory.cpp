// A throw-away trajectory type for the seam test: a vertical line traced back and forth as a
// cosine, r_d = c + a (1 − cos ωt)/2 ẑ. Registered by one line of the type list (probe_list.hpp).
#include <cmath>
#include <numbers>

#include "ikb/trajectories/trajectory.hpp"

namespace ikb {
namespace {

class ProbeBob final : public Trajectory {
 public:
  explicit ProbeBob(const ParamSet& p) : amplitude_(p.number("amplitude")), rate_(p.number("rate")) {}
  void at(double t, Eigen::Vector3d& position, Eigen::Vector3d& velocity,
          Eigen::Vector3d& acceleration) const override {
    const double c = std::cos(rate_ * t), s = std::sin(rate_ * t);
    position = Eigen::Vector3d(0, 0.5, 0.6 + 0.5 * amplitude_ * (1 - c));
    velocity = Eigen::Vector3d(0, 0, 0.5 * amplitude_ * rate_ * s);
    acceleration = Eigen::Vector3d(0, 0, 0.5 * amplitude_ * rate_ * rate_ * c);
  }
  double period() const override { return 2 * std::numbers::pi / rate_; }

 private:
  double amplitude_, rate_;
};

}  // namespace

const TrajectoryEntry& probe_bob_entry() {
  static const TrajectoryEntry entry{
      .type = "probe_bob",
      .description = "seam test only: up and down along z as a cosine",
      .params = {number_param("amplitude", 0.05, "m", "travel along z", above(0)),
                 number_param("rate", 1.0, "rad/s", "ω", above(0))},
      .make = [](const ParamSet& p) -> std::unique_ptr<Trajectory> { return std::make_unique<ProbeBob>(p); }};
  return entry;
}

}  // namespace ikb
