// A 3-D Lissajous figure: x_i = c_i + a_i sin(ω_i t + φ_i), i = x, y, z.
// Period: only the moving axes count (a_i > 0 and ω_i > 0). If some m = 1..1000 makes every
// m ω_i / ω_min an integer (to 1e-9 relative), the figure closes after T = 2π m / ω_min (the
// smallest such m: the common period); else it is not periodic and period() is the slowest
// moving axis' cycle 2π/ω_min. With no moving axis (a point), 2π / the smallest ω_i > 0.
#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "ikb/trajectories/trajectory.hpp"
#include "vec3_param.hpp"

namespace ikb {
namespace {

constexpr int kMaxCycles = 1000;     // the largest m searched
constexpr double kRatioTol = 1e-9;  // relative tolerance of "m ω_i / ω_min is an integer"

class Lissajous final : public Trajectory {
 public:
  explicit Lissajous(const ParamSet& p)
      : center_(vec3_param(p, "center")), amplitude_(vec3_param(p, "amplitude")),
        omega_(vec3_param(p, "frequency")), phase_(vec3_param(p, "phase")) {
    if (!(omega_.maxCoeff() > 0.0)) throw ParamError("frequency", "must have at least one entry > 0, got [0, 0, 0]");
    constexpr double inf = std::numeric_limits<double>::infinity();
    double slowest_moving = inf, slowest = inf;
    for (int i = 0; i < 3; ++i) {
      if (omega_[i] > 0.0) slowest = std::min(slowest, omega_[i]);
      if (omega_[i] > 0.0 && amplitude_[i] > 0.0) slowest_moving = std::min(slowest_moving, omega_[i]);
    }
    if (slowest_moving == inf) {
      period_ = 2 * std::numbers::pi / slowest;
      return;
    }
    period_ = 2 * std::numbers::pi / slowest_moving;
    periodic_ = false;
    for (int m = 1; m <= kMaxCycles && !periodic_; ++m) {
      periodic_ = true;
      for (int i = 0; i < 3; ++i) {
        if (!(omega_[i] > 0.0 && amplitude_[i] > 0.0)) continue;
        const double cycles = m * omega_[i] / slowest_moving;
        if (std::abs(cycles - std::round(cycles)) > kRatioTol * cycles) periodic_ = false;
      }
      if (periodic_) period_ *= m;
    }
  }

  void at(double t, Eigen::Vector3d& position, Eigen::Vector3d& velocity,
          Eigen::Vector3d& acceleration) const override {
    for (int i = 0; i < 3; ++i) {
      const double th = omega_[i] * t + phase_[i];
      const double s = std::sin(th), c = std::cos(th);
      position[i] = center_[i] + amplitude_[i] * s;
      velocity[i] = amplitude_[i] * omega_[i] * c;
      acceleration[i] = -amplitude_[i] * omega_[i] * omega_[i] * s;
    }
  }
  double period() const override { return period_; }
  bool periodic() const override { return periodic_; }

 private:
  Eigen::Vector3d center_, amplitude_, omega_, phase_;
  double period_ = 0.0;
  bool periodic_ = true;
};

}  // namespace

const TrajectoryEntry& lissajous_entry() {
  static const TrajectoryEntry entry{
      "lissajous",
      "A 3-D Lissajous figure, x_i = center_i + amplitude_i sin(frequency_i t + phase_i). Period: "
      "the common period 2π m/ω_min of the moving axes (amplitude and frequency > 0) when every "
      "m ω_i/ω_min is an integer for some m ≤ 1000 (to 1e-9 relative); else not periodic, and "
      "2π/ω_min of the slowest moving axis.",
      {vector_param("center", {0.0, 0.5, 0.6}, 3, "m", "center of the figure"),
       vector_param("amplitude", {0.2, 0.0, 0.1}, 3, "m", "amplitude per axis", at_least(0.0)),
       vector_param("frequency", {0.4, 0.0, 0.8}, 3, "rad/s", "angular frequency per axis (at least one > 0)", at_least(0.0)),
       vector_param("phase", {0.0, 0.0, 0.0}, 3, "rad", "phase per axis at t = 0")},
      [](const ParamSet& p) -> std::unique_ptr<Trajectory> { return std::make_unique<Lissajous>(p); }};
  return entry;
}

}  // namespace ikb
