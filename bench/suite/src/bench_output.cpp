// bench.json and bench.md (bench.hpp).
#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdio>

#include "ikb/core/version.hpp"
#include "ikb/suite/bench.hpp"

namespace ikb {
namespace {

using nlohmann::ordered_json;

ordered_json number(double v) { return std::isfinite(v) ? ordered_json(v) : ordered_json(nullptr); }
ordered_json vec(const Eigen::Vector3d& v) { return {number(v.x()), number(v.y()), number(v.z())}; }

const FamilyRule& rule_of(const std::string& family) {
  for (const auto& r : family_rules())
    if (r.family == family) return r;
  return family_rules().front();
}

std::string cell(double v, double scale, const char* format) {
  if (!std::isfinite(v)) return "–";
  char b[64];
  std::snprintf(b, sizeof b, format, v * scale);
  return b;
}

}  // namespace

std::string bench_json(const BenchPlan& plan, const std::vector<BenchResult>& results,
                       const std::vector<FamilyRanking>& ranking, double wall_s) {
  const Placement& p = plan.placement;
  ordered_json j;
  j["robot"] = p.robot;
  j["version"] = kVersion;
  j["wall_time_s"] = number(wall_s);
  j["placement"] = {{"reach_m", number(p.reach.radius)}, {"shoulder_m", vec(p.reach.shoulder)},
                    {"dexterous_points", p.region.points.size()}, {"seed", p.options.seed}};
  ordered_json paths = ordered_json::array();
  for (const PlacedPath& path : p.paths)
    paths.push_back({{"path", path.name}, {"family", to_string(path.family)}, {"type", path.type},
                     {"scale", number(path.scale)}, {"margin_m", number(path.margin)},
                     {"duration_s", number(path.duration)}, {"postures", path.postures.size()}, {"note", path.note}});
  j["paths"] = paths;
  ordered_json rules = ordered_json::array();
  for (const FamilyRule& r : family_rules())
    rules.push_back({{"family", r.family}, {"metric", r.error_metric}, {"tolerance", r.tolerance}, {"why", r.why}});
  j["rules"] = rules;
  ordered_json rows = ordered_json::array();
  for (const BenchResult& r : results) {
    std::string why;
    const bool ok = case_succeeds(r, &why);
    ordered_json row = {{"path", r.path}, {"family", r.family}, {"posture", r.posture}, {"solver", r.solver},
                        {"status", r.status}, {"diverged_reason", r.reason}, {"success", ok}, {"why_not", why}};
    for (const auto& [key, value] : r.metrics) row[key] = number(value);
    rows.push_back(std::move(row));
  }
  j["results"] = rows;
  ordered_json scores = ordered_json::array();
  for (const FamilyRanking& f : ranking) {
    ordered_json table = ordered_json::array();
    for (const SolverScore& s : f.scores)
      table.push_back({{"rank", s.rank}, {"solver", s.solver}, {"cases", s.cases}, {"succeeded", s.succeeded},
                       {"success_rate", number(s.success_rate)}, {"median_error", number(s.median_error)},
                       {"error_p10", number(s.error_lo)}, {"error_p90", number(s.error_hi)},
                       {"worst_error", number(s.worst_error)}, {"peak_speed_ratio", number(s.peak_speed_ratio)},
                       {"median_kinetic_energy_J", number(s.median_ke)},
                       {"solve_time_sgm_ns", number(s.solve_ns_sgm)}});
    scores.push_back({{"family", f.family}, {"metric", rule_of(f.family).error_metric}, {"pick", f.pick},
                      {"ranking", table}});
  }
  j["scores"] = scores;
  return j.dump(1) + "\n";
}

std::string bench_markdown(const BenchPlan& plan, const std::vector<FamilyRanking>& ranking, double wall_s) {
  const Placement& p = plan.placement;
  std::string out = "# ikbench bench " + p.robot + "\n\n";
  char line[1024];
  std::snprintf(line, sizeof line,
                "Reach R = %.3f m from the shoulder's arc; %zu dexterous points of %d sampled postures; %zu cases "
                "(paths × start postures × solvers) in %.0f s. The rule is in docs/benchmark.md; every number "
                "below is in bench.json.\n\n",
                p.reach.radius, p.region.points.size(), p.region.sampled, plan.sweep.cases.size(), wall_s);
  out += line;
  out += "| path | family | scale | margin [m] | postures | note |\n|---|---|---|---|---|---|\n";
  for (const PlacedPath& path : p.paths)
    out += "| " + path.name + " | " + to_string(path.family) + " | " + number_text(path.scale) + " | " +
           cell(path.margin, 1, "%.3f") + " | " + std::to_string(path.postures.size()) + " | " + path.note + " |\n";
  for (const FamilyRanking& f : ranking) {
    const FamilyRule& rule = rule_of(f.family);
    const bool pose = f.family == "pose_reaching";
    out += "\n## " + f.family + "\n\n";
    out += "**Pick " + f.pick + ".**\n\n";
    out += "A case succeeds when it completes without diverging" +
           std::string(pose ? "" : ", leaves no position or velocity limit") + " and its `" + rule.error_metric +
           "` is " + (pose ? "≥ " : "≤ ") + number_text(rule.tolerance) + " (" + rule.why + "). Ranked by success "
           "rate, then the median of that metric to " + number_text(pose ? 100 * rule.resolution : 1e3 * rule.resolution) +
           (pose ? " %" : rule.error_metric.find("rad") != std::string::npos ? " mrad" : " mm") +
           " (closer medians are a tie), then the solve time.\n\n";
    const char* unit = pose ? "[%]" : rule.error_metric.find("rad") != std::string::npos ? "[mrad]" : "[mm]";
    const double scale = pose ? 100 : 1e3;
    out += std::string("| rank | solver | success | median ") + unit + " | p10–p90 " + unit + " | worst " + unit +
           " | peak θ̇/θ̇max | KE [J] | " + (pose ? "query [µs]" : "solve [ns]") + " |\n|---|---|---|---|---|---|---|---|---|\n";
    for (const SolverScore& s : f.scores) {
      out += "| " + std::to_string(s.rank) + " | " + s.solver + " | " + std::to_string(s.succeeded) + "/" +
             std::to_string(s.cases) + " | " + cell(s.median_error, scale, "%.2f") + " | " +
             cell(s.error_lo, scale, "%.2f") + "–" + cell(s.error_hi, scale, "%.2f") + " | " +
             cell(s.worst_error, scale, "%.2f") + " | " + cell(s.peak_speed_ratio, 1, "%.2f") + " | " +
             cell(s.median_ke, 1, "%.4f") + " | " + cell(s.solve_ns_sgm, pose ? 1e-3 : 1, "%.0f") + " |\n";
    }
  }
  out += "\nFigures: figures/ (bench.html shows them beside these tables).\n";
  return out;
}

}  // namespace ikb
