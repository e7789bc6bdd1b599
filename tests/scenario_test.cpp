// Every bad-input case of a scenario file: one clear message naming the file and the field.
#include <gtest/gtest.h>

#include "generated_page.hpp"

#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <stdexcept>

#include "ikb/runner/registry.hpp"
#include "test_problems.hpp"
#include "ikb/core/error.hpp"
#include "ikb/runner/scenario.hpp"
#include "ikb/runner/scenario_keys.hpp"
#include "ikb/runner/case_id.hpp"

namespace ikb {
namespace {

namespace fs = std::filesystem;

const std::string kModel = IKB_MODELS_DIR "/kuka_lwr/scene.xml";

std::string valid_yaml() {
  return "model: " + kModel + R"(
dt: 0.001
duration: 1
initial_posture: [1.5708, -0.1342, 0.0, 1.6062, 0.0, -0.9773, 0.0]
trajectory:
  k: 0.4
solvers: [qp-pdnn, dls]
solver_params:
  qp-pdnn:
    gamma: 50
)";
}

fs::path write_temp(const std::string& name, const std::string& text) {
  const fs::path dir = fs::temp_directory_path() / "ikb_scenario_test";
  fs::create_directories(dir);
  const fs::path file = dir / name;
  std::ofstream(file) << text;
  return file;
}

std::string replace(std::string s, const std::string& from, const std::string& to) {
  const auto pos = s.find(from);
  if (pos == std::string::npos) throw std::logic_error("test case: '" + from + "' not in the base YAML");
  return s.replace(pos, from.size(), to);
}

TEST(Scenario, ThePapersScenarioLoadsWithThePapersValues) {
  const Scenario s = load_scenario(IKB_SOURCE_DIR "/scenarios/figure8.yaml");
  EXPECT_EQ(s.name, "figure8");
  EXPECT_DOUBLE_EQ(s.trajectory_params.number("A"), 0.5);
  EXPECT_DOUBLE_EQ(s.trajectory_params.number("C"), 0.6);
  EXPECT_DOUBLE_EQ(s.trajectory_params.number("D"), 0.2);
  EXPECT_DOUBLE_EQ(s.trajectory_params.number("k"), 0.4);
  EXPECT_DOUBLE_EQ(s.duration, 60.0);
  EXPECT_DOUBLE_EQ(s.dt, 1e-3);
  EXPECT_DOUBLE_EQ(s.tracking_gain, 0.2);
  EXPECT_DOUBLE_EQ(s.mu_p, 25.0);
  EXPECT_DOUBLE_EQ(s.solver_params.at("qp-pdnn").number("gamma"), 50.0);
  EXPECT_EQ(s.solver_params.at("qp-pdnn").integer("iterations"), 1);
  EXPECT_EQ(s.H_diagonal, (JointVec(kLwrDof) << 1, 1, 1, 1, 0.1, 0.1, 0.1).finished());
  EXPECT_TRUE(fs::exists(s.model));
}

TEST(Scenario, CodeDefaultsAreThePapersValues) {
  const Scenario s;
  const ParamSet f(find_trajectory("figure_eight")->params);
  EXPECT_DOUBLE_EQ(f.number("A"), 0.5);
  EXPECT_DOUBLE_EQ(f.number("k"), 0.4);
  EXPECT_EQ(s.trajectory_type, "figure_eight");
  EXPECT_DOUBLE_EQ(s.duration, 60.0);
  EXPECT_DOUBLE_EQ(s.tracking_gain, 0.2);
  EXPECT_DOUBLE_EQ(s.mu_p, 25.0);
  EXPECT_DOUBLE_EQ(ParamSet(solver_entry("qp-pdnn").params).number("gamma"), 50.0);
}

struct BadCase {
  const char* name;
  std::string yaml;
  std::vector<std::string> expect;  // substrings of the message besides the file name
};

void PrintTo(const BadCase& c, std::ostream* os) { *os << c.name; }

class BadScenario : public ::testing::TestWithParam<BadCase> {};

TEST_P(BadScenario, FailsWithOneMessageNamingFileAndField) {
  const BadCase& c = GetParam();
  const fs::path file = write_temp(std::string(c.name) + ".yaml", c.yaml);
  try {
    load_scenario(file.string());
    FAIL() << "accepted: " << c.yaml;
  } catch (const InputError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find(file.string()), std::string::npos) << msg;
    for (const auto& s : c.expect) EXPECT_NE(msg.find(s), std::string::npos) << "'" << s << "' in: " << msg;
    EXPECT_EQ(msg.find('\n'), std::string::npos) << "one line: " << msg;
  }
}

const std::string V = valid_yaml();

