#pragma once
#include <string>
#include <vector>

#include "ikb/runner/run.hpp"

namespace ikb {

// The comparison table `ikbench run` prints: one row per solver.
std::string comparison_table(const std::vector<Summary>& rows);

}  // namespace ikb
