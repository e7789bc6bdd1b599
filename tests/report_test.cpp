// `ikbench report`: bad inputs only (the full report takes about a minute and is not run here).
#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "cli_runner.hpp"

namespace fs = std::filesystem;
using ikb::test::ikbench;

namespace {

fs::path fresh_dir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("ikb_report_test_" + name + "_" + std::to_string(getpid()));
  fs::remove_all(d);
  return d;
}

int lines(const std::string& s) {
  int n = 0;
  for (char c : s) n += c == '\n';
  return n;
}

}  // namespace

TEST(Report, MissingScriptExitsTwoWithOneLineAndCreatesNothing) {
  const fs::path out = fresh_dir("missing");
  const fs::path script = out.parent_path() / "no_such_dir_ikb" / "report.py";
  const auto r = ikbench("report --out " + out.string(), "IKB_REPORT_SCRIPT=" + script.string());
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_EQ(lines(r.output), 1) << r.output;
  EXPECT_EQ(r.output.rfind("ikbench: error: report: ", 0), 0u) << r.output;
  EXPECT_NE(r.output.find(script.string()), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(out));
}

TEST(Report, MissingScriptLeavesAnExistingFolderUntouched) {
  const fs::path out = fresh_dir("existing");
  fs::create_directories(out);
  std::ofstream(out / "keep.txt") << "previous report\n";
  const auto r = ikbench("report --out " + out.string() + " --jobs 1", "IKB_REPORT_SCRIPT=/nonexistent/report.py");
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("ikbench: error: report: "), std::string::npos) << r.output;
  int entries = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(out)) ++entries;
  EXPECT_EQ(entries, 1);  // keep.txt only: no data/, no .report-tmp-*
  EXPECT_TRUE(fs::exists(out / "keep.txt"));
  fs::remove_all(out);
}

TEST(Report, BadJobsIsAUsageError) {
  const fs::path out = fresh_dir("jobs");
  const auto r = ikbench("report --jobs 0 --out " + out.string());
  EXPECT_NE(r.code, 0) << r.output;
  EXPECT_FALSE(fs::exists(out));
}
