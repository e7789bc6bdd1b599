#pragma once
// Desired paths r_d(t) of the flange, chosen by `trajectory.type` in a scenario (docs/design.md
// "Seams: a trajectory"). A trajectory is a pure function of time, t ≥ 0, in the world frame; the
// runner adds the approach phase before t = 0. Each type is one file in src/ holding its class
// and its catalog entry (type name, description, declared keys); adding one = that file + one
// line in src/catalog.cpp.
#include <Eigen/Core>
#include <memory>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "ikb/core/param_spec.hpp"

namespace ikb {

class Trajectory {
 public:
  virtual ~Trajectory() = default;
  // r_d, ṙ_d, r̈_d at t ≥ 0 (m, m/s, m/s²). Allocates nothing: called once per control step.
  virtual void at(double t, Eigen::Vector3d& position, Eigen::Vector3d& velocity,
                  Eigen::Vector3d& acceleration) const = 0;
  // The length of one cycle for periodic paths (figure-eight: π/k), else the natural duration
  // (waypoints: the last time), s. Renders, reports and zooms ask this, never a formula.
  virtual double period() const = 0;
  // Whether r_d(t + period) = r_d(t) for all t (false: waypoints, an incommensurate lissajous).
  virtual bool periodic() const { return true; }

  Eigen::Vector3d position(double t) const {
    Eigen::Vector3d p, v, a;
    at(t, p, v, a);
    return p;
  }
  Eigen::Vector3d velocity(double t) const {
    Eigen::Vector3d p, v, a;
    at(t, p, v, a);
    return v;
  }
  Eigen::Vector3d acceleration(double t) const {
    Eigen::Vector3d p, v, a;
    at(t, p, v, a);
    return a;
  }
};

struct TrajectoryEntry {
  std::string type;         // `trajectory.type` in a scenario
  std::string description;  // one line, for docs and `ikbench list`
  std::vector<ParamSpec> params;  // the keys of `trajectory:` besides `type`
  // Builds the trajectory from checked values (check_params has run); throws ParamError for
  // cross-field problems (e.g. "times: must increase strictly").
  std::unique_ptr<Trajectory> (*make)(const ParamSet& params);
};

// Every trajectory type, in the order of src/catalog.cpp.
std::span<const TrajectoryEntry* const> trajectory_catalog();
// nullptr for an unknown type.
const TrajectoryEntry* find_trajectory(std::string_view type);
// "figure_eight, circle, line, lissajous, waypoints"
std::string trajectory_types();
// check_params, then make: the one way to build a trajectory from a ParamSet.
std::unique_ptr<Trajectory> make_trajectory(const TrajectoryEntry& entry, const ParamSet& params);
// The midpoint of the path's bounding box over [0, period], sampled at 4097 times (where
// `center` puts a path; src/placement.cpp).
Eigen::Vector3d bounding_box_center(const Trajectory& path);
// The catalog as Markdown: one section per type, a table of its keys (docs/trajectories.md is
// this text; a test keeps them equal).
std::string trajectory_docs();

}  // namespace ikb
