// Start postures by inverse kinematics (placement.hpp, step 4) and the wrist path of each.
#include <Eigen/Dense>
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <numbers>

#include "ikb/place/placement.hpp"
#include "ikb/sim/robot_data.hpp"
#include "ikb/sim/robot_model.hpp"
#include "ikb/solvers/position_solver.hpp"
#include "ikb/trajectories/orientation.hpp"
#include "ikb/trajectories/trajectory.hpp"

namespace ikb::place_detail {
namespace {

constexpr double kInside = 0.05;     // a start posture keeps 5 % of each range from the limits
constexpr double kMinSigma = 0.05;   // m/rad: the smallest singular value of the position Jacobian
constexpr double kDistinct = 0.2;    // rad: postures differ by at least this in some joint
constexpr int kPool = 24;            // the most central solutions the start postures are taken from

// [lo, hi] shrunk by kInside of the range (unchanged for a joint without finite limits)
void inner_limits(const JointLimits& lim, JointVec& lo, JointVec& hi) {
  lo = lim.lower;
  hi = lim.upper;
  for (int j = 0; j < lo.size(); ++j)
    if (std::isfinite(lo(j)) && std::isfinite(hi(j))) {
      const double m = kInside * (hi(j) - lo(j));
      lo(j) += m, hi(j) -= m;
    }
}

// Damped least squares on the position from q, clamped to [lo, hi], with a null-space pull (gain
// `pull` per iteration) of
// the joints towards `mid` (redundant arms settle away from their limits); the final distance, m.
double reach_point(RobotData& data, int site, const Eigen::Vector3d& target, const JointVec& lo,
                   const JointVec& hi, const JointVec& mid, double pull, JointVec& q) {
  PositionJacobian J(3, q.size());
  double err = INFINITY;
  constexpr int kCentred = 300, kIterations = 450;  // the pull for the first 300, then the point alone
  for (int it = 0; it < kIterations; ++it) {
    data.set_positions(q);
    const Eigen::Vector3d e = target - data.site_position(site);
    err = e.norm();
    if (err < 1e-7 && it >= kCentred) break;
    data.site_jacobian(site, J);
    const Eigen::Matrix3d A = J * J.transpose() + 1e-4 * Eigen::Matrix3d::Identity();
    const JointVec centre = it < kCentred ? JointVec(pull * (mid - q)) : JointVec(JointVec::Zero(q.size()));
    JointVec dq = J.transpose() * A.ldlt().solve(e - J * centre) + centre;
    const double n = dq.norm();
    if (n > 0.3) dq *= 0.3 / n;
    q = (q + dq).cwiseMax(lo).cwiseMin(hi);
  }
  return err;
}

// How far q is from the middle of its ranges: Σ ((θᵢ − midᵢ)/rangeᵢ)², a joint without finite
// limits counted by its angle from 0 over 2π. The start postures are the solutions nearest to
// the middle (the "natural" posture a person would pick: every joint as far from both limits as
// the task allows), so that no joint starts near a limit it will have to leave.
double off_centre(const JointVec& q, const JointLimits& lim) {
  double sum = 0;
  for (int j = 0; j < q.size(); ++j) {
    const bool bounded = std::isfinite(lim.lower(j)) && std::isfinite(lim.upper(j));
    const double d = bounded ? (q(j) - 0.5 * (lim.lower(j) + lim.upper(j))) / (lim.upper(j) - lim.lower(j))
                             : std::remainder(q(j), 2 * std::numbers::pi) / (2 * std::numbers::pi);
    sum += d * d;
  }
  return sum;
}

// The kinetic energy a minimum-norm follower spends on one period of the path from q: θ̇ = J⁺(ṙ_d
// + kGain·(r_d − r)), Euler steps of kStep, mean of ½‖θ̇‖² (H = I; the paper's objective, eq. 5).
// The start posture from which the path costs the least is the one a minimum-kinetic-energy
// solver tracks best from (its Δr follows this cost closely). +∞ when the follower leaves the
// path by more than kLost (a limit or a singularity in the way).
double follow_cost(RobotData& data, int site, const Trajectory& path, const JointLimits& lim, JointVec q) {
  constexpr double kStep = 0.01, kGain = 10, kLost = 0.02;
  PositionJacobian J(3, q.size());
  const int steps = std::max(1, static_cast<int>(path.period() / kStep));
  double energy = 0;
  for (int i = 0; i < steps; ++i) {
    const double t = i * kStep;
    data.set_positions(q);
    const Eigen::Vector3d e = path.position(t) - data.site_position(site);
    if (i > steps / 10 && e.norm() > kLost) return INFINITY;  // after the start offset is closed
    data.site_jacobian(site, J);
    const Eigen::Matrix3d A = J * J.transpose() + 1e-6 * Eigen::Matrix3d::Identity();
    const JointVec dq = J.transpose() * A.ldlt().solve(path.velocity(t) + kGain * e);
    energy += 0.5 * dq.squaredNorm();
    q = (q + kStep * dq).cwiseMax(lim.lower).cwiseMin(lim.upper);
  }
  return energy / steps;
}

double sigma_min(const PositionJacobian& J) {
  return Eigen::JacobiSVD<Eigen::MatrixXd>(Eigen::MatrixXd(J)).singularValues().minCoeff();
}

}  // namespace

void find_postures(PlacedPath& path, const RobotModel& model, int site, const PlaceOptions& o) {
  const auto traj = make_trajectory(*find_trajectory(path.type), path.params);
  const Eigen::Vector3d r0 = traj->position(0);
  const ArmReach& reach = model.reach();
  const double offset = path.approach > 0 ? kStartOffset : 0.0;
  const Eigen::Vector3d target =
      reach.valid() ? Eigen::Vector3d(r0 + offset * (reach.nearest_shoulder(r0) - r0).normalized()) : r0;
  RobotData data(model);
  JointVec lo, hi;
  inner_limits(model.limits(), lo, hi);
  PositionJacobian J(3, model.dof());
  std::uint64_t rng = o.seed ^ 0x9e3779b97f4a7c15ULL;
  const JointVec mid = mid_range(model.limits().lower, model.limits().upper);
  // every solution of `attempts` descents; the kPool distinct ones nearest to the middle of the
  // ranges; for a tracking path, those ordered by follow_cost
  struct Solution {
    JointVec q;
    double off_centre;
  };
  std::vector<Solution> found;
  // a fixed search for up to 40 postures, so that the first postures do not depend on --postures
  const int attempts = o.attempts > 0 ? o.attempts : 30 * std::max(o.postures, 40);
  for (int a = 0; a < attempts; ++a) {
    JointVec q = mid;
    if (a > 0) random_posture(model.limits().lower, model.limits().upper, rng, q);
    q = q.cwiseMax(lo).cwiseMin(hi);
    if (reach_point(data, site, target, lo, hi, mid, a == 0 ? 0.1 : 0.02, q) > 1e-5) continue;
    data.set_positions(q);
    data.site_jacobian(site, J);
    if (sigma_min(J) < kMinSigma) continue;
    for (int j = 0; j < q.size(); ++j) q(j) = std::round(q(j) * 1e6) / 1e6;  // as written in YAML
    found.push_back({q, off_centre(q, model.limits())});
  }
  std::stable_sort(found.begin(), found.end(), [](const Solution& x, const Solution& y) { return x.off_centre < y.off_centre; });
  // the pool: the kPool (at least `postures`) most central distinct solutions
  std::vector<JointVec> pool;
  const int pool_size = std::max(o.postures, kPool);
  for (const Solution& s : found) {
    if (static_cast<int>(pool.size()) == pool_size) break;
    const bool distinct = std::all_of(pool.begin(), pool.end(), [&](const JointVec& p) {
      return (p - s.q).cwiseAbs().maxCoeff() > kDistinct;
    });
    if (distinct) pool.push_back(s.q);
  }
  // a tracking path: the cheapest to follow first (the pool's order breaks ties)
  if (path.family == PathFamily::tracking) {
    std::vector<std::pair<double, std::size_t>> cost;
    for (std::size_t i = 0; i < pool.size(); ++i) cost.emplace_back(follow_cost(data, site, *traj, model.limits(), pool[i]), i);
    std::stable_sort(cost.begin(), cost.end(), [](const auto& x, const auto& y) { return x.first < y.first; });
    std::vector<JointVec> ordered;
    for (const auto& c : cost) ordered.push_back(pool[c.second]);
    pool = std::move(ordered);
  }
  if (static_cast<int>(pool.size()) > o.postures) pool.resize(o.postures);
  path.postures = std::move(pool);
  if (static_cast<int>(path.postures.size()) < o.postures)
    path.note += std::string(path.note.empty() ? "" : "; ") + std::to_string(path.postures.size()) + " of " +
                 std::to_string(o.postures) + " start postures found in " + std::to_string(attempts) + " attempts";
}

// For each start posture at the held point: the wrist joint j (one of the last three) and the
// value v (0 or ±π, with v ± 0.5 rad inside its range) at which the 6 × n Jacobian is nearest to
// singular; the posture is moved to q_j = v + 0.5 rad, the flange held where it then is, and the
// flange turned by −1 rad about joint j's axis and back, so that the exact solution takes q_j
// through v to v − 0.5 and back: the wrist passes through its alignment twice.
void design_wrist(PlacedPath& path, const RobotModel& model, int site, const PlaceOptions& o) {
  find_postures(path, model, site, o);
  const JointLimits& lim = model.limits();
  RobotData data(model);
  const int n = model.dof();
  PositionJacobian Jp(3, n), Jr(3, n);
  std::vector<JointVec> kept;
  for (JointVec q : path.postures) {
    double best = INFINITY;
    int joint = -1;
    double value = 0;
    for (int j = std::max(0, n - 3); j < n; ++j)
      for (const double v : {0.0, std::numbers::pi, -std::numbers::pi}) {
        // the turn takes q_j from v + 0.5 through v to v − 0.5 and back: both inside the range
        if (v - 0.5 < lim.lower(j) || v + 0.5 > lim.upper(j)) continue;
        JointVec t = q;
        t(j) = v;
        data.set_positions(t);
        data.site_jacobian(site, Jp, Jr);
        Eigen::Matrix<double, 6, Eigen::Dynamic> J6(6, n);
        J6 << Jp, Jr;
        const double s = Eigen::JacobiSVD<Eigen::MatrixXd>(Eigen::MatrixXd(J6)).singularValues().minCoeff();
        if (s < best) best = s, joint = j, value = v;
      }
    if (joint < 0) continue;
    constexpr double kSide = 0.5;  // rad on each side of the alignment
    q(joint) = value + kSide;
    data.set_positions(q);
    data.site_jacobian(site, Jp, Jr);
    const Eigen::Vector3d p = data.site_position(site);
    const Eigen::Vector3d axis = Jr.col(joint).normalized();  // joint j's axis in the world
    ParamSet keys = path.params;
    keys.set_values("from", {p.x(), p.y(), p.z()});
    keys.set_values("to", {p.x(), p.y(), p.z()});
    ParamSet turn(orientation_params());
    turn.set_values("axis", {axis.x(), axis.y(), axis.z()});
    turn.set_text("frame", "world");
    turn.set_values("angle", {-2 * kSide});
    turn.set_values("period", {path.duration});
    kept.push_back(q);
    path.posture_params.push_back(keys);
    path.posture_orientation.push_back(turn);
  }
  if (kept.size() < path.postures.size())
    path.note += std::string(path.note.empty() ? "" : "; ") + std::to_string(path.postures.size() - kept.size()) +
                 " start postures dropped: no wrist joint has 0.5 rad of its range on both sides of an alignment (0 or ±π)";
  path.postures = kept;
}

}  // namespace ikb::place_detail
