#include "ikb/runner/shard.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <map>
#include <numeric>
#include <system_error>

#include "ikb/core/error.hpp"
#include "ikb/runner/step_builder.hpp"

namespace ikb {
namespace {

bool parse_size(const std::string& s, std::size_t& v) {
  const auto res = std::from_chars(s.data(), s.data() + s.size(), v);
  return !s.empty() && res.ec == std::errc() && res.ptr == s.data() + s.size();
}

// ns per control step of each solver's full step (kinematics, Jacobian, eqs. 30 and 10, solve),
// ikb_micro BM_FullControlStep on this project's reference machine.
double solver_step_ns(const std::string& solver) {
  static const std::map<std::string, double, std::less<>> ns{
      {"qp-pdnn", 559},   {"qp-exact", 884},       {"dls", 1200},     {"pinv", 1841},
      {"transpose", 517}, {"rtk", 1003},           {"nullspace-ke", 1967},
      {"kdl-pinv", 11574}, {"kdl-wdls", 3882},     {"kdl-nso", 6237}};
  const auto it = ns.find(solver);
  return it == ns.end() ? ns.at("dls") : it->second;
}

constexpr double kLoopNs = 1000;     // the loop's own work per step: M(θ), the trace row, the metrics
constexpr double kPhysicsNs = 2000;  // one mj_step with gravity compensation (dynamic mode)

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
  const StepCounts n = step_counts(sc);
  const double per_step = solver_step_ns(solver) + kLoopNs +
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
