#pragma once
// Progress of one long run on stderr: a line soon after the start, then every 5 s of wall time,
// with the rate (simulated seconds per wall-clock second),
// with the simulated time reached and an ETA. Short runs (fewer than kProgressSteps control steps) print nothing.
#include <string>

#include "ikb/runner/run.hpp"
#include "ikb/runner/scenario.hpp"

namespace ikb {

inline constexpr long long kProgressSteps = 1'000'000;

// A step hook for run(); empty (no hook, no cost) for short runs. It allocates nothing per step.
StepHook progress_hook(const Scenario& scenario, const std::string& solver);

}  // namespace ikb
