#pragma once
// A scenario: everything one run needs, read from one YAML file (scenarios/*.yaml). Defaults
// are the paper's values; what the paper does not state (Δt, initial posture, approach, DLS λ
// and threshold) is chosen in the scenario file and said there.
#include <array>
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "ikb/core/param_spec.hpp"
#include "ikb/core/types.hpp"
#include "ikb/solvers/solver_entry.hpp"
#include "ikb/solvers/velocity_driver.hpp"
#include "ikb/trajectories/orientation.hpp"
#include "ikb/trajectories/trajectory.hpp"

namespace ikb {

// m = 3, or m = 6 (orientation as a rotation vector); or the pose-reaching benchmark (position
// IK of sampled reachable poses, no trajectory: run_pose_reaching.cpp)
enum class Task { position, pose, pose_reaching };
enum class Level { velocity, acceleration };  // eqs. 5-9, or eqs. 20-26
enum class HMode { diagonal, mass };          // H of eq. 5: a fixed diagonal, or M(θ) each step
enum class Mode { kinematic, dynamic };       // eq. 32 integration, or MuJoCo physics + servos

// `dynamic:` (the paper's section 5, the real robot): MuJoCo physics with gravity, the scene's
// joint damping, gravity compensation and the scene's joint-position servos. Read in either
// mode; used only with `mode: dynamic`.
struct DynamicSettings {
  double noise_std = 0.0;  // rad: seeded Gaussian noise on the measured θ the solver sees
  int delay_steps = 0;     // control steps between the solver's command and the servos
  int substeps = 1;        // mj_step calls per control step; physics timestep = Δt / substeps
  double stiffness_scale = 1.0;  // × the scene's servo stiffness kp; its damping × √ of it (the same
                                 // normalised damping): the servo figures a scene estimates, swept
};

// Section 3 of the paper (eqs. 20-26): PD tracking and the acceleration bounds of eq. 26.
struct AccelerationSettings {
  double kp = 100.0;   // r̈ = r̈_d + kd(ṙ_d − ṙ) + kp(r_d − r), 1/s²
  double kd = 20.0;    // 1/s (kp = ω², kd = 2ω: critically damped at ω = 10 rad/s)
  double mu_p = 20.0;  // μp of eq. 26, 1/s²
  double eta_p = 0.9;  // ηp of eq. 26: the share of the position range that is used
  double mu_v = 20.0;  // μv of eq. 26, 1/s
  JointVec limit;      // θ̈⁺ = −θ̈⁻, rad/s² per joint (default 10: not in the KUKA data, chosen)
};

// `pose_reaching:` (task: pose_reaching), TRAC-IK's protocol by default: `samples` postures
// drawn uniformly within the joint limits (seeded), each target the flange pose there; the full
// 6-D pose asked within the tolerance; at most `time_limit_s` of wall time per query; every query
// seeded from the middle of the joint ranges.
enum class SeedPosture { mid, random, previous };
struct PoseReachingSettings {
  int samples = 1000;
  std::uint64_t seed = 1;
  PoseTolerance tolerance;           // 1e-5 m and 1e-5 rad on every axis (TRAC-IK's)
  double time_limit_s = 0.005;       // wall time per query (TRAC-IK's 5 ms)
  int max_iterations = 1000000;      // and iterations per query
  SeedPosture seed_posture = SeedPosture::mid;
  VelocityDriverParams driver;       // how a velocity solver is iterated (velocity_driver.hpp)
};

struct Scenario {
  std::string name = "figure8";  // the file's stem
  std::string file;              // where it was read from (for messages)
  std::string model;             // MJCF path, resolved against the scenario's folder; or, for
                                 // `robot:`, the model-cache key of the URDF robot (urdf_model_key)
  std::string urdf;              // the robot's URDF ("" if none), for the KDL peers
  // `robot: arm.urdf` (the URDF alone): the link whose frame carries the flange, and the `ee`
  // site's offset in that frame (m). Empty/zero for `model:` scenarios.
  std::string ee_link;
  std::array<double, 3> ee_offset{0, 0, 0};
  std::string site = "ee";       // end-effector site
  int dof = 0;                   // n, the model's joint count (kMinDof..kMaxDof)
  double dt = 1e-3;              // control period Δt, s (KUKA FRI rate)
  double duration = 60.0;        // T of eq. 31, s
  double approach_duration = 2.0;  // s of constant-velocity approach to r_d(0) before t = 0
  JointVec initial_posture;      // θ at the start of the approach, rad (n; default 0)
  std::string trajectory_type = "figure_eight";  // `trajectory.type`, an entry of trajectory_catalog()
  ParamSet trajectory_params;    // its keys, defaults filled in
  std::shared_ptr<const Trajectory> trajectory;  // built from them (shared by copies)
  // `trajectory.orientation:` (pose task only): the orientation path R_d(t) the pose task tracks;
  // null = hold the start orientation. Its keys, defaults filled in (empty without the block).
  std::shared_ptr<const OrientationPath> orientation;
  ParamSet orientation_params;
  double tracking_gain = 0.2;    // g of eq. 30, 1/s
  double mu_p = 25.0;            // μp of eq. 10, 1/s
  JointVec H_diagonal;           // eq. 5: the paper's (1, 1, 1, 1, 0.1, 0.1, 0.1) for n = 7, else 1
  HMode h_mode = HMode::diagonal;  // `H: paper | identity | mass | [n numbers]`
  Task task = Task::position;
  Level level = Level::velocity;
  AccelerationSettings acceleration;
  Mode mode = Mode::kinematic;
  DynamicSettings dynamic;
  std::vector<std::string> solvers{"qp-pdnn", "dls"};
  // `solver_params:` by section (a solver's name, or "kdl" for the three KDL peers): every
  // section of the catalog, its declared defaults filled in.
  std::map<std::string, ParamSet, std::less<>> solver_params;
  PoseReachingSettings pose_reaching;  // task: pose_reaching only
  std::uint64_t seed = 1;        // seeds the dynamic mode's measurement noise
  double max_trace_mb = 2048;    // refuse runs whose trace would need more memory (run_checks.hpp)

