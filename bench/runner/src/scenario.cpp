#include "ikb/runner/scenario.hpp"

#include <yaml-cpp/yaml.h>

#include <cstdio>
#include <filesystem>
#include <mutex>
#include <set>

#include "ikb/core/error.hpp"
#include "ikb/runner/registry.hpp"
#include "ikb/sim/model_cache.hpp"
#include "ikb/sim/urdf_robot.hpp"
#include "param_yaml.hpp"
#include "ikb/runner/run_checks.hpp"
#include "yaml_fields.hpp"
#include "scenario_yaml.hpp"
#include "yaml_load.hpp"

namespace ikb {
namespace {

namespace fs = std::filesystem;

// Whether `path` names a regular file; "" if so, else why not (a path the system refuses, e.g. a
// name too long, is an answer here, not an exception).
std::string not_a_file(const std::string& path) {
  std::error_code ec;
  if (fs::is_regular_file(path, ec)) return {};
  return "file '" + path + "' not found (paths are relative to the scenario file)" +
         (ec ? ": " + ec.message() : std::string());
}

// "" if `name` is a solver a scenario of this task can run, else why not.
std::string not_a_solver_for(const std::string& name, Task task) {
  if (task == Task::pose_reaching ? is_pose_reaching_solver(name) : is_solver(name)) return {};
  if (find_position_solver(name))
    return "'" + name + "' is a position solver: it runs with task: pose_reaching only; valid here: " + solver_names();
  return "unknown solver '" + name + "'; valid: " +
         (task == Task::pose_reaching ? pose_reaching_solver_names() : solver_names());
}

bool positive(double v) { return v > 0; }

// `fixed_joints: {name: value, ...}` (robot: only): the joints off the chain held at a value.
void read_fixed_joints(YamlFields& f, const std::string& file, std::map<std::string, double>& out) {
  const YAML::Node node = f.child("fixed_joints");
  if (!node.IsMap()) f.fail(node, "fixed_joints", "must be a mapping of joint names to values (rad or m)");
  YamlFields j(node, file, "fixed_joints.");
  for (const auto& kv : node) {
    const std::string name = kv.first.Scalar();
    if (name.find_first_of("|;=") != std::string::npos)
      j.fail(kv.first, name, "a joint name with '|', ';' or '=' cannot be held here");
    double v = 0;
    j.number(name, v, [](double) { return true; }, "a finite number (rad or m)");
    out[name] = v;
  }
  j.finish();
}

// Once per URDF: its moving links without <inertial>, on stderr.
void warn_massless(const std::string& urdf, const std::vector<std::string>& links) {
  static std::mutex m;
  static std::set<std::string> warned;
  std::lock_guard lock(m);
  if (!warned.insert(urdf).second) return;
  std::string names;
  for (const auto& l : links) names += (names.empty() ? "'" : ", '") + l + "'";
  std::fprintf(stderr, "ikbench: warning: %s: no <inertial> on %s: kinematic runs only (kinetic energy with H; the "
               "*_true metrics are null; H: mass and mode: dynamic refused)\n", urdf.c_str(), names.c_str());
}
bool non_negative(double v) { return v >= 0; }
bool any(double) { return true; }

[[noreturn]] void fail(const Scenario& s, const std::string& field, const std::string& what) {
  throw InputError(s.file + ": " + field + ": " + what);
}

// `solver_params:`: one section per solver (or "kdl" for the three KDL peers), each read against
// the solver's declared parameters; every section of the catalog gets its defaults.
template <class Entry>
void read_sections(YamlFields* f, const std::string& file, Scenario& s, std::span<const Entry* const> catalog) {
  for (const auto* entry : catalog) {
    const std::string& section = entry->section_name();
    if (s.solver_params.count(section)) continue;
    if (f && f->has(section)) {
      const YAML::Node node = f->child(section);
      YamlFields p(node, file, f->prefix() + section + ".");
      ParamSet set = read_params(p, entry->params);
      with_param_errors(p, node, [&] {
        check_params(entry->params, set);
        if (entry->check) entry->check(set);
        return 0;
      });
      s.solver_params.emplace(section, std::move(set));
    } else {
      s.solver_params.emplace(section, ParamSet(entry->params));
    }
  }
}

// `solver_params:`: the sections of the velocity solvers, then of the position solvers.
void read_solver_params(YamlFields* f, const std::string& file, Scenario& s) {
  read_sections(f, file, s, solver_catalog());
  read_sections(f, file, s, position_solver_catalog());
  if (f) f->finish();
}

// `pose_reaching:` (task: pose_reaching only).
void read_pose_reaching(YamlFields& f, const std::string& file, PoseReachingSettings& pr) {
  YamlFields r(f.child("pose_reaching"), file, "pose_reaching.");
  long long samples = pr.samples, seed = static_cast<long long>(pr.seed), iterations = pr.max_iterations;
  r.integer("samples", samples, 1, 10000000);
  r.integer("seed", seed, 0, (1LL << 62));
  r.number("position_tolerance", pr.tolerance.position, positive, "a finite number > 0 (m)");
  r.number("orientation_tolerance", pr.tolerance.orientation, positive, "a finite number > 0 (rad)");
  std::string rule = "per_axis", start = "mid";
  r.string("tolerance", rule, {"per_axis", "norm"});
  r.number("time_limit_s", pr.time_limit_s, positive, "a finite number > 0 (s of wall time per query)");
  r.integer("max_iterations", iterations, 1, 1000000000);
  r.string("seed_posture", start, {"mid", "random", "previous"});
  if (r.has("driver")) {
    YamlFields d(r.child("driver"), file, "pose_reaching.driver.");
    d.number("dt", pr.driver.dt, positive, "a finite number > 0 (s)");
    d.number("gain", pr.driver.gain, positive, "a finite number > 0 (1/s)");
    d.number("step_cap", pr.driver.step_cap, positive, "a finite number > 0 (rad per iteration)");
    d.finish();
  }
  r.finish();
  pr.samples = static_cast<int>(samples);
  pr.seed = static_cast<std::uint64_t>(seed);
  pr.max_iterations = static_cast<int>(iterations);
  pr.tolerance.per_axis = rule == "per_axis";
  pr.seed_posture = start == "mid" ? SeedPosture::mid : start == "random" ? SeedPosture::random : SeedPosture::previous;
}

// `trajectory:`: `type` (default figure_eight), that type's declared keys and the optional
// `orientation:` block any type can carry. Returns the block's node (meaningful only if
// s.orientation was set).
YAML::Node read_trajectory(YamlFields& f, const std::string& file, Scenario& s) {
  YAML::Node node, orientation;
  if (f.has("trajectory")) {
    node = f.child("trajectory");
    YamlFields t(node, file, "trajectory.");
    std::vector<std::string> types;
    for (const auto* e : trajectory_catalog()) types.push_back(e->type);
    t.string("type", s.trajectory_type, types);
    const bool oriented = t.has("orientation");
    if (oriented) orientation = t.child("orientation");
    const TrajectoryEntry& entry = *find_trajectory(s.trajectory_type);
    s.trajectory_params = read_params(t, entry.params, {"type", "orientation"});
    s.trajectory = with_param_errors(t, node, [&] {
      return std::shared_ptr<const Trajectory>(make_trajectory(entry, s.trajectory_params));
    });
    if (oriented) {
      YamlFields o(orientation, file, "trajectory.orientation.");
      s.orientation_params = read_params(o, orientation_params());
      s.orientation = with_param_errors(o, orientation, [&] {
        return std::shared_ptr<const OrientationPath>(make_orientation(s.orientation_params));
      });
    }
  } else {
    const TrajectoryEntry& entry = *find_trajectory(s.trajectory_type);
    s.trajectory_params = ParamSet(entry.params);
    s.trajectory = make_trajectory(entry, s.trajectory_params);
  }
  return orientation;
}

}  // namespace

void Scenario::validate() const {
  auto positive_finite = [&](double v, const char* field) {
    if (!std::isfinite(v) || v <= 0) fail(*this, field, "must be a finite number > 0, got " + std::to_string(v));
  };
  positive_finite(dt, "dt");
  positive_finite(duration, "duration");
  if (!std::isfinite(approach_duration) || approach_duration < 0)
    fail(*this, "approach.duration", "must be a finite number >= 0");
  if (!trajectory) fail(*this, "trajectory", "not built (internal)");
  if (!std::isfinite(tracking_gain) || tracking_gain < 0)
    fail(*this, "tracking_gain", "must be a finite number >= 0");
  positive_finite(mu_p, "mu_p");
  const std::string n_joints = std::to_string(dof) + " (the model's joints)";
  if (initial_posture.size() != dof || !initial_posture.allFinite())
    fail(*this, "initial_posture", "must be " + n_joints + " finite angles in rad");
  if (H_diagonal.size() != dof || !H_diagonal.allFinite() || (H_diagonal.array() <= 0).any())
    fail(*this, "H", "must be " + n_joints + " finite numbers > 0 (the diagonal of H)");
  if (acceleration.limit.size() != dof) fail(*this, "acceleration.limit", "must be " + n_joints + " accelerations");
  if (solvers.empty()) fail(*this, "solvers", "must name at least one of " + solver_names());
  for (const auto& s : solvers)
    if (const std::string why = not_a_solver_for(s, task); !why.empty()) fail(*this, "solvers", why);
  if (task == Task::pose_reaching && (mode == Mode::dynamic || level == Level::acceleration))
    fail(*this, "task", "pose_reaching is a kinematic, position-level benchmark: not with mode: dynamic or level: acceleration");
  if (level == Level::acceleration)
    for (const auto& s : solvers)
      if (!solver_entry(s).takes_bounds)
        fail(*this, "level", "acceleration-level runs need a solver that takes the bounds of eq. 26 (" +
                                 bounded_solver_names() + "); '" + s + "' does not");
  if (!std::isfinite(dynamic.noise_std) || dynamic.noise_std < 0)
    fail(*this, "dynamic.noise_std", "must be a finite number >= 0 (rad)");
  if (dynamic.delay_steps < 0 || dynamic.delay_steps > 10000)
    fail(*this, "dynamic.delay_steps", "must be an integer in [0, 10000]");
  if (!std::isfinite(dynamic.stiffness_scale) || dynamic.stiffness_scale <= 0 || dynamic.stiffness_scale > 1e6)
    fail(*this, "dynamic.stiffness_scale", "must be a finite number in (0, 1e6]");
  if (dynamic.substeps < 1 || dynamic.substeps > 1000)
    fail(*this, "dynamic.substeps", "must be an integer in [1, 1000]");
  if (mode == Mode::dynamic && level == Level::acceleration)
    fail(*this, "mode", "the dynamic mode supports level: velocity only (the servos track the "
                        "integrated joint positions); level: acceleration is kinematic only");
  for (const auto& s : solvers) {
    const PositionSolverEntry* position = find_position_solver(s);
    if (!solver_params.count(position ? position->section_name() : solver_entry(s).section_name()))
      fail(*this, "solver_params", "no parameters for '" + s + "' (internal)");
  }
  if (task != Task::pose_reaching) check_run_size(*this);
}

const ParamSet& Scenario::params_for(const std::string& section) const {
  const auto it = solver_params.find(section);
  if (it == solver_params.end()) fail(*this, "solver_params." + section, "missing (internal)");
  return it->second;
}

namespace {

// `node` with node[a][b]...[z] = value for the dotted key "a.b...z" (from `start`), creating
// mappings on the way; every other node is shared with `node`, which is not changed (so that one
// loaded file serves every case of a sweep).
YAML::Node with_dotted(const YAML::Node& node, const std::string& path, const std::string& key, std::size_t start,
                       const YAML::Node& value) {
  const std::size_t dot = key.find('.', start);
  const std::string part = key.substr(start, dot == std::string::npos ? std::string::npos : dot - start);
  if (part.empty()) throw InputError(path + ": " + key + ": empty part in the dotted key");
  if (!node.IsMap()) throw InputError(path + ": " + key + ": '" + key.substr(0, start - 1) + "' is not a mapping");
  YAML::Node out(YAML::NodeType::Map);
  for (const auto& kv : node)
    if (kv.first.Scalar() != part) out[kv.first.Scalar()] = kv.second;
  const YAML::Node child = node[part];
  out[part] = dot == std::string::npos ? value
                                       : with_dotted(child ? child : YAML::Node(YAML::NodeType::Map), path, key,
                                                     dot + 1, value);
  return out;
}

Scenario load_from(const std::string& path, const YAML::Node& root, const ScenarioShownAs* shown_as = nullptr);

}  // namespace

Scenario load_scenario(const std::string& path) { return load_from(path, load_scenario_yaml(path)); }

Scenario load_scenario(const std::string& path, const ScenarioShownAs& shown_as) {
  return load_from(path, load_scenario_yaml(path), &shown_as);
}

Scenario load_scenario_with(const std::string& path, const ScenarioOverrides& overrides) {
  return load_scenario_over(path, load_scenario_yaml(path), overrides);
}

namespace {

// The overrides laid over `root` as YAML nodes, each checked like a file's value.
std::vector<std::pair<std::string, YAML::Node>> override_nodes(const std::string& path,
                                                               const ScenarioOverrides& overrides) {
  std::vector<std::pair<std::string, YAML::Node>> out;
  for (const auto& [key, text] : overrides) {
    YAML::Node value;
    try {
      value = YAML::Load(text);
    } catch (const YAML::Exception& e) {
      throw InputError(path + ": " + key + ": malformed value '" + text + "': " + e.msg);
    }
    check_yaml_value(value, path + ": " + key);
    value = unmarked(value);
    if (key == "solver") {
      if (!value.IsScalar()) throw InputError(path + ": solver: must be one solver name, got '" + text + "'");
      YAML::Node list(YAML::NodeType::Sequence);
      list.push_back(value);
      out.emplace_back("solvers", list);
    } else {
      out.emplace_back(key, value);
    }
  }
  return out;
}

// node[a][b]...[z] = value in place (mappings created on the way); false if a part on the way is
// not a mapping or the key has an empty part (the caller then takes the checked path).
bool set_dotted(YAML::Node node, const std::string& key, const YAML::Node& value) {
  std::size_t start = 0;
  for (;;) {
    const std::size_t dot = key.find('.', start);
    const std::string part = key.substr(start, dot == std::string::npos ? std::string::npos : dot - start);
    if (part.empty() || !node.IsMap()) return false;
    if (dot == std::string::npos) {
      node[part] = value;
      return true;
    }
    YAML::Node child = node[part];
    if (!child.IsDefined() || child.IsNull()) {
      child = YAML::Node(YAML::NodeType::Map);
      node[part] = child;
      child.reset(node[part]);
    }
    node.reset(child);  // rebind (assignment would write into the node)
    start = dot + 1;
  }
}

}  // namespace

Scenario load_scenario_over(const std::string& path, const YAML::Node& file_root, const ScenarioOverrides& overrides) {
  if (!file_root.IsMap()) throw InputError(path + ": must be a mapping of keys to values");
  const auto values = override_nodes(path, overrides);
  if (values.empty()) return load_from(path, file_root);
  // Fast path: the overrides set in place on a clone of the file's tree. Assigning nodes of one
  // tree into another makes yaml-cpp merge their memory for good, so overlaying the shared tree
  // (below) costs more with every case of a sweep; a clone costs its size. Clones carry no line
  // marks: if the case is bad, it is read again below for messages that quote the file's lines.
  YAML::Node clone = YAML::Clone(file_root);
  bool ok = true;
  for (const auto& [key, value] : values) ok = ok && set_dotted(clone, key, value);
  if (ok) {
    try {
      return load_from(path, clone);
    } catch (const InputError&) {
    }
  }
  YAML::Node root = file_root;
  for (const auto& [key, value] : values) root = with_dotted(root, path, key, 0, value);
  return load_from(path, root);
}

namespace {

// `robot:` (a URDF and its chain keys) or `model:` (an MJCF scene): the model key of `s` and, for a
// URDF, its chain (paths relative to the file at `path`). Returns the key that named the robot, for
// messages about the model.
const char* read_robot(YamlFields& f, const YAML::Node& root, const std::string& path, Scenario& s,
                       UrdfRobotSpec& urdf_robot) {
  std::string model, robot_urdf;
  f.string("model", model);
  f.string("robot", robot_urdf);
  if (robot_urdf.empty()) {
    if (model.empty()) f.fail(root, "model", "required: path of the MJCF scene (or robot: a URDF), relative to this file");
    for (const char* key : {"ee_link", "ee_offset", "base_link", "fixed_joints"})
      if (f.has(key)) f.fail(f.child(key), key, "only with robot: (a URDF); a model: scene has its own site and chain");
    s.model = (fs::path(path).parent_path() / model).lexically_normal().string();
    if (const std::string why = not_a_file(s.model); !why.empty()) f.fail(f.child("model"), "model", why);
    return "model";
  }
  // the user's own robot from its URDF alone: the scene is generated (sim/urdf_robot.hpp)
  if (!model.empty()) f.fail(f.child("model"), "model", "give either model: (an MJCF scene) or robot: (a URDF), not both");
  if (f.has("urdf")) f.fail(f.child("urdf"), "urdf", "not with robot: (the KDL peers read the robot: URDF itself)");
  urdf_robot.urdf = (fs::path(path).parent_path() / robot_urdf).lexically_normal().string();
  if (const std::string why = not_a_file(urdf_robot.urdf); !why.empty()) f.fail(f.child("robot"), "robot", why);
  f.string("ee_link", urdf_robot.ee_link);
  if (urdf_robot.ee_link.empty())
    f.fail(f.child("robot"), "ee_link", "required with robot: the URDF link whose frame carries the flange");
  JointVec offset = JointVec::Zero(3);
  f.vector("ee_offset", offset, [](double v) { return std::abs(v) <= 100; },
           "finite numbers within 100 m, the flange in ee_link's frame");
  urdf_robot.ee_offset = offset;
  f.string("base_link", urdf_robot.base_link);
  if (f.has("fixed_joints")) read_fixed_joints(f, f.file(), urdf_robot.fixed_joints);
  s.model = urdf_model_key(urdf_robot);
  s.urdf = urdf_robot.urdf;
  s.ee_link = urdf_robot.ee_link;
  s.ee_offset = {offset(0), offset(1), offset(2)};
  return "robot";
}

// `initial_posture:`: θᵢ = 0, or the middle of joint i's range where 0 lies outside it, by default;
// within the model's limits.
void read_initial_posture(YamlFields& f, const RobotModel& robot, Scenario& s) {
  for (int j = 0; j < s.dof; ++j)
    if (robot.limits().lower(j) > 0 || robot.limits().upper(j) < 0)
      s.initial_posture(j) = 0.5 * (robot.limits().lower(j) + robot.limits().upper(j));
  f.vector("initial_posture", s.initial_posture, any, "finite angles in rad, one per joint of the model");
  std::string why;
  if (const int j = outside_limits(s.initial_posture, robot.limits(), why); j >= 0) {
    const std::string field = "initial_posture[" + std::to_string(j) + "]";
    const YAML::Node posture = f.child("initial_posture");
    f.fail(posture[static_cast<std::size_t>(j)], field, why + " in " + s.model);
  }
}

// `H:` (eq. 5): paper | identity | mass | n numbers.
void read_h(YamlFields& f, Scenario& s) {
  if (!f.has("H") || !f.child("H").IsScalar()) {
    f.vector("H", s.H_diagonal, positive, "finite numbers > 0, the diagonal of H; or paper, identity, mass");
    return;
  }
  std::string h;
  f.string("H", h, {"paper", "identity", "mass"});
  if (h == "paper" && s.dof != 7)
    f.fail(f.child("H"), "H", "the paper's H is for its 7-joint arm, this model has " + std::to_string(s.dof) +
                                  " joints: use identity, mass or " + std::to_string(s.dof) + " numbers");
  if (h == "identity") s.H_diagonal.setOnes();
  if (h == "mass") s.h_mode = HMode::mass;
}

// `task:` and what goes with it (`pose_reaching:`; an orientation path needs task: pose).
void read_task(YamlFields& f, const std::string& path, const YAML::Node& orientation, Scenario& s) {
  std::string task = "position";
  f.string("task", task, {"position", "pose", "pose_reaching"});
  s.task = task == "pose" ? Task::pose : task == "pose_reaching" ? Task::pose_reaching : Task::position;
  if (f.has("pose_reaching")) {
    if (s.task != Task::pose_reaching)
      f.fail(f.child("pose_reaching"), "pose_reaching", "only with task: pose_reaching, got task: " + task);
    read_pose_reaching(f, path, s.pose_reaching);
  }
  if (s.orientation && s.task != Task::pose)
    f.fail(orientation, "trajectory.orientation",
           "an orientation path needs task: pose (the position task does not track orientation), got task: " + task);
}

// `level:` and `acceleration:` (eqs. 20-26).
void read_level(YamlFields& f, const std::string& path, Scenario& s) {
  std::string level = "velocity";
  f.string("level", level, {"velocity", "acceleration"});
  s.level = level == "acceleration" ? Level::acceleration : Level::velocity;
  if (!f.has("acceleration")) return;
  YamlFields a(f.child("acceleration"), path, "acceleration.");
  AccelerationSettings& acc = s.acceleration;
  a.number("kp", acc.kp, non_negative, "a finite number >= 0 (1/s^2)");
  a.number("kd", acc.kd, non_negative, "a finite number >= 0 (1/s)");
  a.number("mu_p", acc.mu_p, positive, "a finite number > 0 (1/s^2)");
  a.number("eta_p", acc.eta_p, [](double v) { return v > 0 && v <= 1; }, "a number in (0, 1]");
  a.number("mu_v", acc.mu_v, positive, "a finite number > 0 (1/s)");
  a.vector("limit", acc.limit, positive, "finite accelerations > 0 in rad/s^2, one per joint");
  a.finish();
}

// `mode:` and `dynamic:`.
void read_mode(YamlFields& f, const std::string& path, Scenario& s) {
  std::string mode = "kinematic";
  f.string("mode", mode, {"kinematic", "dynamic"});
  s.mode = mode == "dynamic" ? Mode::dynamic : Mode::kinematic;
  if (!f.has("dynamic")) return;
  YamlFields d(f.child("dynamic"), path, "dynamic.");
  d.number("noise_std", s.dynamic.noise_std, non_negative, "a finite number >= 0 (rad)");
  long long delay = s.dynamic.delay_steps, substeps = s.dynamic.substeps;
  d.integer("delay_steps", delay, 0, 10000);
  d.integer("substeps", substeps, 1, 1000);
  d.number("stiffness_scale", s.dynamic.stiffness_scale, [](double v) { return v > 0 && v <= 1e6; },
           "a finite number in (0, 1e6] (× the scene's servo stiffness)");
  s.dynamic.delay_steps = static_cast<int>(delay);
  s.dynamic.substeps = static_cast<int>(substeps);
  d.finish();
}

// What the robot cannot do: H: mass and the dynamic mode without inertias, the dynamic mode
// without servos (a URDF) or at the acceleration level.
void check_robot_modes(YamlFields& f, const RobotModel& robot, const Scenario& s) {
  if (!robot.massless_links().empty()) {  // a URDF without <inertial> there: kinematic, H only
    const std::string links = "link '" + robot.massless_links().front() + "'" +
                              (robot.massless_links().size() > 1 ? " (and " + std::to_string(robot.massless_links().size() - 1) + " more)" : "");
    if (s.h_mode == HMode::mass)
      f.fail(f.child("H"), "H", "mass needs the links' inertias; " + links + " of " + s.urdf +
                                    " has no <inertial> (use identity or n numbers)");
    if (s.mode == Mode::dynamic)
      f.fail(f.child("mode"), "mode", "dynamic needs the links' masses; " + links + " of " + s.urdf + " has no <inertial>");
    warn_massless(s.urdf, robot.massless_links());
  }
  if (s.mode == Mode::dynamic && !s.ee_link.empty())
    f.fail(f.child("mode"), "mode", "dynamic needs the joint servos of an MJCF scene; a robot: URDF has none "
                                    "(use mode: kinematic, or write a scene with <general> servos and give model:)");
  if (s.mode == Mode::dynamic && s.level == Level::acceleration)
    f.fail(f.child("mode"), "mode",
           "the dynamic mode supports level: velocity only (the servos track the integrated joint "
           "positions); level: acceleration is kinematic only");
}

// `solvers:` (`all`: the catalog) and `solver_params:`.
void read_solvers(YamlFields& f, const std::string& path, Scenario& s) {
  f.string_list("solvers", s.solvers);
  s.solvers = expand_all_solvers(s.solvers, s.task == Task::pose_reaching);
  for (const auto& name : s.solvers)
    if (const std::string bad = not_a_solver_for(name, s.task); !bad.empty()) f.fail(f.child("solvers"), "solvers", bad);
  if (f.has("solver_params")) {
    YamlFields p(f.child("solver_params"), path, "solver_params.");
    read_solver_params(&p, path, s);
  } else {
    read_solver_params(nullptr, path, s);
  }
}

// `path` is the file (its folder resolves the relative paths); messages name `file`: `path` with
// line numbers, or what `shown_as` gives.
Scenario load_from(const std::string& path, const YAML::Node& file_root, const ScenarioShownAs* shown_as) {
  const std::string& file = shown_as ? shown_as->file : path;
  const YAML::Node root = shown_as ? unmarked(file_root) : file_root;
  Scenario s;
  s.file = file;
  s.name = fs::path(path).stem().string();
  YamlFields f(root, file, "");
  if (shown_as) f.name_keys(shown_as->keys);
  f.string("name", s.name);
  if (f.has("name") && !is_plain_name(s.name))
    f.fail(f.child("name"), "name", "must be a plain file name (letters, digits, '.', '_', '-', not starting with "
                                    "'.'): it names the folder out/<name>/, got '" + s.name + "'");
  UrdfRobotSpec urdf_robot;
  const char* model_key = read_robot(f, root, path, s, urdf_robot);
  // n and the limits come from the model: every joint-sized key below is checked against them
  const auto robot = [&] {
    try {
      return shared_model(s.model);
    } catch (const UrdfError& e) {
      // about ee_link or base_link: said where the key is given; a file shown as the robot itself
      // (a ROBOT argument) says the URDF's error as its own
      if (!e.key().empty()) f.fail(f.has(e.key()) ? f.child(e.key()) : f.child(model_key), e.key(), e.detail());
      if (shown_as) throw InputError(file + ": " + e.detail());
      f.fail(f.child(model_key), model_key, e.what());
    } catch (const InputError& e) {
      f.fail(f.child(model_key), model_key, e.what());
    }
  }();
  const int n = s.dof = robot->dof();
  s.initial_posture = JointVec::Zero(n);
  s.H_diagonal = n == 7 ? JointVec((JointVec(7) << 1, 1, 1, 1, 0.1, 0.1, 0.1).finished())  // the paper's
                        : JointVec(JointVec::Ones(n));
  s.acceleration.limit = JointVec::Constant(n, 10.0);
  f.string("site", s.site);
  std::string urdf;
  f.string("urdf", urdf);
  f.number("dt", s.dt, positive, "a finite number > 0 (s)");
  f.number("duration", s.duration, positive, "a finite number > 0 (s)");
  f.number("max_trace_mb", s.max_trace_mb, positive, "a finite number > 0 (MB)");
  long long seed = static_cast<long long>(s.seed);
  f.integer("seed", seed, 0, (1LL << 62));
  s.seed = static_cast<std::uint64_t>(seed);
  read_initial_posture(f, *robot, s);
  if (f.has("approach")) {
    YamlFields a(f.child("approach"), file, "approach.");
    a.number("duration", s.approach_duration, non_negative, "a finite number >= 0 (s)");
    a.finish();
  }
  const YAML::Node orientation = read_trajectory(f, file, s);
  f.number("tracking_gain", s.tracking_gain, non_negative, "a finite number >= 0 (1/s)");
  f.number("mu_p", s.mu_p, positive, "a finite number > 0 (1/s)");
  read_h(f, s);
  read_task(f, file, orientation, s);
  read_level(f, file, s);
  read_mode(f, file, s);
  check_robot_modes(f, *robot, s);
  read_solvers(f, file, s);
  f.finish();
  if (!s.ee_link.empty()) {  // the KDL peers' chain: the URDF's root to ee_link, unless given
    ParamSet& kdl = s.solver_params.find("kdl")->second;
    if (!kdl.given("base")) kdl.set_text("base", read_urdf_arm(urdf_robot).root_link, false);  // base_link or the root
    if (!kdl.given("tip")) kdl.set_text("tip", s.ee_link, false);
  }
  if (!urdf.empty()) {
    s.urdf = (fs::path(path).parent_path() / urdf).lexically_normal().string();
    if (const std::string missing = not_a_file(s.urdf); !missing.empty()) f.fail(f.child("urdf"), "urdf", missing);
  }
  s.validate();
  return s;
}

}  // namespace

}  // namespace ikb
