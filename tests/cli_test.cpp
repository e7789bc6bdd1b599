// The ikbench binary: exit codes, one-line messages, and no partial output on bad input.
#include <gtest/gtest.h>

#include "cli_runner.hpp"

#include <nlohmann/json.hpp>

#include "ikb/runner/metrics.hpp"
#include "ikb/runner/registry.hpp"
#include "ikb/runner/robots.hpp"
#include "ikb/runner/scenario_keys.hpp"
#include "ikb/trajectories/trajectory.hpp"

#include <algorithm>
#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace {

namespace fs = std::filesystem;

using ikb::test::ikbench;
using Result = ikb::test::CliResult;

fs::path temp_dir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("ikb_cli_test_" + name);
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

std::string scenario_text(const std::string& extra = "") {
  return ikb::test::paper_scenario_text("0.5") + extra;
}

TEST(Cli, HelpExplainsEveryOption) {
  const Result top = ikbench("--help");
  EXPECT_EQ(top.code, 0);
  EXPECT_NE(top.output.find("run"), std::string::npos);
  EXPECT_NE(top.output.find("list"), std::string::npos);
  const Result run = ikbench("run --help");
  EXPECT_EQ(run.code, 0);
  for (const char* opt : {"--solver", "--out", "scenario"}) EXPECT_NE(run.output.find(opt), std::string::npos) << opt;
}

// `ikbench --help` and every command's help name the docs page to read, and the page exists.
TEST(Cli, EveryHelpNamesAnExistingDocsPage) {
  for (const char* sub : {"", "run ", "render ", "sweep ", "merge ", "place ", "bench ", "list ", "schema ", "report ",
                          "check-solver "}) {
    const Result r = ikbench(std::string(sub) + "--help");
    EXPECT_EQ(r.code, 0) << sub;
    const std::size_t at = r.output.find("Documentation: ");
    ASSERT_NE(at, std::string::npos) << "'ikbench " << sub << "--help' names no docs page";
    std::istringstream words(r.output.substr(at));
    std::string word;
    int pages = 0;
    while (words >> word)
      if (word.rfind("docs/", 0) == 0) {
        word = word.substr(0, word.find(".md") + 3);
        EXPECT_TRUE(fs::is_regular_file(fs::path(IKB_SOURCE_DIR) / word)) << sub << "names " << word;
        ++pages;
      }
    EXPECT_GE(pages, 1) << sub;
  }
}

TEST(Cli, ListNamesEverySolver) {
  const Result r = ikbench("list");
  EXPECT_EQ(r.code, 0);
  EXPECT_NE(r.output.find("qp-pdnn"), std::string::npos);
  EXPECT_NE(r.output.find("dls"), std::string::npos);
}

// `list --json` is the catalogs as the code has them (scripts and the generated docs read it).
TEST(Cli, ListJsonHoldsEveryCatalog) {
  const Result r = ikbench("list --json");
  ASSERT_EQ(r.code, 0) << r.output;
  const nlohmann::json doc = nlohmann::json::parse(r.output);
  const auto names = [&](const char* list, const char* field) {
    std::vector<std::string> out;
    for (const auto& e : doc.at(list)) out.push_back(e.at(field).get<std::string>());
    return out;
  };
  std::vector<std::string> solvers, position, trajectories, robots, metrics, keys;
  for (const auto* s : ikb::solver_catalog()) solvers.push_back(s->name);
  for (const auto* s : ikb::position_solver_catalog()) position.push_back(s->name);
  for (const auto* t : ikb::trajectory_catalog()) trajectories.push_back(t->type);
  for (const auto& f : ikb::robot_folders(IKB_MODELS_DIR)) robots.push_back(f.name);
  for (const auto& m : ikb::metric_table()) metrics.push_back(m.key);
  for (const auto& k : ikb::scenario_keys()) keys.push_back(k.key);
  EXPECT_EQ(names("solvers", "name"), solvers);
  EXPECT_EQ(names("position_solvers", "name"), position);
  EXPECT_EQ(names("trajectories", "type"), trajectories);
  EXPECT_EQ(names("robots", "name"), robots);
  EXPECT_EQ(names("metrics", "key"), metrics);
  EXPECT_EQ(names("scenario_keys", "key"), keys);
  EXPECT_EQ(doc.at("metrics").at(0).at("unit"), ikb::metric_table()[0].unit);
  const auto& gamma = doc.at("solvers").at(0).at("params").at(0);  // qp-pdnn's γ
  EXPECT_EQ(gamma.at("key"), "gamma");
  EXPECT_EQ(gamma.at("unit"), "1/s");
}

