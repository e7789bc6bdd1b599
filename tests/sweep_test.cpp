// `ikbench sweep`: the same CSV whatever --jobs, rows equal to individual runs, and one-line
// errors with no files on bad input.
#include <gtest/gtest.h>
#include <unistd.h>

#include "cli_runner.hpp"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "ikb/core/error.hpp"
#include "ikb/core/version.hpp"
#include "ikb/runner/case_id.hpp"
#include "ikb/runner/registry.hpp"
#include "ikb/runner/run.hpp"
#include "ikb/runner/shard.hpp"
#include "ikb/runner/sweep.hpp"
#include "ikb/sim/robot_model.hpp"

namespace {

namespace fs = std::filesystem;
using ikb::test::ikbench;

fs::path temp_dir(const std::string& name) {
  // the pid: other checkouts' test runs on the same machine use the same names
  const fs::path d = fs::temp_directory_path() / ("ikb_sweep_test_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

// Removes this process's temp_dir folders when the tests end.
struct RemoveTempDirs : ::testing::Environment {
  void TearDown() override {
    const std::string suffix = "_" + std::to_string(::getpid());
    std::error_code ec;
    for (const auto& e : fs::directory_iterator(fs::temp_directory_path(), ec)) {
      const std::string n = e.path().filename().string();
      if (n.rfind("ikb_sweep_test_", 0) == 0 && n.ends_with(suffix)) fs::remove_all(e.path(), ec);
    }
  }
};
[[maybe_unused]] ::testing::Environment* const kRemoveTempDirs = ::testing::AddGlobalTestEnvironment(new RemoveTempDirs);

std::string read(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// A sweep over the repository's figure8.yaml, 1 s per case.
fs::path sweep_file(const fs::path& dir, const std::string& grid) {
  const fs::path f = dir / "sweep.yaml";
  std::ofstream(f) << "scenario: " IKB_SOURCE_DIR "/scenarios/figure8.yaml\nduration: 1\ngrid:\n" << grid;
  return f;
}

const char* kGrid =
    "  trajectory.k: [0.2, 0.6]\n"
    "  solver: [qp-pdnn, qp-exact, dls]\n"
    "  solver_params.qp-pdnn.integrator: [euler, rk4]\n";

TEST(Sweep, SameCsvWithOneAndTwoJobsAndRowsEqualIndividualRuns) {
  const fs::path dir = temp_dir("jobs");
  const fs::path f = sweep_file(dir, kGrid);
  const auto r1 = ikbench("sweep " + f.string() + " --jobs 1 --out " + (dir / "j1").string());
  ASSERT_EQ(r1.code, 0) << r1.output;
  const auto r2 = ikbench("sweep " + f.string() + " --jobs 2 --out " + (dir / "j2").string());
  ASSERT_EQ(r2.code, 0) << r2.output;
  const std::string csv1 = read(dir / "j1" / "sweep.csv"), csv2 = read(dir / "j2" / "sweep.csv");
  EXPECT_EQ(csv1, csv2);
  EXPECT_TRUE(fs::exists(dir / "j2" / "sweep_timing.csv"));
  for (const auto& e : fs::recursive_directory_iterator(dir))
    EXPECT_NE(e.path().extension(), ".tmp") << e.path();

  const ikb::Sweep sw = ikb::load_sweep(f.string());
  ASSERT_EQ(sw.cases.size(), 12u);
  EXPECT_EQ(sw.keys, (std::vector<std::string>{"trajectory.k", "solver", "solver_params.qp-pdnn.integrator"}));
  // the last key varies fastest
  EXPECT_EQ(sw.cases[1].values, (std::vector<std::string>{"0.2", "qp-pdnn", "rk4"}));
  EXPECT_EQ(sw.cases[1].scenario.solver_params.at("qp-pdnn").text("integrator"), "rk4");
  EXPECT_EQ(sw.cases[11].scenario.trajectory_params.number("k"), 0.6);
  EXPECT_EQ(sw.cases[11].solver, "dls");
  const ikb::RobotModel model(sw.cases[0].scenario.model);
  std::vector<ikb::Summary> rows;
  for (const auto& c : sw.cases) {
    EXPECT_EQ(c.scenario.duration, 1.0);
    rows.push_back(ikb::run(c.scenario, model, c.solver).summary);
  }
  EXPECT_EQ(ikb::sweep_csv(sw, rows), csv1);
  std::istringstream lines(csv1);
  std::string header;
  std::getline(lines, header);
  EXPECT_EQ(header.rfind("trajectory.k,solver,solver_params.qp-pdnn.integrator,solver,scenario,trajectory,k,period_s,dt,", 0), 0u)
      << header;
  EXPECT_EQ(header.find("solve_time"), std::string::npos);
}

void expect_bad(const std::string& name, const std::string& grid, const std::string& needle,
                const std::string& out_suffix = "out") {
  const fs::path dir = temp_dir(name);
  const fs::path f = sweep_file(dir, grid);
  const fs::path out = dir / out_suffix;
  const auto r = ikbench("sweep " + f.string() + " --jobs 2 --out " + out.string());
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_EQ(std::count(r.output.begin(), r.output.end(), '\n'), 1) << r.output;
  EXPECT_NE(r.output.find(f.string()), std::string::npos) << r.output;
  EXPECT_NE(r.output.find(needle), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(dir / "out")) << r.output;
}

TEST(Sweep, BadInputsExitTwoWithOneLineAndNoFiles) {
  expect_bad("unknown", "  trajectory.kk: [0.1]\n  solver: [dls]\n",
             "grid: trajectory.kk = 0.1: " IKB_SOURCE_DIR "/scenarios/figure8.yaml: trajectory.kk: unknown key; "
             "valid keys here: A, C, D, center, k, orientation, rotation, scale, type");
  expect_bad("unknown_top", "  solver: [dls]\n  mu_pp: [1]\n", "grid: mu_pp = 1");
  expect_bad("empty", "  trajectory.k: []\n", "grid: trajectory.k: empty list");
  expect_bad("type", "  solver: [dls]\n  mu_p: [10, fast]\n", "grid: mu_p = fast");
  expect_bad("solver", "  solver: [dls, nope]\n", "unknown solver 'nope'");
  expect_bad("not_list", "  dt: 0.001\n", "grid: dt: must be a list");
}

TEST(Sweep, UnwritableOutputFolderExitsTwoAndRunsNothing) {
  const fs::path dir = temp_dir("unwritable");
  const fs::path f = sweep_file(dir, "  solver: [dls]\n");
  std::ofstream(dir / "file") << "x";
  const auto r = ikbench("sweep " + f.string() + " --out " + (dir / "file" / "out").string());
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_EQ(std::count(r.output.begin(), r.output.end(), '\n'), 1) << r.output;
  EXPECT_NE(r.output.find("cannot create output folder"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(dir / "file" / "out"));
}

TEST(Sweep, LoadScenarioWithAppliesOverridesThroughTheLoader) {
  const std::string path = IKB_SOURCE_DIR "/scenarios/figure8.yaml";
  const ikb::Scenario s = ikb::load_scenario_with(path, {{"H", "mass"}, {"solver", "qp-exact"}, {"mode", "dynamic"}});
  EXPECT_EQ(s.h_mode, ikb::HMode::mass);
  EXPECT_EQ(s.solvers, std::vector<std::string>{"qp-exact"});
  EXPECT_EQ(s.mode, ikb::Mode::dynamic);
  EXPECT_EQ(s.trajectory_params.number("k"), 0.4);  // untouched keys keep the file's values
  EXPECT_THROW(ikb::load_scenario_with(path, {{"dt", "-1"}}), ikb::InputError);
  EXPECT_THROW(ikb::load_scenario_with(path, {{"dt.x", "1"}}), ikb::InputError);
}

std::size_t count_cases(const fs::path& dir) {
  std::size_t n = 0;
  for (const auto& e : fs::directory_iterator(dir / "cases")) n += e.path().extension() == ".case";
  return n;
}

TEST(Sweep, ThreeShardsMergedEqualTheUnshardedRun) {
  const fs::path dir = temp_dir("shards");
  const fs::path f = sweep_file(dir, kGrid);
  const auto whole = ikbench("sweep " + f.string() + " --jobs 2 --out " + (dir / "whole").string());
  ASSERT_EQ(whole.code, 0) << whole.output;
  std::string shards;
  std::size_t total = 0;
  for (int i = 0; i < 3; ++i) {
    const fs::path out = dir / ("s" + std::to_string(i));
    const auto r = ikbench("sweep " + f.string() + " --jobs 1 --shard " + std::to_string(i) + "/3 --out " + out.string());
    ASSERT_EQ(r.code, 0) << r.output;
    EXPECT_FALSE(fs::exists(out / "sweep.csv"));  // a shard alone is no sweep.csv
    total += count_cases(out);
    shards += " " + out.string();
  }
  EXPECT_EQ(total, 8u);  // every distinct case in exactly one shard (qp-pdnn's integrator: 2 of 3 solvers ignore it)
  const auto m = ikbench("merge" + shards + " --out " + (dir / "merged").string());
  ASSERT_EQ(m.code, 0) << m.output;
  EXPECT_EQ(read(dir / "merged" / "sweep.csv"), read(dir / "whole" / "sweep.csv"));
  EXPECT_EQ(count_cases(dir / "merged"), 8u);
  // the merged folder is a whole sweep's: rerunning the sweep into it runs nothing
  const auto again = ikbench("sweep " + f.string() + " --out " + (dir / "merged").string());
  ASSERT_EQ(again.code, 0) << again.output;
  EXPECT_NE(again.output.find("12 grid points, 8 distinct cases; ran 0, skipped 8"), std::string::npos) << again.output;
  EXPECT_EQ(read(dir / "merged" / "sweep.csv"), read(dir / "whole" / "sweep.csv"));
}

TEST(Sweep, ResumeSkipsDoneCasesAndFreshStartsOver) {
  const fs::path dir = temp_dir("resume");
  const fs::path f = sweep_file(dir, "  trajectory.k: [0.2, 0.6]\n  solver: [dls]\n");
  const std::string out = " --out " + (dir / "out").string();
  ASSERT_EQ(ikbench("sweep " + f.string() + out).code, 0);
  const std::string csv = read(dir / "out" / "sweep.csv");
  const auto r = ikbench("sweep " + f.string() + out);
  EXPECT_NE(r.output.find("2 of 2 cases already in"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("ran 0, skipped 2"), std::string::npos) << r.output;
  const auto fresh = ikbench("sweep " + f.string() + " --fresh" + out);
  EXPECT_NE(fresh.output.find("ran 2, skipped 0"), std::string::npos) << fresh.output;
  EXPECT_EQ(read(dir / "out" / "sweep.csv"), csv);
  // a grown grid reuses the cases it shares with the old one
  const fs::path g = sweep_file(dir, "  trajectory.k: [0.2, 0.6, 0.8]\n  solver: [dls]\n");
  const auto grown = ikbench("sweep " + g.string() + out);
  EXPECT_NE(grown.output.find("ran 1, skipped 2"), std::string::npos) << grown.output;
}

TEST(Sweep, CaseIdsDependOnTheCaseNotOnHowTheGridIsWritten) {
  const fs::path dir = temp_dir("ids");
  const fs::path a = sweep_file(dir, "  trajectory.k: [0.2, 0.6]\n  solver: [dls, qp-pdnn]\n");
  const ikb::Sweep sa = ikb::load_sweep(a.string());
  const fs::path b = dir / "b.yaml";
  std::ofstream(b) << "# the same cases, spelled otherwise\nscenario: " IKB_SOURCE_DIR "/scenarios/figure8.yaml\n"
                      "grid: {solver: [qp-pdnn, dls], trajectory.k: [6e-1, 0.20]}\nduration: 1.0\n";
  const ikb::Sweep sb = ikb::load_sweep(b.string());
  std::set<std::string> ia, ib;
  for (const auto& c : sa.cases) ia.insert(c.id);
  for (const auto& c : sb.cases) ib.insert(c.id);
  EXPECT_EQ(ia.size(), 4u);
  EXPECT_EQ(ia, ib);
  EXPECT_EQ(sa.cases[0].id.size(), 16u);
  // another value or another version of a solver parameter: another id
  const ikb::Scenario& s = sa.cases[0].scenario;
  EXPECT_NE(ikb::case_id(s, "dls"), ikb::case_id(s, "pinv"));
  EXPECT_NE(ikb::case_canonical_text(s, "dls").find("ikbench=" + std::string(ikb::kVersion)), std::string::npos);
  // grid points that resolve to one case share its id and run once: dls ignores qp-pdnn's gamma
  const fs::path c = sweep_file(dir, "  solver: [dls, qp-pdnn]\n  solver_params.qp-pdnn.gamma: [10, 50]\n");
  const ikb::Sweep sc = ikb::load_sweep(c.string());
  EXPECT_EQ(sc.cases[0].id, sc.cases[1].id);  // dls, gamma 10 and 50
  EXPECT_NE(sc.cases[2].id, sc.cases[3].id);  // qp-pdnn
  const auto r = ikbench("sweep " + c.string() + " --out " + (dir / "c").string());
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("4 grid points, 3 distinct cases; ran 3"), std::string::npos) << r.output;
  const std::string csv = read(dir / "c" / "sweep.csv");
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 5);
}

// A grid key that is no scenario key, its values mappings, is one dimension whose values set
// their keys together: the cases are its values × the other dimensions, each case with every
// key of its value applied, and a key beside it (a plain dimension) still varies alone.
TEST(Sweep, AJointDimensionSetsItsKeysTogether) {
  const fs::path dir = temp_dir("joint");
  const ikb::Sweep sw = ikb::load_sweep(
      sweep_file(dir, "  start:\n    - {mu_p: 5, trajectory.k: 0.2}\n    - {mu_p: 7, tracking_gain: 3}\n"
                      "  solver: [dls, pinv]\n").string());
  ASSERT_EQ(sw.cases.size(), 4u);
  EXPECT_EQ(sw.keys, (std::vector<std::string>{"start", "solver"}));
  const ikb::Sweep plain = ikb::load_sweep(sweep_file(dir, "  solver: [dls]\n").string());
  const ikb::Scenario& base = plain.cases[0].scenario;
  for (int i : {0, 1}) {
    const ikb::Scenario& a = sw.cases[i].scenario;  // mu_p 5 and k 0.2, the gain as the file's
    EXPECT_EQ(a.mu_p, 5.0);
    EXPECT_EQ(a.trajectory_params.number("k"), 0.2);
    EXPECT_EQ(a.tracking_gain, base.tracking_gain);
    const ikb::Scenario& b = sw.cases[2 + i].scenario;  // mu_p 7 and the gain 3, k as the file's
    EXPECT_EQ(b.mu_p, 7.0);
    EXPECT_EQ(b.tracking_gain, 3.0);
    EXPECT_EQ(b.trajectory_params.number("k"), base.trajectory_params.number("k"));
  }
  EXPECT_EQ(sw.cases[0].values[0], "{mu_p: 5, trajectory.k: 0.2}");
  EXPECT_EQ(sw.cases[1].solver, "pinv");
  // the same case as a plain grid gives: the same id
  const ikb::Sweep same = ikb::load_sweep(sweep_file(dir, "  mu_p: [5]\n  trajectory.k: [0.2]\n  solver: [dls]\n").string());
  EXPECT_EQ(sw.cases[0].id, same.cases[0].id);
}

// `solver: [all]` is every solver of the catalog, in catalog order (with the position solvers
// first for pose reaching); names beside it are kept once.
TEST(Sweep, SolverAllIsTheCatalog) {
  const fs::path dir = temp_dir("all");
  const ikb::Sweep tracking = ikb::load_sweep(sweep_file(dir, "  solver: [dls, all]\n").string());
  std::vector<std::string> names, expected{"dls"};
  for (const auto& c : tracking.cases) names.push_back(c.solver);
  for (const auto* e : ikb::solver_catalog())
    if (e->name != "dls") expected.push_back(e->name);
  EXPECT_EQ(names, expected);
  const fs::path f = dir / "pose.yaml";
  std::ofstream(f) << "scenario: " IKB_SOURCE_DIR "/scenarios/kuka_lwr/pose_reaching.yaml\ngrid:\n  solver: [all]\n"
                      "  pose_reaching.samples: [5]\n";
  const ikb::Sweep pose = ikb::load_sweep(f.string());
  ASSERT_EQ(pose.cases.size(), ikb::position_solver_catalog().size() + ikb::solver_catalog().size());
  EXPECT_EQ(pose.cases.front().solver, ikb::position_solver_catalog().front()->name);
  EXPECT_EQ(pose.cases.back().solver, ikb::solver_catalog().back()->name);
}

TEST(Sweep, ShardSplitIsDeterministicAndBalanced) {
  const std::vector<double> costs{5, 1, 4, 2, 3, 3, 8, 1};
  const auto s = ikb::split_cases(costs, 3);
  EXPECT_EQ(s, ikb::split_cases(costs, 3));
  std::vector<double> load(3, 0);
  for (std::size_t i = 0; i < costs.size(); ++i) load[s[i]] += costs[i];
  EXPECT_EQ(*std::max_element(load.begin(), load.end()), 9);  // total 27: the best split is 9, 9, 9
  EXPECT_EQ(ikb::split_cases(costs, 1), std::vector<std::size_t>(costs.size(), 0));
  EXPECT_EQ(ikb::parse_shard("2/5").index, 2u);
  EXPECT_THROW(ikb::parse_shard("5/5"), ikb::InputError);
  EXPECT_THROW(ikb::parse_shard("1"), ikb::InputError);
  // a qp-pdnn case costs less than a kdl-pinv one of the same length, a longer one more
  const ikb::Scenario sc = ikb::load_scenario(IKB_SOURCE_DIR "/scenarios/figure8.yaml");
  EXPECT_LT(ikb::case_cost(sc, "qp-pdnn"), ikb::case_cost(sc, "kdl-pinv"));
  // the weights are the registry entries' step_ns: every built-in solver has one
  for (const ikb::SolverEntry* e : ikb::solver_catalog()) EXPECT_GT(e->step_ns, 0.0) << e->name;
}

// `solver: [all]` is the catalog when the sweep is read: a solver added to the catalog (a plug-in,
// or a new built-in) joins every every-solver sweep of the report, each case its own run.
TEST(Sweep, AllSolversIncludesASolverAddedToTheCatalog) {
  // the catalog keeps a pointer to the entry, as to a plug-in's: it outlives the test
  static const ikb::SolverEntry probe = [] {
    ikb::SolverEntry e = ikb::solver_entry("dls");
    e.name = "probe-added-solver";
    e.section = "dls";  // its parameters are dls's
    return e;
  }();
  if (!ikb::find_solver(probe.name)) ikb::add_solver(probe);
  const ikb::Sweep sw = ikb::load_sweep(IKB_SOURCE_DIR "/scenarios/report/solvers.yaml");
  std::vector<std::string> solvers;
  for (const auto& c : sw.cases)
    if (std::find(solvers.begin(), solvers.end(), c.solver) == solvers.end()) solvers.push_back(c.solver);
  ASSERT_EQ(solvers.size(), ikb::solver_catalog().size());
  EXPECT_EQ(solvers.back(), "probe-added-solver");
  const auto probe_case = std::find_if(sw.cases.begin(), sw.cases.end(), [](const ikb::SweepCase& c) {
    return c.solver == "probe-added-solver";
  });
  const auto dls_case =
      std::find_if(sw.cases.begin(), sw.cases.end(), [](const ikb::SweepCase& c) { return c.solver == "dls"; });
  EXPECT_NE(probe_case->id, dls_case->id);  // its own case id: its own run, not dls's result
  const ikb::Scenario reach = ikb::load_scenario(IKB_SOURCE_DIR "/scenarios/kuka_lwr/reach.yaml");
  EXPECT_EQ(reach.solvers.back(), "probe-added-solver");  // a scenario's `solvers: [all]` too
}

TEST(Sweep, AFailingCaseIsRecordedAndRetriedOnlyOnRequest) {
  const fs::path dir = temp_dir("failed");
  std::ofstream(dir / "broken.urdf") << "<robot name='x'></robot>\n";
  const fs::path f = sweep_file(dir, "  urdf: [" IKB_MODELS_DIR "/kuka_lwr/kuka_lwr.urdf, " + (dir / "broken.urdf").string() +
                                         "]\n  solver: [kdl-wdls]\n");
  const std::string out = " --out " + (dir / "out").string();
  const auto r = ikbench("sweep " + f.string() + out);
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("1 case(s) failed"), std::string::npos) << r.output;
  const std::string csv = read(dir / "out" / "sweep.csv");
  EXPECT_NE(csv.find(",kdl-wdls,figure8,figure_eight,0.4,7.853981633974483,0.001,1,failed,,"), std::string::npos) << csv;
  EXPECT_NE(read(dir / "out" / "failed.csv").find("is not a valid URDF"), std::string::npos);
  const auto again = ikbench("sweep " + f.string() + out);
  EXPECT_NE(again.output.find("1 of them failed before: --retry-failed"), std::string::npos) << again.output;
  EXPECT_NE(again.output.find("ran 0,"), std::string::npos) << again.output;
  const auto retry = ikbench("sweep " + f.string() + " --retry-failed" + out);
  EXPECT_NE(retry.output.find("ran 1, skipped 1"), std::string::npos) << retry.output;
}

TEST(Sweep, TraceCsvWritesOneTracePerCase) {
  const fs::path dir = temp_dir("trace");
  const fs::path f = dir / "t.yaml";
  std::ofstream(f) << "scenario: " IKB_SOURCE_DIR "/scenarios/figure8.yaml\nduration: 0.1\ntrace: csv\n"
                      "grid: {solver: [dls]}\n";
  ASSERT_EQ(ikbench("sweep " + f.string() + " --out " + (dir / "out").string()).code, 0);
  const ikb::Sweep sw = ikb::load_sweep(f.string());
  const std::string trace = read(dir / "out" / "traces" / (sw.cases[0].id + ".csv"));
  EXPECT_EQ(trace.rfind("t,q1,", 0), 0u);
  EXPECT_EQ(std::count(trace.begin(), trace.end(), '\n'), 2101);  // header + 2 s approach + 0.1 s
}

}  // namespace
