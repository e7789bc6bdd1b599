// The dexterous region (placement.hpp, step 2) and place_robot, which runs the steps in order.
#include <Eigen/Dense>
#include <algorithm>
#include <cmath>

#include "ikb/place/placement.hpp"
#include "ikb/sim/robot_data.hpp"
#include "ikb/sim/robot_model.hpp"
#include "ikb/solvers/position_solver.hpp"
#include "ikb/trajectories/trajectory.hpp"

namespace ikb {

const char* to_string(PathFamily f) {
  switch (f) {
    case PathFamily::tracking: return "tracking";
    case PathFamily::stretch: return "stretch";
    case PathFamily::wrist: return "wrist";
  }
  return "tracking";
}

namespace place_detail {

DexterousRegion sample_region(const RobotModel& model, int site, const PlaceOptions& o) {
  const JointLimits& lim = model.limits();
  RobotData data(model);
  PositionJacobian J(3, model.dof());
  std::uint64_t rng = o.seed;
  struct Sample {
    Eigen::Vector3d p;
    double manipulability;
  };
  std::vector<Sample> kept;
  std::vector<double> all;
  JointVec q;
  for (int i = 0; i < o.samples; ++i) {
    random_posture(lim.lower, lim.upper, rng, q);
    data.set_positions(q);
    data.site_jacobian(site, J);
    const double w = std::sqrt(std::max(0.0, (J * J.transpose()).determinant()));
    all.push_back(w);
    double margin = INFINITY;  // the joints' distance to their limits, as a fraction of the range
    for (int j = 0; j < q.size(); ++j)
      if (std::isfinite(lim.lower(j)) && std::isfinite(lim.upper(j)))
        margin = std::min(margin, std::min(q(j) - lim.lower(j), lim.upper(j) - q(j)) / (lim.upper(j) - lim.lower(j)));
    const Eigen::Vector3d p = data.site_position(site);
    if (margin >= 0.1 && p.z() >= kFloor) kept.push_back({p, w});
  }
  DexterousRegion r;
  r.sampled = o.samples;
  if (all.empty()) return r;
  std::nth_element(all.begin(), all.begin() + static_cast<std::ptrdiff_t>(all.size() / 2), all.end());
  const double median = all[all.size() / 2];
  r.lower = Eigen::Vector3d::Constant(INFINITY);
  r.upper = -r.lower;
  for (const Sample& s : kept) {
    if (s.manipulability < 0.5 * median) continue;
    r.points.push_back(s.p);
    r.center += s.p;
    r.lower = r.lower.cwiseMin(s.p);
    r.upper = r.upper.cwiseMax(s.p);
  }
  if (!r.points.empty()) r.center /= static_cast<double>(r.points.size());
  return r;
}

void move_with_shoulder(PlacedPath& path, const ArmReach& reach) {
  const Eigen::Vector3d shift = reach.shoulder - kDrawnShoulder;
  if (!shift.allFinite() || shift.norm() < 1e-9) return;
  const Eigen::Vector3d c = bounding_box_center(*make_trajectory(*find_trajectory(path.type), path.params)) + shift;
  path.params.set_values("center", {c.x(), c.y(), c.z()});
}

}  // namespace place_detail

Placement place_robot(const RobotModel& model, const std::string& site, const PlaceOptions& options,
                      const std::string& robot_label) {
  Placement out;
  out.robot = robot_label;
  out.site = site;
  out.options = options;
  out.reach = model.reach();
  const int id = model.site_id(site);
  out.region = place_detail::sample_region(model, id, options);
  out.paths = standard_paths();
  Eigen::Vector3d anchor = Eigen::Vector3d::Constant(NAN);  // the first tracking path's r_d(0)
  for (PlacedPath& path : out.paths) {
    if (path.family == PathFamily::tracking) place_detail::move_with_shoulder(path, out.reach);
    place_detail::fit_path(path, out.reach, out.region, anchor);
    if (path.family == PathFamily::tracking && !anchor.allFinite())
      anchor = make_trajectory(*find_trajectory(path.type), path.params)->position(0);
    if (!std::isfinite(path.margin)) continue;  // nothing to place it in
    if (path.family == PathFamily::wrist) place_detail::design_wrist(path, model, id, options);
    else place_detail::find_postures(path, model, id, options);
  }
  return out;
}

}  // namespace ikb