  // Throws InputError naming `file`, the field and what is allowed.
  void validate() const;
  // The checked parameters of a solver (its section's).
  const ParamSet& params_for(const SolverEntry& solver) const { return params_for(solver.section_name()); }
  const ParamSet& params_for(const std::string& section) const;
};

// Reads and validates a scenario file. Unknown keys, wrong types, NaN/inf and out-of-range
// values throw InputError with the file, the line, the field and the valid choices.
Scenario load_scenario(const std::string& path);

// How messages name a scenario file that is no file of the user's but one written from what the
// user gave (`ikbench place ROBOT --ee-link LINK`): `file` in place of its path and line numbers
// ("ROBOT arm.urdf"; an error of the URDF itself is said of it), and what gave a top-level key
// ("ee_link" -> "--ee-link"; others as they are).
struct ScenarioShownAs {
  std::string file;
  std::map<std::string, std::string> keys;
};
Scenario load_scenario(const std::string& path, const ScenarioShownAs& shown_as);

// (dotted key, value as YAML text): "trajectory.k" = "0.2", "H" = "mass", "H" = "[1, 1, 1, 1, 1, 1, 1]".
using ScenarioOverrides = std::vector<std::pair<std::string, std::string>>;

// load_scenario with the overrides laid over the file's YAML (after `extends`) before it is
// read, so they go through the same checks: an unknown key or a wrong value throws the same
// InputError a scenario file would. "solver" = NAME sets `solvers: [NAME]`. Messages about an
// override name `path` and the key but no line (the value is not in the file).
Scenario load_scenario_with(const std::string& path, const ScenarioOverrides& overrides);

}  // namespace ikb
