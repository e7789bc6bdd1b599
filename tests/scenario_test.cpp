// Every bad-input case of a scenario file: one clear message naming the file and the field.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <stdexcept>

#include "ikb/runner/registry.hpp"
#include "test_problems.hpp"
#include "ikb/core/error.hpp"
#include "ikb/runner/scenario.hpp"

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

}  // namespace
}  // namespace ikb
