// The results of `ikbench bench` and the one scoring rule (docs/benchmark.md "Scoring").
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>

#include "ikb/core/param_spec.hpp"
#include "ikb/suite/bench.hpp"

namespace ikb {
namespace {

// The fields of one CSV line (quoted fields may hold commas and doubled quotes).
std::vector<std::string> csv_fields(const std::string& line) {
  std::vector<std::string> out(1);
  bool quoted = false;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quoted) {
      if (c == '"' && i + 1 < line.size() && line[i + 1] == '"') out.back() += '"', ++i;
      else if (c == '"') quoted = false;
      else out.back() += c;
    } else if (c == '"') {
      quoted = true;
    } else if (c == ',') {
      out.emplace_back();
    } else {
      out.back() += c;
    }
  }
  return out;
}

double number_or_nan(const std::string& s) {
  if (s.empty()) return NAN;
  char* end = nullptr;
  const double v = std::strtod(s.c_str(), &end);
  return end && *end == '\0' ? v : NAN;
}

double quantile(std::vector<double> v, double q) {
  if (v.empty()) return NAN;
  std::sort(v.begin(), v.end());
  const double pos = q * static_cast<double>(v.size() - 1);
  const auto i = static_cast<std::size_t>(pos);
  return i + 1 < v.size() ? v[i] + (pos - static_cast<double>(i)) * (v[i + 1] - v[i]) : v[i];
}

constexpr double kTimeShift = 100;  // ns: the shift of the geometric mean of solve times

}  // namespace

double BenchResult::metric(const std::string& key) const {
  for (const auto& [k, v] : metrics)
    if (k == key) return v;
  return NAN;
}

std::vector<BenchResult> bench_results(const BenchPlan& plan, const std::map<std::string, CaseRecord>& records) {
  const std::vector<std::string> columns = csv_fields(result_columns());
  std::vector<std::string> timing = csv_fields(timing_columns());  // "", then the keys
  std::vector<BenchResult> out;
  for (std::size_t i = 0; i < plan.sweep.cases.size(); ++i) {
    const SweepCase& c = plan.sweep.cases[i];
    BenchResult r;
    r.path = plan.case_path[i];
    r.family = plan.case_family[i];
    r.posture = plan.case_posture[i];
    r.solver = c.solver;
    const auto it = records.find(c.id);
    if (it == records.end() || it->second.failed) {
      r.failed = true;
      r.status = "failed";
      r.reason = it == records.end() ? "not run" : it->second.error;
      out.push_back(std::move(r));
      continue;
    }
    const std::vector<std::string> f = csv_fields(it->second.row);
    for (std::size_t k = 0; k < columns.size() && k < f.size(); ++k) {
      if (columns[k] == "status") r.status = f[k];
      else if (columns[k] == "diverged_reason") r.reason = f[k];
      else if (k >= 9) r.metrics.emplace_back(columns[k], number_or_nan(f[k]));
    }
    const std::vector<std::string> t = csv_fields(it->second.timing);
    for (std::size_t k = 1; k < timing.size() && k < t.size(); ++k) r.metrics.emplace_back(timing[k], number_or_nan(t[k]));
    out.push_back(std::move(r));
  }
  return out;
}

const std::vector<FamilyRule>& family_rules() {
  static const std::vector<FamilyRule> rules{
      {"tracking", "max_error_m", 0.02,
       "2 cm at worst after the approach: 5 % of the 0.3-0.4 m paths; the paper's QP network peaks at 18.6 mm "
       "on its figure-eight", 1e-4},
      {"stretch", "mean_error_reachable_m", 0.02,
       "2 cm on average while the target is reachable: the error beyond the reach is the geometry's, not the "
       "solver's", 1e-4},
      {"wrist", "max_rotation_error_rad", 0.05,
       "0.05 rad (2.9 deg) at worst: the flange's orientation is the task, through the wrist's alignment", 1e-4},
      {"pose_reaching", "solve_rate", 0.99,
       "a solver reaches at least 99 % of the targets within 5 ms each (TRAC-IK's protocol: KDL reaches "
       "about 70 % on 7-joint arms)", 1e-3},
  };
  return rules;
}

bool case_succeeds(const BenchResult& r, std::string* why) {
  const auto say = [&](const std::string& s) {
    if (why) *why = s;
    return false;
  };
  if (r.failed) return say("failed: " + r.reason);
  if (r.status == "diverged") return say("diverged: " + r.reason);
  const auto rule = std::find_if(family_rules().begin(), family_rules().end(),
                                 [&](const FamilyRule& f) { return f.family == r.family; });
  if (rule == family_rules().end()) return say("no rule for family " + r.family);
  const double e = r.metric(rule->error_metric);
  if (r.family == "pose_reaching") {
    if (!(e >= rule->tolerance)) return say(rule->error_metric + " " + number_text(e) + " < " + number_text(rule->tolerance));
    return true;
  }
  if (r.metric("position_limit_violations") > 0) return say("left its position limits");
  if (r.metric("velocity_limit_violations") > 0) return say("left its velocity limits");
  if (!(e <= rule->tolerance)) return say(rule->error_metric + " " + number_text(e) + " > " + number_text(rule->tolerance));
  return true;
}

