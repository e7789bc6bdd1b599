#include "case_limits.hpp"

#include "ikb/core/param_spec.hpp"

namespace ikb::cli {

void add_case_limit_options(CLI::App& command, CaseLimits& limits) {
  command
      .add_option("--case-timeout", limits.case_timeout_s,
                  "Seconds a case may run before its worker is killed and the case recorded as a time-out (0: no "
                  "limit; default: one hour)")
      ->check(CLI::Range(0.0, 1e7));
  command
      .add_option("--step-timeout", limits.step_timeout_s,
                  "Seconds one solve may take before the case's worker is killed and the case recorded as a "
                  "time-out (0: no limit; default: 10)")
      ->check(CLI::Range(0.0, 1e7));
}

std::string case_limit_arguments(const CaseLimits& limits) {
  std::string out;
  if (limits.case_timeout_s != kDefaultCaseTimeout) out += " --case-timeout " + number_text(limits.case_timeout_s);
  if (limits.step_timeout_s != kDefaultStepTimeout) out += " --step-timeout " + number_text(limits.step_timeout_s);
  return out;
}

}  // namespace ikb::cli
