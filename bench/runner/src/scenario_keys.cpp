#include "ikb/runner/scenario_keys.hpp"

#include <vector>

#include "ikb/runner/scenario.hpp"
#include "yaml_fields.hpp"

namespace ikb {

std::span<const ScenarioKey> scenario_keys() {
  static const std::vector<ScenarioKey> keys{
      {.key = "extends", .allowed = "a path, relative to this file",
       .meaning = "another scenario whose keys this file's keys are laid over (recursively for mappings)"},
      {.key = "name", .def = "the file's stem", .allowed = "a plain file name (letters, digits, '.', '_', '-')",
       .meaning = "names the output folder out/<name>/"},
      {.key = "model", .allowed = "a path, relative to this file",
       .meaning = "the MJCF scene (the robot with a site `ee` at its flange); required unless `robot:` is given"},
      {.key = "robot", .allowed = "a path, relative to this file",
       .meaning = "a URDF instead of `model:`: the scene is generated from it (kinematic runs)"},
      {.key = "ee_link", .allowed = "a link of the URDF", .meaning = "with `robot:`: the link whose frame carries the flange (required)"},
      {.key = "ee_offset", .unit = "m", .def = "[0, 0, 0]", .allowed = "3 numbers within 100 m",
       .meaning = "with `robot:`: the flange in ee_link's frame"},
      {.key = "base_link", .def = "the URDF's root", .allowed = "a link of the URDF",
       .meaning = "with `robot:`: where the chain starts"},
      {.key = "fixed_joints", .unit = "rad or m", .allowed = "a mapping of joint names to numbers",
       .meaning = "with `robot:`: joints off the chain held at these values (others at 0)"},
      {.key = "urdf", .allowed = "a path, relative to this file",
       .meaning = "with `model:`: the robot's URDF, for the KDL peers"},
      {.key = "site", .def = "ee", .allowed = "a site of the model", .meaning = "the end-effector site r is read at"},
      {.key = "dt", .unit = "s", .def = "0.001", .allowed = "a finite number > 0", .meaning = "control period Δt (eq. 32)"},
      {.key = "duration", .unit = "s", .def = "60", .allowed = "a finite number > 0", .meaning = "T, the run's length after the approach (eq. 31)"},
      {.key = "max_trace_mb", .unit = "MB", .def = "2048", .allowed = "a finite number > 0",
       .meaning = "runs whose trace would need more memory are refused before they start"},
      {.key = "seed", .def = "1", .allowed = "an integer in [0, 2^62]", .meaning = "seeds the dynamic mode's measurement noise"},
      {.key = "initial_posture", .unit = "rad", .def = "0 (mid-range where 0 is outside the limits)",
       .allowed = "n angles within the joint limits", .meaning = "θ at the start of the approach"},
      {.key = "approach.duration", .unit = "s", .def = "2", .allowed = "a finite number >= 0",
       .meaning = "constant-velocity approach to r_d(0) before t = 0"},
      {.key = "trajectory.type", .def = "figure_eight", .allowed = "a type of docs/trajectories.md",
       .meaning = "the desired path r_d(t); its own keys are in docs/trajectories.md"},
      {.key = "trajectory.orientation", .allowed = "a mapping (docs/trajectories.md)",
       .meaning = "with task: pose: the orientation path R_d(t) (default: hold the start orientation)"},
      {.key = "tracking_gain", .unit = "1/s", .def = "0.2", .allowed = "a finite number >= 0",
       .meaning = "g of eq. 30: ṙ = ṙ_d + g (r_d − r)"},
      {.key = "mu_p", .unit = "1/s", .def = "25", .allowed = "a finite number > 0", .meaning = "μp of eq. 10, the joint-limit bound gain"},
      {.key = "H", .def = "paper (n = 7), else identity", .allowed = "paper, identity, mass or n numbers > 0",
       .meaning = "the kinetic-energy weight of eq. 5: the paper's diagonal, I, the mass matrix M(θ) each step, or a diagonal"},
      {.key = "task", .def = "position", .allowed = "one of position, pose, pose_reaching",
       .meaning = "track r_d (m = 3), the pose (m = 6), or the pose-reaching benchmark"},
      {.key = "level", .def = "velocity", .allowed = "one of velocity, acceleration",
       .meaning = "the QP in θ̇ (eqs. 5-9) or in θ̈ (eqs. 20-26)"},
      {.key = "acceleration.kp", .unit = "1/s^2", .def = "100", .allowed = "a finite number >= 0",
       .meaning = "level: acceleration: r̈ = r̈_d + kd (ṙ_d − ṙ) + kp (r_d − r)"},
      {.key = "acceleration.kd", .unit = "1/s", .def = "20", .allowed = "a finite number >= 0", .meaning = "the damping of that law"},
      {.key = "acceleration.mu_p", .unit = "1/s^2", .def = "20", .allowed = "a finite number > 0", .meaning = "μp of eq. 26"},
      {.key = "acceleration.eta_p", .def = "0.9", .allowed = "a number in (0, 1]", .meaning = "ηp of eq. 26: the share of the position range used"},
      {.key = "acceleration.mu_v", .unit = "1/s", .def = "20", .allowed = "a finite number > 0", .meaning = "μv of eq. 26"},
      {.key = "acceleration.limit", .unit = "rad/s^2", .def = "10 each", .allowed = "n numbers > 0",
       .meaning = "θ̈⁺ = −θ̈⁻ per joint (eq. 26)"},
      {.key = "mode", .def = "kinematic", .allowed = "one of kinematic, dynamic",
       .meaning = "integrate θ (eq. 32) or run MuJoCo's physics with the scene's joint servos"},
      {.key = "dynamic.noise_std", .unit = "rad", .def = "0", .allowed = "a finite number >= 0",
       .meaning = "seeded Gaussian noise on the measured θ the solver sees"},
      {.key = "dynamic.delay_steps", .def = "0", .allowed = "an integer in [0, 10000]",
       .meaning = "control steps between the solver's command and the servos"},
      {.key = "dynamic.substeps", .def = "1", .allowed = "an integer in [1, 1000]",
       .meaning = "physics steps per control step (timestep Δt / substeps)"},
      {.key = "dynamic.stiffness_scale", .def = "1", .allowed = "a finite number in (0, 1e6]",
       .meaning = "× the scene's servo stiffness (its damping × the square root)"},
      {.key = "solvers", .def = "[qp-pdnn, dls]", .allowed = "a non-empty list of `ikbench list` names, or [all]",
       .meaning = "the solvers run, each on its own; `all` is every solver of the catalog"},
      {.key = "solver_params", .allowed = "a mapping: one section per solver (docs/solvers.md)",
       .meaning = "each solver's parameters; `ikbench list --params` lists them"},
      {.key = "pose_reaching.samples", .def = "1000", .allowed = "an integer in [1, 10000000]",
       .meaning = "task: pose_reaching: queries, each a pose at joint angles drawn within the limits"},
      {.key = "pose_reaching.seed", .def = "1", .allowed = "an integer in [0, 2^62]", .meaning = "seeds the draw"},
      {.key = "pose_reaching.position_tolerance", .unit = "m", .def = "1e-05", .allowed = "a finite number > 0",
       .meaning = "a query is solved within it (TRAC-IK's)"},
      {.key = "pose_reaching.orientation_tolerance", .unit = "rad", .def = "1e-05", .allowed = "a finite number > 0",
       .meaning = "and within this"},
      {.key = "pose_reaching.tolerance", .def = "per_axis", .allowed = "one of per_axis, norm",
       .meaning = "the tolerances bound each axis (TRAC-IK's) or the norms"},
      {.key = "pose_reaching.time_limit_s", .unit = "s", .def = "0.005", .allowed = "a finite number > 0",
       .meaning = "wall time per query (TRAC-IK's 5 ms)"},
      {.key = "pose_reaching.max_iterations", .def = "1000000", .allowed = "an integer in [1, 1000000000]",
       .meaning = "and iterations per query"},
      {.key = "pose_reaching.seed_posture", .def = "mid", .allowed = "one of mid, random, previous",
       .meaning = "where each query starts: mid-range, a seeded draw, or the previous answer"},
      {.key = "pose_reaching.driver.dt", .unit = "s", .def = "0.001", .allowed = "a finite number > 0",
       .meaning = "a velocity solver iterated on the target: the period it is given"},
      {.key = "pose_reaching.driver.gain", .unit = "1/s", .def = "1000", .allowed = "a finite number > 0",
       .meaning = "ṙ = gain · e (gain · dt = 1: a full Gauss-Newton step)"},
      {.key = "pose_reaching.driver.step_cap", .unit = "rad", .def = "0.5", .allowed = "a finite number > 0",
       .meaning = "the largest |Δθᵢ| of one iteration"},
  };
  return keys;
}


std::string scenario_docs() {
  std::string out =
      "# Scenarios\n\n"
      "<!-- Generated by ikb::scenario_docs() (bench/runner/src/scenario_keys.cpp); tests/scenario_test.cpp\n"
      "     fails when this file differs from it or when the table and the loader disagree. -->\n\n"
      "A scenario is a YAML file: the robot, the path, the gains and the solvers of one experiment. "
      "`ikbench run FILE` runs it; `ikbench sweep` runs it over grids of these keys (dotted: "
      "`trajectory.k`, `dynamic.delay_steps`). A key left out takes its default; an unknown key, a value "
      "outside what is allowed or a missing required key is refused with the file, the line and the "
      "field. The keys of `trajectory:` besides `type` are the type's (docs/trajectories.md); those of "
      "`solver_params:` are each solver's (docs/solvers.md, `ikbench list --params`).\n\n"
      "```yaml\n"
      "# the paper's experiment: scenarios/figure8.yaml\n"
      "model: ../models/kuka_lwr/scene.xml\n"
      "dt: 0.001\nduration: 60\n"
      "trajectory: {type: figure_eight, A: 0.5, C: 0.6, D: 0.2, k: 0.4}\n"
      "tracking_gain: 0.2\nmu_p: 25\n"
      "solvers: [qp-pdnn, dls]\n"
      "```\n\n"
      "n is the model's joint count.\n\n";
  std::string section = "-";
  for (const auto& k : scenario_keys()) {
    const std::size_t dot = k.key.rfind('.');
    const std::string head = dot == std::string::npos ? "" : k.key.substr(0, dot);
    if (head != section) {
      section = head;
      out += section.empty() ? std::string("## Top-level keys\n\n") : "## `" + section + ":`\n\n";
      out += "| key | unit | default | allowed | meaning |\n|---|---|---|---|---|\n";
    }
    out += "| `" + k.key + "` | " + k.unit + " | " + markdown_cell(k.def.empty() ? "none" : k.def) + " | " +
           markdown_cell(k.allowed) + " | " + markdown_cell(k.meaning) + " |\n";
    // a blank line closes a table before the next heading
    const auto* next = &k + 1;
    const bool last = next == scenario_keys().data() + scenario_keys().size();
    if (last) break;
    const std::size_t ndot = next->key.rfind('.');
    if ((ndot == std::string::npos ? "" : next->key.substr(0, ndot)) != section) out += "\n";
  }
  return out;
}

std::set<std::string> keys_read_by_loader(const std::string& path) {
  std::set<std::string> keys;
  {
    const YamlKeyLogScope logging(keys);
    load_scenario(path);
  }
  return keys;
}

}  // namespace ikb
