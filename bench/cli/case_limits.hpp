#pragma once
// --case-timeout and --step-timeout: the limits of a case run in a worker process (sweep, bench;
// ikb/runner/isolation.hpp), and their text for the commands a Slurm task runs.
#include <CLI/CLI.hpp>
#include <string>

#include "ikb/runner/isolation.hpp"

namespace ikb::cli {

struct CaseLimits {
  double case_timeout_s = kDefaultCaseTimeout;
  double step_timeout_s = kDefaultStepTimeout;
};

void add_case_limit_options(CLI::App& command, CaseLimits& limits);
// " --case-timeout S --step-timeout S" for the limits that differ from the defaults ("" if none).
std::string case_limit_arguments(const CaseLimits& limits);

}  // namespace ikb::cli
