// The standard paths of `ikbench bench` in their standard size, before placement. The tracking
// paths are drawn facing +y (the side of the robot the paper's figure-eight lies on); fit_path
// moves, sizes and turns them. The stretch paths (reach, elbow) and the wrist path are built on
// the region by fit_path and design_wrist.
#include <numbers>

#include "ikb/place/placement.hpp"
#include "ikb/trajectories/orientation.hpp"
#include "ikb/trajectories/trajectory.hpp"

namespace ikb {
namespace {

PlacedPath path(std::string name, PathFamily family, std::string type, double periods,
                std::initializer_list<std::pair<const char*, std::vector<double>>> keys) {
  PlacedPath p;
  p.name = std::move(name);
  p.family = family;
  p.type = std::move(type);
  p.params = ParamSet(find_trajectory(p.type)->params);
  for (const auto& [key, value] : keys) p.params.set_values(key, value);
  p.duration = periods * make_trajectory(*find_trajectory(p.type), p.params)->period();
  return p;
}

}  // namespace

std::vector<PlacedPath> standard_paths() {
  std::vector<PlacedPath> out;
  // the paper's figure-eight (eq. 29) with its A, C, D and k, for the paper's T = 60 s
  out.push_back(path("figure_eight", PathFamily::tracking, "figure_eight", 60 * 0.4 / std::numbers::pi, {}));
  out.push_back(path("circle", PathFamily::tracking, "circle", 1,
                     {{"center", {0, 0.5, 0.6}}, {"radius", {0.15}}, {"normal", {0, 1, 0}}, {"rate", {0.5}}}));
  out.push_back(path("line", PathFamily::tracking, "line", 2,
                     {{"from", {-0.2, 0.5, 0.6}}, {"to", {0.2, 0.5, 0.6}}, {"period", {8}}}));
  out.push_back(path("lissajous", PathFamily::tracking, "lissajous", 1,
                     {{"center", {0, 0.5, 0.6}}, {"amplitude", {0.2, 0, 0.1}}, {"frequency", {0.4, 0, 0.8}}}));
  out.push_back(path("waypoints", PathFamily::tracking, "waypoints", 1,
                     {{"points", {-0.15, 0.5, 0.5, 0.15, 0.5, 0.5, 0.15, 0.5, 0.7, -0.15, 0.5, 0.7, -0.15, 0.5, 0.5}},
                      {"times", {0, 2, 4, 6, 8}}}));
  // out to 5 cm beyond the reach and back; out to just inside it (the stretched elbow)
  out.push_back(path("reach", PathFamily::stretch, "line", 1, {{"period", {8}}}));
  out.push_back(path("elbow", PathFamily::stretch, "line", 1, {{"period", {8}}}));
  // the flange held in place while it turns through the wrist's alignment
  PlacedPath wrist = path("wrist", PathFamily::wrist, "line", 1, {{"period", {8}}});
  wrist.pose_task = true;
  wrist.approach = 0;
  out.push_back(std::move(wrist));
  return out;
}

}  // namespace ikb