INSTANTIATE_TEST_SUITE_P(
    Cases, BadScenario,
    ::testing::Values(
        BadCase{"malformed", V + "trajectory: [unclosed\n", {"malformed YAML"}},
        BadCase{"not_a_map", "- 1\n- 2\n", {"mapping"}},
        BadCase{"empty", "", {"empty"}},
        BadCase{"unknown_key", V + "colour: red\n", {"colour", "unknown key", "dt"}},
        BadCase{"unknown_nested_key", replace(V, "  k: 0.4", "  k: 0.4\n  omega: 2"), {"trajectory.omega", "unknown key", "A"}},
        BadCase{"unknown_solver", replace(V, "[qp-pdnn, dls]", "[qp-pdnn, magic]"), {"solvers", "magic", "valid: qp-pdnn, "}},
        BadCase{"unknown_solver_param", replace(V, "gamma: 50", "gamma: 50\n    beta: 1"), {"solver_params.qp-pdnn.beta", "unknown key"}},
        BadCase{"zero_dt", replace(V, "dt: 0.001", "dt: 0"), {"dt", "> 0"}},
        BadCase{"negative_dt", replace(V, "dt: 0.001", "dt: -0.001"), {"dt", "> 0"}},
        BadCase{"zero_duration", replace(V, "duration: 1", "duration: 0"), {"duration", "> 0"}},
        BadCase{"negative_duration", replace(V, "duration: 1", "duration: -5"), {"duration", "> 0"}},
        BadCase{"nan_k", replace(V, "k: 0.4", "k: .nan"), {"trajectory.k", "finite"}},
        BadCase{"inf_mu_p", V + "mu_p: .inf\n", {"mu_p", "finite"}},
        BadCase{"nan_gamma", replace(V, "gamma: 50", "gamma: .nan"), {"solver_params.qp-pdnn.gamma", "finite"}},
        BadCase{"text_dt", replace(V, "dt: 0.001", "dt: fast"), {"dt", "fast"}},
        BadCase{"short_posture", replace(V, "0.0, -0.9773, 0.0]", "0.0]"), {"initial_posture", "7 numbers"}},
        BadCase{"nan_posture", replace(V, "1.5708,", ".nan,"), {"initial_posture[0]", "finite"}},
        // the start beyond a joint limit: the file's line, the element, the value and the range
        BadCase{"posture_outside_limits", replace(V, "1.6062", "8.0"),
                {".yaml:4: initial_posture[3]: 8 rad (458.4 deg) is outside joint 4's limits: allowed [-2.094, 2.094] rad",
                 "kuka_lwr/scene.xml"}},
        BadCase{"negative_H", V + "H: [1, 1, 1, 1, 0.1, 0.1, -0.1]\n", {"H[6]", "> 0"}},
        BadCase{"zero_iterations", replace(V, "gamma: 50", "iterations: 0"), {"solver_params.qp-pdnn.iterations", "[1, 100000]"}},
        BadCase{"bad_integrator", replace(V, "gamma: 50", "integrator: leapfrog"), {"integrator", "euler, rk4"}},
        BadCase{"missing_model", replace(V, kModel, "no/such/scene.xml"), {"model", "no/such/scene.xml", "not found"}},
        BadCase{"no_model_key", replace(V, "model: " + kModel, ""), {"model", "required"}},
        BadCase{"bad_trajectory_type", replace(V, "  k: 0.4", "  type: spiral"), {"trajectory.type", "figure_eight, circle, line"}},
        // a key of another trajectory type: rejected with this type's keys
        BadCase{"key_of_another_type", replace(V, "  k: 0.4", "  type: circle\n  k: 0.4"),
                {"trajectory.k", "unknown key", "center", "radius", "rate"}},
        BadCase{"circle_zero_radius", replace(V, "  k: 0.4", "  type: circle\n  radius: 0"), {"trajectory.radius", "> 0"}},
        BadCase{"waypoints_times_decrease",
                replace(V, "  k: 0.4", "  type: waypoints\n  points: [[0, 0.5, 0.6], [0.1, 0.5, 0.6]]\n  times: [0, -1]"),
                {"trajectory.times"}},
        BadCase{"H_wrong_size", V + "H: [1, 1, 1]\n", {"H", "7 numbers"}},
        BadCase{"unknown_solver_section", replace(V, "  qp-pdnn:", "  magic:\n    gain: 1\n  qp-pdnn:"),
                {"solver_params.magic", "unknown key", "qp-exact", "kdl"}},
        BadCase{"rtk_fade_below_cut", replace(V, "  qp-pdnn:", "  rtk:\n    cut: 0.01\n    fade: 0.001\n  qp-pdnn:"),
                {"solver_params.rtk.fade", "> cut"}}),
    [](const auto& param_info) { return std::string(param_info.param.name); });

TEST(Scenario, MissingFileIsNamed) {
  try {
    load_scenario("/no/such/scenario.yaml");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("/no/such/scenario.yaml: scenario file not found"), std::string::npos)
        << e.what();
  }
}


// ---- docs/scenarios.md: the key table, the loader and the page agree ---------------------------

