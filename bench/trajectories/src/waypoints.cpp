// Through given points at given times: a cubic spline per axis, C² at the interior knots and
// clamped to zero velocity at the first and last knot (a run starts and ends at rest), held at
// the last point (zero velocity and acceleration) after the last time, and at the first before 0.
// The knot second derivatives M_i solve, once at construction, the tridiagonal system
//   2h₀M₀ + h₀M₁ = 6(d₀ − 0),
//   h_{i−1}M_{i−1} + 2(h_{i−1} + h_i)M_i + h_iM_{i+1} = 6(d_i − d_{i−1}),   0 < i < N−1,
//   h_{N−2}M_{N−2} + 2h_{N−2}M_{N−1} = 6(0 − d_{N−2}),
// with h_i = t_{i+1} − t_i and d_i = (p_{i+1} − p_i)/h_i (Thomas algorithm: the matrix is
// strictly diagonally dominant). Period = the last time (the path is not periodic).
#include <algorithm>
#include <string>
#include <vector>

#include "ikb/trajectories/trajectory.hpp"

namespace ikb {
namespace {

class Waypoints final : public Trajectory {
 public:
  explicit Waypoints(const ParamSet& p) : times_(p.values("times")) {
    const auto& flat = p.values("points");
    const std::size_t n = flat.size() / 3;
    if (times_.size() != n)
      throw ParamError("times", "must have one time per point: " + std::to_string(n) + " points, " +
                                    std::to_string(times_.size()) + " times");
    if (times_[0] != 0.0) throw ParamError("times", "must start at 0, got " + number_text(times_[0]));
    for (std::size_t i = 1; i < n; ++i)
      if (!(times_[i] > times_[i - 1]))
        throw ParamError("times", "must increase strictly, got " + number_text(times_[i]) + " after " +
                                      number_text(times_[i - 1]));
    for (std::size_t i = 0; i < n; ++i) points_.emplace_back(flat[3 * i], flat[3 * i + 1], flat[3 * i + 2]);
    solve_moments();
  }

  void at(double t, Eigen::Vector3d& position, Eigen::Vector3d& velocity,
          Eigen::Vector3d& acceleration) const override {
    if (!(t >= 0.0 && t < times_.back())) {  // outside the spline (a NaN t too: never indexes out)
      position = t < 0.0 ? points_.front() : points_.back();
      velocity.setZero();
      acceleration.setZero();
      return;
    }
    // The interval [t_i, t_{i+1}) holding t (0 ≤ t < the last time here).
    const auto next = std::upper_bound(times_.begin(), times_.end(), t);
    const std::size_t i = static_cast<std::size_t>(next - times_.begin()) - 1;
    const double h = times_[i + 1] - times_[i], a = times_[i + 1] - t, b = t - times_[i];
    const Eigen::Vector3d &m0 = moments_[i], &m1 = moments_[i + 1];
    // S = M_i a³/6h + M_{i+1} b³/6h + (p_i/h − M_i h/6) a + (p_{i+1}/h − M_{i+1} h/6) b
    const Eigen::Vector3d c0 = points_[i] / h - m0 * (h / 6), c1 = points_[i + 1] / h - m1 * (h / 6);
    position = m0 * (a * a * a / (6 * h)) + m1 * (b * b * b / (6 * h)) + c0 * a + c1 * b;
    velocity = -m0 * (a * a / (2 * h)) + m1 * (b * b / (2 * h)) - c0 + c1;
    acceleration = m0 * (a / h) + m1 * (b / h);
  }
  double period() const override { return times_.back(); }
  bool periodic() const override { return false; }

 private:
  void solve_moments() {
    const std::size_t n = points_.size();
    std::vector<double> h(n - 1), sub(n), diag(n), sup(n), cp(n);
    std::vector<Eigen::Vector3d> d(n - 1), rhs(n);
    for (std::size_t i = 0; i + 1 < n; ++i) {
      h[i] = times_[i + 1] - times_[i];
      d[i] = (points_[i + 1] - points_[i]) / h[i];
    }
    for (std::size_t i = 0; i < n; ++i) {
      const double hl = i > 0 ? h[i - 1] : 0.0, hr = i + 1 < n ? h[i] : 0.0;
      sub[i] = hl, diag[i] = 2 * (hl + hr), sup[i] = hr;
      const Eigen::Vector3d dl = i > 0 ? d[i - 1] : Eigen::Vector3d::Zero();  // velocity 0 at both ends
      const Eigen::Vector3d dr = i + 1 < n ? d[i] : Eigen::Vector3d::Zero();
      rhs[i] = 6 * (dr - dl);
    }
    // Thomas algorithm: forward elimination, then back substitution.
    cp[0] = sup[0] / diag[0];
    rhs[0] /= diag[0];
    for (std::size_t i = 1; i < n; ++i) {
      const double w = diag[i] - sub[i] * cp[i - 1];
      cp[i] = sup[i] / w;
      rhs[i] = (rhs[i] - sub[i] * rhs[i - 1]) / w;
    }
    moments_ = rhs;
    for (std::size_t i = n - 1; i-- > 0;) moments_[i] = rhs[i] - cp[i] * moments_[i + 1];
  }

  std::vector<double> times_;
  std::vector<Eigen::Vector3d> points_, moments_;
};

}  // namespace

const TrajectoryEntry& waypoints_entry() {
  static const TrajectoryEntry entry{
      "waypoints",
      "Through `points` at `times`: a cubic spline, C² at the interior points, at rest at the first "
      "and last point, held at the last point after the last time; period = the last time (not "
      "periodic).",
      {points_param("points", 2, "m", "the points [x, y, z] to pass through, in order"),
       vector_param("times", {}, -1, "s", "time of each point: one per point, the first 0, increasing strictly", at_least(0.0))},
      [](const ParamSet& p) -> std::unique_ptr<Trajectory> { return std::make_unique<Waypoints>(p); }};
  return entry;
}

}  // namespace ikb