std::vector<FamilyRanking> score_bench(const std::vector<BenchResult>& results) {
  std::vector<FamilyRanking> out;
  for (const FamilyRule& rule : family_rules()) {
    FamilyRanking fam;
    fam.family = rule.family;
    std::vector<std::string> solvers;
    for (const auto& r : results)
      if (r.family == rule.family && std::find(solvers.begin(), solvers.end(), r.solver) == solvers.end())
        solvers.push_back(r.solver);
    for (const std::string& solver : solvers) {
      SolverScore s;
      s.family = rule.family;
      s.solver = solver;
      std::vector<double> errors, kes;
      double log_sum = 0;
      int timed = 0;
      for (const auto& r : results) {
        if (r.family != rule.family || r.solver != solver) continue;
        ++s.cases;
        s.succeeded += case_succeeds(r);
        const double e = r.metric(rule.family == "pose_reaching" ? "solve_rate" : rule.error_metric);
        if (std::isfinite(e)) errors.push_back(e);
        const double ke = r.metric("mean_kinetic_energy");
        if (std::isfinite(ke)) kes.push_back(ke);
        const double speed = r.metric("peak_joint_speed_ratio");
        if (std::isfinite(speed)) s.peak_speed_ratio = std::isnan(s.peak_speed_ratio) ? speed : std::max(s.peak_speed_ratio, speed);
        const double ns = r.metric(rule.family == "pose_reaching" ? "mean_query_time_s" : "solve_time_ns_mean");
        const double scaled = rule.family == "pose_reaching" ? ns * 1e9 : ns;
        if (std::isfinite(scaled) && scaled >= 0) log_sum += std::log(scaled + kTimeShift), ++timed;
      }
      s.success_rate = s.cases ? static_cast<double>(s.succeeded) / s.cases : 0;
      s.median_error = quantile(errors, 0.5);
      s.error_lo = quantile(errors, 0.1);
      s.error_hi = quantile(errors, 0.9);
      s.worst_error = errors.empty() ? NAN
                      : rule.family == "pose_reaching" ? *std::min_element(errors.begin(), errors.end())
                                                       : *std::max_element(errors.begin(), errors.end());
      s.median_ke = quantile(kes, 0.5);
      s.solve_ns_sgm = timed ? std::exp(log_sum / timed) - kTimeShift : NAN;
      fam.scores.push_back(s);
    }
    // rank: success rate, then the median error to the family's resolution (the larger solve rate
    // for pose reaching), then the solve time; missing values last
    const bool higher_better = rule.family == "pose_reaching";
    const auto error_key = [&](const SolverScore& x) -> double {
      if (std::isnan(x.median_error)) return INFINITY;
      const double k = std::round(x.median_error / rule.resolution);
      return higher_better ? -k : k;
    };
    const auto time_key = [](const SolverScore& x) -> double { return std::isnan(x.solve_ns_sgm) ? INFINITY : x.solve_ns_sgm; };
    std::stable_sort(fam.scores.begin(), fam.scores.end(), [&](const SolverScore& a, const SolverScore& b) {
      if (a.success_rate != b.success_rate) return a.success_rate > b.success_rate;
      if (error_key(a) != error_key(b)) return error_key(a) < error_key(b);
      return time_key(a) < time_key(b);
    });
    for (std::size_t i = 0; i < fam.scores.size(); ++i) fam.scores[i].rank = static_cast<int>(i + 1);
    if (!fam.scores.empty()) {
      const SolverScore& a = fam.scores.front();
      const auto pct = [](double r) { return number_text(std::round(r * 1000) / 10) + " %"; };
      // the median in the family's unit: mm, mrad or % of the targets
      const auto shown = [&](double v) {
        char b[48];
        if (higher_better) std::snprintf(b, sizeof b, "%.2f %%", 100 * v);
        else if (rule.error_metric.find("rad") != std::string::npos) std::snprintf(b, sizeof b, "%.2f mrad", 1e3 * v);
        else std::snprintf(b, sizeof b, "%.2f mm", 1e3 * v);
        return std::string(b);
      };
      std::string why = a.solver + ": it succeeds in " + std::to_string(a.succeeded) + " of " + std::to_string(a.cases) +
                        " cases (" + pct(a.success_rate) + ")";
      if (fam.scores.size() > 1) {
        const SolverScore& b = fam.scores[1];
        const auto ns = [](double v) { return number_text(std::round(v)) + " ns"; };
        why += b.success_rate < a.success_rate
                   ? ", more than any other (next: " + b.solver + ", " + pct(b.success_rate) + ")"
               : error_key(a) != error_key(b)
                   ? ", as many as " + b.solver + ", with the " +
                         (higher_better ? "higher median solve rate" : "smaller median error") + " (" +
                         shown(a.median_error) + " against " + shown(b.median_error) + ")"
                   : ", as many as " + b.solver + ", with the same median error (" + shown(a.median_error) +
                         ") and the shorter solve time (" + ns(a.solve_ns_sgm) + " against " + ns(b.solve_ns_sgm) + ")";
      }
      if (a.succeeded == 0) why = "no solver succeeds in any case of this family; " + a.solver + " comes closest";
      fam.pick = why;
    }
    if (!fam.scores.empty()) out.push_back(std::move(fam));
  }
  return out;
}

}  // namespace ikb
