#pragma once
// Splitting a sweep's cases into N shards (`ikbench sweep FILE --shard I/N`): deterministic (the
// same grid gives the same split on every machine) and balanced by expected cost, with the
// longest-processing-time-first rule: cases by decreasing cost (ties: grid order) each go to the
// shard with the least cost so far (ties: the lowest index). LPT's makespan is at most 4/3 of the
// best split's.
#include <cstddef>
#include <string>
#include <vector>

#include "ikb/runner/scenario.hpp"

namespace ikb {

struct Shard {
  std::size_t index = 0, count = 1;  // I and N of I/N
  bool whole() const { return count == 1; }
  std::string text() const { return std::to_string(index) + "/" + std::to_string(count); }
};

// "I/N" with 0 <= I < N <= kMaxShards; throws InputError naming `option` and what is allowed.
inline constexpr std::size_t kMaxShards = 100000;
Shard parse_shard(const std::string& text, const std::string& option = "--shard");

// Expected cost of a case in nanoseconds of one core: control steps × (the solver's step cost +
// the loop's own, physics substeps in dynamic mode). A solver's step cost is its entry's
// `step_ns` (SolverEntry: the full control step measured by ikb_micro, README
// "Microbenchmarks"); an entry without one (0, e.g. a plug-in's) counts 1000 ns.
double case_cost(const Scenario& scenario, const std::string& solver);

// shard[i] of case i (LPT as above).
std::vector<std::size_t> split_cases(const std::vector<double>& costs, std::size_t shards);

}  // namespace ikb