TEST(Cli, RunWritesTheDesignFormatsAndNoTemporaryFiles) {
  const fs::path dir = temp_dir("ok");
  std::ofstream(dir / "s.yaml") << scenario_text();
  const Result r = ikbench("run " + (dir / "s.yaml").string() + " --out " + (dir / "out").string());
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("qp-pdnn"), std::string::npos) << r.output;
  for (const char* solver : {"qp-pdnn", "dls"}) {
    std::ifstream trace(dir / "out" / solver / "trace.csv");
    std::string header;
    std::getline(trace, header);
    EXPECT_EQ(header, "t,q1,q2,q3,q4,q5,q6,q7,dq1,dq2,dq3,dq4,dq5,dq6,dq7,x,y,z,xd,yd,zd,err,ke,ke_true,err_rot,"
                      "cmd_dq1,cmd_dq2,cmd_dq3,cmd_dq4,cmd_dq5,cmd_dq6,cmd_dq7");
    long rows = 0;
    for (std::string line; std::getline(trace, line);) ++rows;
    EXPECT_EQ(rows, 2500);  // 2 s approach + 0.5 s at 1 ms
    EXPECT_TRUE(fs::exists(dir / "out" / solver / "summary.json"));
  }
  for (const auto& e : fs::recursive_directory_iterator(dir / "out"))
    EXPECT_NE(e.path().extension(), ".tmp") << e.path();
}

TEST(Cli, BadScenarioExitsNonZeroWithOneLineAndNoOutput) {
  const fs::path dir = temp_dir("bad");
  std::ofstream(dir / "s.yaml") << scenario_text("dt_typo: 1\n");
  const Result r = ikbench("run " + (dir / "s.yaml").string() + " --out " + (dir / "out").string());
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.output.find((dir / "s.yaml").string()), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("dt_typo"), std::string::npos) << r.output;
  EXPECT_EQ(std::count(r.output.begin(), r.output.end(), '\n'), 1) << r.output;
  EXPECT_FALSE(fs::exists(dir / "out"));
}

TEST(Cli, UnknownSolverOnTheCommandLineListsTheValidOnes) {
  const fs::path dir = temp_dir("solver");
  std::ofstream(dir / "s.yaml") << scenario_text();
  const Result r = ikbench("run " + (dir / "s.yaml").string() + " --solver nope --out " + (dir / "out").string());
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.output.find("--solver: unknown solver 'nope'; valid: qp-pdnn, "), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(dir / "out"));
}

TEST(Cli, UnknownSiteListsTheSites) {
  const fs::path dir = temp_dir("site");
  std::string text = scenario_text();
  text.replace(text.find("site: ee"), 8, "site: tool0");
  std::ofstream(dir / "s.yaml") << text;
  const Result r = ikbench("run " + (dir / "s.yaml").string() + " --out " + (dir / "out").string());
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.output.find("site 'tool0' does not exist; sites: ee"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(dir / "out"));
}

TEST(Cli, MissingScenarioFile) {
  const Result r = ikbench("run /no/such.yaml");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.output.find("/no/such.yaml"), std::string::npos) << r.output;
}

TEST(Cli, UnwritableOutputFolderIsAClearError) {
  const fs::path dir = temp_dir("unwritable");
  std::ofstream(dir / "s.yaml") << scenario_text();
  std::ofstream(dir / "file") << "not a folder";
  const Result r = ikbench("run " + (dir / "s.yaml").string() + " --out " + (dir / "file" / "out").string());
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.output.find("cannot create output folder"), std::string::npos) << r.output;
}

}  // namespace
