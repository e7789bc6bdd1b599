// Fitting a standard path into the dexterous region (placement.hpp, step 3).
#include <algorithm>
#include <cstdint>
#include <unordered_map>
#include <cmath>
#include <numbers>

#include "ikb/place/placement.hpp"
#include "ikb/trajectories/trajectory.hpp"

namespace ikb::place_detail {
namespace {

constexpr int kPathSamples = 120;   // points of a path tested
constexpr int kCandidates = 48;     // center candidates (the deepest region points)
constexpr double kScales[] = {1.0, 0.8, 0.64, 0.512, 0.41, 0.328, 0.262, 0.21};

// The dexterous samples hashed into cubic cells, for the distance to the nearest one.
class PointGrid {
 public:
  PointGrid(const std::vector<Eigen::Vector3d>& points, double cell) : cell_(cell) {
    for (const auto& p : points) cells_[key(index(p))].push_back(p);
  }
  // The distance from p to the nearest sample, or `limit` if none is nearer than that.
  double nearest(const Eigen::Vector3d& p, double limit) const {
    const Eigen::Vector3i c = index(p);
    const int reach = static_cast<int>(std::ceil(limit / cell_));
    double best = limit * limit;
    for (int i = -reach; i <= reach; ++i)
      for (int j = -reach; j <= reach; ++j)
        for (int k = -reach; k <= reach; ++k) {
          const auto it = cells_.find(key(c + Eigen::Vector3i(i, j, k)));
          if (it == cells_.end()) continue;
          for (const auto& q : it->second) best = std::min(best, (q - p).squaredNorm());
        }
    return std::sqrt(best);
  }

 private:
  Eigen::Vector3i index(const Eigen::Vector3d& p) const { return (p / cell_).array().floor().cast<int>(); }
  static std::int64_t key(const Eigen::Vector3i& c) {
    return (static_cast<std::int64_t>(c.x() & 0x1fffff) << 42) | (static_cast<std::int64_t>(c.y() & 0x1fffff) << 21) |
           static_cast<std::int64_t>(c.z() & 0x1fffff);
  }
  double cell_;
  std::unordered_map<std::int64_t, std::vector<Eigen::Vector3d>> cells_;
};

// How far p is inside the region, m (< 0: outside): the smallest slack of the rules of step 3.
struct Slack {
  const ArmReach& reach;
  const PointGrid& grid;  // the dexterous samples
  double R;

  double shell(const Eigen::Vector3d& p) const {
    const double d = reach.shoulder_distance(p);
    return std::min({(R - 0.15 * R) - d, d - 0.3 * R, reach.radial(p).norm() - 0.15 * R, p.z() - kFloor});
  }
  double operator()(const Eigen::Vector3d& p) const {
    const double near = 0.12 * R;
    return std::min(shell(p), near - grid.nearest(p, 2 * near));
  }
};

double path_slack(const Trajectory& t, double duration, const Slack& slack) {
  double worst = INFINITY;
  for (int i = 0; i <= kPathSamples && worst > -1; ++i) worst = std::min(worst, slack(t.position(duration * i / kPathSamples)));
  return worst;
}

// The yaw that turns a path drawn facing +y to face away from joint 1's axis at c.
double facing_yaw(const ArmReach& reach, const Eigen::Vector3d& c) {
  const Eigen::Vector3d d = c - reach.axis_point;
  return std::atan2(d.y(), d.x()) - std::numbers::pi / 2;
}

// Along the ray from the shoulder's arc through `from`, the point where beyond() = target.
Eigen::Vector3d on_ray(const ArmReach& reach, const Eigen::Vector3d& from, double target) {
  const Eigen::Vector3d u = (from - reach.nearest_shoulder(from)).normalized();
  double lo = 0, hi = 4 * reach.radius;
  for (int i = 0; i < 200; ++i) {
    const double mid = 0.5 * (lo + hi);
    (reach.beyond(from + mid * u) < target ? lo : hi) = mid;
  }
  return from + 0.5 * (lo + hi) * u;
}

}  // namespace

void fit_path(PlacedPath& path, const ArmReach& reach, const DexterousRegion& region, const Eigen::Vector3d& anchor) {
  if (!reach.valid() || region.points.empty()) {
    path.note = "no reach or no dexterous region: nothing to place it in";
    path.margin = -INFINITY;
    return;
  }
  const PointGrid grid(region.points, 0.06 * reach.radius);
  const Slack slack{reach, grid, reach.radius};
  // the candidates: the region's points deepest inside the shell
  std::vector<std::pair<double, Eigen::Vector3d>> deep;
  for (const auto& p : region.points) deep.emplace_back(slack.shell(p), p);
  std::sort(deep.begin(), deep.end(), [](const auto& a, const auto& b) { return a.first > b.first; });
  if (deep.size() > kCandidates) deep.resize(kCandidates);
  const Eigen::Vector3d from = anchor.allFinite() ? anchor : deep.front().second;

  const TrajectoryEntry& entry = *find_trajectory(path.type);
  if (path.family != PathFamily::tracking) {
    // stretch: from the anchor along the ray from the shoulder's arc, to 5 cm beyond the reach
    // (reach) or 0.1 mm inside it (elbow); wrist: the flange held at the anchor
    const Eigen::Vector3d to = path.name == "reach"   ? on_ray(reach, from, 0.05)
                               : path.name == "elbow" ? on_ray(reach, from, -1e-4)
                                                      : from;
    path.params.set_values("from", {from.x(), from.y(), from.z()});
    path.params.set_values("to", {to.x(), to.y(), to.z()});
    path.margin = slack.shell(from);
    return;
  }
  // the path stays where its own keys put it if it fits there
  const double standard = path_slack(*make_trajectory(entry, path.params), path.duration, slack);
  if (standard >= 0) {
    path.margin = standard;
    path.scale = 1;
    return;
  }
  double best = -INFINITY;
  ParamSet best_params = path.params;
  for (const double scale : kScales) {
    for (const auto& [depth, c] : deep) {
      ParamSet p = path.params;
      p.set_values("center", {c.x(), c.y(), c.z()});
      p.set_values("scale", {scale});
      p.set_values("rotation", {0, 0, facing_yaw(reach, c)});
      const double s = path_slack(*make_trajectory(entry, p), path.duration, slack);
      if (s > best) best = s, best_params = p, path.scale = scale;
    }
    if (best >= 0) break;
  }
  path.params = best_params;
  path.margin = best;
  if (best < 0)
    path.note = "does not fit the dexterous region even at scale " + number_text(kScales[std::size(kScales) - 1]) +
                " (worst point " + number_text(-best) + " m outside); placed where it fits best";
}

}  // namespace ikb::place_detail