// Every key the loader reads (three scenarios between them open every section) is in
// scenario_keys(), and every key there is read: a key added to one and not the other fails.
TEST(ScenarioKeys, TheTableIsWhatTheLoaderReads) {
  const std::string models = IKB_MODELS_DIR;
  const fs::path mjcf = write_temp("all_keys_mjcf.yaml", "name: all_keys\nmodel: " + models + R"(/kuka_lwr/scene.xml
urdf: )" + models + R"(/kuka_lwr/kuka_lwr.urdf
site: ee
dt: 0.001
duration: 1
max_trace_mb: 100
seed: 3
initial_posture: [1.5708, -0.1342, 0.0, 1.6062, 0.0, -0.9773, 0.0]
approach: {duration: 1}
trajectory: {type: figure_eight, orientation: {axis: [0, 0, 1], angle: 0.3}}
tracking_gain: 0.2
mu_p: 25
H: paper
task: pose
level: velocity
acceleration: {kp: 100, kd: 20, mu_p: 20, eta_p: 0.9, mu_v: 20, limit: [10, 10, 10, 10, 10, 10, 10]}
mode: kinematic
dynamic: {noise_std: 0, delay_steps: 0, substeps: 1, stiffness_scale: 1}
solvers: [qp-pdnn]
solver_params: {}
)");
  const fs::path reaching = write_temp("all_keys_reaching.yaml", "model: " + models + R"(/kuka_lwr/scene.xml
task: pose_reaching
solvers: [qp-exact]
pose_reaching: {samples: 2, seed: 1, position_tolerance: 1e-5, orientation_tolerance: 1e-5, tolerance: norm,
                time_limit_s: 0.005, max_iterations: 100, seed_posture: mid, driver: {dt: 0.001, gain: 1000, step_cap: 0.5}}
)");
  const fs::path urdf = write_temp("all_keys_urdf.yaml", std::string("robot: ") + IKB_SOURCE_DIR +
                                                             R"(/tests/data/tree_gripper.urdf
ee_link: flange
ee_offset: [0, 0, 0]
base_link: base_link
fixed_joints: {finger_left: 0.02}
initial_posture: [1.5708, 0.0696, 0.0, -1.9231, 0.0, -0.9414, 0.0]
duration: 1
)");
  std::set<std::string> read;
  for (const fs::path& f : {mjcf, reaching, urdf}) {
    const std::set<std::string> k = keys_read_by_loader(f.string());
    read.insert(k.begin(), k.end());
  }
  std::set<std::string> listed;
  for (const auto& k : scenario_keys()) listed.insert(k.key);
  listed.erase("extends");  // merged by the file reader before the loader sees the tree
  for (const auto& k : read) {
    const bool own = (k.rfind("trajectory.", 0) == 0 && k != "trajectory.type" && k != "trajectory.orientation") ||
                     k.rfind("solver_params.", 0) == 0 ||  // the catalogs' keys (docs/trajectories.md, solvers.md)
                     k.rfind("fixed_joints.", 0) == 0;     // the URDF's joint names
    const auto section = listed.lower_bound(k + ".");   // a mapping whose keys are listed
    if (own || (section != listed.end() && section->rfind(k + ".", 0) == 0)) continue;
    EXPECT_TRUE(listed.count(k)) << "the loader reads '" << k << "' but scenario_keys() does not list it";
  }
  for (const auto& k : listed) EXPECT_TRUE(read.count(k)) << "scenario_keys() lists '" << k << "' but the loader never reads it";
}

// Every default the table states as a value is the loader's: setting the key to it gives the same
// resolved case (the case id hashes every resolved value) as leaving it out.
TEST(ScenarioKeys, TheStatedDefaultsAreTheLoadersDefaults) {
  const fs::path base = write_temp("defaults_base.yaml", "model: " + kModel + "\n");
  const fs::path reaching = write_temp("defaults_reaching.yaml", "model: " + kModel + "\ntask: pose_reaching\nsolvers: [qp-exact]\n");
  const std::string plain = case_canonical_text(load_scenario(base.string()), "qp-pdnn");
  const std::string plain_reaching = case_canonical_text(load_scenario(reaching.string()), "qp-exact");
  int checked = 0;
  for (const auto& k : scenario_keys()) {
    if (k.def.empty() || k.def.find(' ') != std::string::npos || k.key == "name" || k.key == "site") continue;  // prose defaults
    const bool pr = k.key.rfind("pose_reaching.", 0) == 0;
    const Scenario s = load_scenario_with(pr ? reaching.string() : base.string(), {{k.key, k.def}});
    EXPECT_EQ(case_canonical_text(s, pr ? "qp-exact" : "qp-pdnn"), pr ? plain_reaching : plain)
        << k.key << ": the stated default " << k.def << " is not the loader's";
    ++checked;
  }
  EXPECT_GE(checked, 25);
}

// docs/scenarios.md is the table rendered by scenario_docs(): it cannot drift.
TEST(ScenarioKeys, DocsFileIsTheRenderedTable) {
  test::expect_generated_page("scenarios.md", scenario_docs(), "scenario_docs()");
}

}  // namespace
}  // namespace ikb
