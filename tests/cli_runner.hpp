#pragma once
// Runs the ikbench binary (IKB_CLI, from the build) with arguments and optional environment
// assignments, capturing its exit code and its stdout and stderr together.
#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>

namespace ikb::test {

struct CliResult {
  int code;
  std::string output;
};

inline CliResult ikbench(const std::string& args, const std::string& env = "") {
  const std::string cmd = env + " " + std::string(IKB_CLI) + " " + args + " 2>&1";
  FILE* pipe = popen(cmd.c_str(), "r");
  std::string out;
  std::array<char, 4096> buf;
  while (size_t n = fread(buf.data(), 1, buf.size(), pipe)) out.append(buf.data(), n);
  const int status = pclose(pipe);
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, out};
}

// scenarios/figure8.yaml with its model paths made absolute and `duration` replaced, so that a
// copy written anywhere runs (short) as the paper's scenario.
inline std::string paper_scenario_text(const std::string& duration) {
  std::ifstream in(IKB_SOURCE_DIR "/scenarios/figure8.yaml");
  std::stringstream ss;
  ss << in.rdbuf();
  std::string s = ss.str();
  const std::string rel = "../models/";
  for (auto pos = s.find(rel); pos != std::string::npos; pos = s.find(rel))
    s.replace(pos, rel.size(), IKB_MODELS_DIR "/");
  s.replace(s.find("duration: 60"), 12, "duration: " + duration);
  return s;
}

}  // namespace ikb::test
