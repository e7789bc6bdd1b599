#pragma once
// Runs the ikbench binary (IKB_CLI, from the build) with arguments and optional environment
// assignments, capturing its exit code and its stdout and stderr together.
#include <sys/wait.h>

#include <array>
#include <cstdio>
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

}  // namespace ikb::test
