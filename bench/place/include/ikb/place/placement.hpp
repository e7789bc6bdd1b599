#pragma once
// Placement (`ikbench place ROBOT`): what a scenario needs to put the standard paths inside a
// robot's workspace, for any serial geometry (docs/benchmark.md "Placement").
//   1. The reach (core/arm_reach.hpp): the shoulder's arc and R.
//   2. The dexterous region: the flange positions of `samples` seeded random postures within the
//      limits that keep every joint ≥ 10 % of its range from its limits, lie ≥ kFloor above the
//      world's z = 0 and have a manipulability √det(J Jᵀ) ≥ half the median.
//   3. For each standard path (standard_paths()): the center, scale and rotation (the trajectory
//      keys of every type) that put it inside the region with margin: every sampled point p of the
//      placed path within R − 0.15 R of the shoulder's arc, ≥ 0.3 R from it, ≥ 0.15 R from joint 1's
//      axis, ≥ kFloor above z = 0 and within 0.12 R of a dexterous sample. A path that fits where
//      its own keys put it stays there (the tracking paths are drawn in front of the LWR, as the
//      paper's figure-eight, and first moved with the robot's shoulder: kDrawnShoulder); else
//      the largest scale of 1, 0.8, 0.64, ... , 0.21 for which a candidate center fits, then the
//      center with the largest margin, the path turned about z to face away from joint 1's axis.
//      The stretch paths run radially from the shoulder's arc through the figure-eight's r_d(0);
//      the wrist path holds the flange there.
//   4. Start postures: by damped least squares from the mid-range posture and from seeded random
//      ones, to a point kStartOffset from r_d(0) towards the shoulder, well inside the limits and
//      away from singularities, pairwise distinct; the solutions nearest to the middle of the
//      joint ranges first (posture 0 is the "natural" one a person would pick).
#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <vector>

#include "ikb/core/arm_reach.hpp"
#include "ikb/core/param_spec.hpp"
#include "ikb/core/types.hpp"

namespace ikb {

class RobotModel;

inline constexpr double kFloor = 0.1;         // m above z = 0
inline constexpr double kStartOffset = 0.0424;  // m from r_d(0): the paper scenario's start offset
// The shoulder the standard paths are drawn for: the KUKA LWR's (joint 2's anchor, m), the
// paper's robot; on another arm they start out moved with its shoulder.
inline const Eigen::Vector3d kDrawnShoulder{0.0, 0.0, 0.3105};

struct PlaceOptions {
  int samples = 20000;      // postures sampled for the dexterous region
  int postures = 8;         // start postures per path
  std::uint64_t seed = 1;
  int attempts = 0;         // IK descents per path (0: 30 × max(postures, 40), so that the first
                            // postures do not depend on `postures`)
};

// A path family: how its cases are scored (docs/benchmark.md).
enum class PathFamily { tracking, stretch, wrist };
const char* to_string(PathFamily f);

// One standard path as the bench runs it: a trajectory type and its keys (placement included).
struct PlacedPath {
  std::string name;          // figure_eight, circle, line, lissajous, waypoints, reach, elbow, wrist
  PathFamily family = PathFamily::tracking;
  std::string type;          // trajectory type
  ParamSet params;           // the type's keys, placed
  double duration = 0;       // s
  double approach = 2;       // s
  bool pose_task = false;    // wrist: task pose with an orientation path
  ParamSet orientation;      // wrist: the orientation path's keys
  double scale = 1;          // the placement's scale (1: the standard size)
  double margin = 0;         // the smallest slack of the fit, m
  std::vector<JointVec> postures;               // start postures
  std::vector<ParamSet> posture_params;         // wrist: the path of each posture (else empty)
  std::vector<ParamSet> posture_orientation;    // wrist: its orientation path
  std::string note;          // why fewer postures than asked, or why it does not fit
};

struct DexterousRegion {
  std::vector<Eigen::Vector3d> points;  // the dexterous flange positions
  Eigen::Vector3d center = Eigen::Vector3d::Zero();   // their mean
  Eigen::Vector3d lower = Eigen::Vector3d::Zero(), upper = Eigen::Vector3d::Zero();  // bounding box
  int sampled = 0;
};

struct Placement {
  std::string robot;           // as given
  std::string site;            // the flange site
  ArmReach reach;
  DexterousRegion region;
  std::vector<PlacedPath> paths;
  PlaceOptions options;
};

// Places every standard path for the model's `site`. Deterministic for given options.
Placement place_robot(const RobotModel& model, const std::string& site, const PlaceOptions& options,
                      const std::string& robot_label);

// The standard paths, unplaced: name, family, type and keys in their standard size.
std::vector<PlacedPath> standard_paths();

// The placement as YAML (what `ikbench place` writes to place.yaml): the reach, the region, and
// per path its trajectory block and start postures, ready to paste into a scenario.
std::string placement_yaml(const Placement& p);
// One path's trajectory block for start posture i, as a YAML flow mapping (the wrist path has
// one per posture, with its orientation block).
std::string trajectory_yaml(const PlacedPath& path, std::size_t posture);
// A start posture as a YAML flow list ("[0.1, -0.2, ...]", shortest round-trip numbers).
std::string posture_yaml(const JointVec& q);
// A short human summary (what `ikbench place` prints).
std::string placement_summary(const Placement& p);

namespace place_detail {
DexterousRegion sample_region(const RobotModel& model, int site, const PlaceOptions& o);
// A standard tracking path, drawn for kDrawnShoulder, moved by the robot's shoulder − it.
void move_with_shoulder(PlacedPath& path, const ArmReach& reach);
// Fits `path` into the region (sets params' placement, scale, margin, note). A stretch or wrist
// path starts at `anchor` (the first tracking path's r_d(0); NaN: the region point deepest in
// the shell).
void fit_path(PlacedPath& path, const ArmReach& reach, const DexterousRegion& region, const Eigen::Vector3d& anchor);
// Start postures for `path` (placed), up to options.postures.
void find_postures(PlacedPath& path, const RobotModel& model, int site, const PlaceOptions& o);
// The wrist path of each start posture (family wrist).
void design_wrist(PlacedPath& path, const RobotModel& model, int site, const PlaceOptions& o);
}  // namespace place_detail

}  // namespace ikb
