#include "ikb/runner/shard.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <numeric>
#include <system_error>

#include "ikb/core/error.hpp"
#include "ikb/runner/registry.hpp"
#include "ikb/runner/step_builder.hpp"

namespace ikb {
namespace {

bool parse_size(const std::string& s, std::size_t& v) {
  const auto res = std::from_chars(s.data(), s.data() + s.size(), v);
  return !s.empty() && res.ec == std::errc() && res.ptr == s.data() + s.size();
}

constexpr double kUnknownStepNs = 1000;  // a solver whose entry gives no step_ns (a plug-in's)
constexpr double kLoopNs = 300;          // the loop's own work per step: the energy, the trace row, the metrics
constexpr double kPhysicsNs = 2000;      // one mj_step with gravity compensation (dynamic mode)

}  // namespace

Shard parse_shard(const std::string& text, const std::string& option) {
  const auto slash = text.find('/');
  Shard s;
  if (slash == std::string::npos || !parse_size(text.substr(0, slash), s.index) ||
      !parse_size(text.substr(slash + 1), s.count) || s.count < 1 || s.count > kMaxShards || s.index >= s.count)
    throw InputError(option + ": '" + text + "': must be I/N with integers 0 <= I < N <= " +
                     std::to_string(kMaxShards) + " (shard I of N, counted from 0), e.g. 0/3");
  return s;
}

double case_cost(const Scenario& sc, const std::string& solver) {
  // pose reaching: each query costs at most its time limit (the failures cost it in full)
  if (sc.task == Task::pose_reaching) return sc.pose_reaching.samples * sc.pose_reaching.time_limit_s * 1e9;
  const StepCounts n = step_counts(sc);
  const double step_ns = solver_entry(solver).step_ns;
  const double per_step = (step_ns > 0 ? step_ns : kUnknownStepNs) + kLoopNs +
                          (sc.mode == Mode::dynamic ? kPhysicsNs * sc.dynamic.substeps : 0.0);
  return static_cast<double>(n.total) * per_step;
}

std::vector<std::size_t> split_cases(const std::vector<double>& costs, std::size_t shards) {
  std::vector<std::size_t> order(costs.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return costs[a] > costs[b]; });
  std::vector<double> load(std::max<std::size_t>(shards, 1), 0.0);
  std::vector<std::size_t> shard(costs.size(), 0);
  for (const std::size_t c : order) {
    const auto least = std::min_element(load.begin(), load.end());  // the first of equal loads
    shard[c] = static_cast<std::size_t>(least - load.begin());
    *least += costs[c];
  }
  return shard;
}

}  // namespace ikb
