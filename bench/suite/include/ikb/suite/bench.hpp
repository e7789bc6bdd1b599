#pragma once
// `ikbench bench ROBOT` (docs/benchmark.md): the standard paths placed on the robot, every solver
// from every start posture, as one sweep in DIR/sweep/ (case files: a rerun resumes, --shard splits),
// then the scores.
//   DIR/place.yaml          the placement (ikbench place)
//   DIR/scenarios/*.yaml    one scenario per path and start posture (extends robot.yaml)
//   DIR/sweep/              the sweep folder (cases/, sweep.csv, sweep_timing.csv)
//   DIR/bench.json          results (one record per case) and scores
//   DIR/bench.md            the ranked tables, per path family, with the rule beside them
#include <filesystem>
#include <string>
#include <vector>

#include "ikb/place/placement.hpp"
#include "ikb/runner/sweep.hpp"

namespace ikb {

struct BenchPlan {
  Placement placement;
  Sweep sweep;  // keys: path, posture, solver
  std::vector<std::string> case_path, case_family;  // per case
  std::vector<int> case_posture;
};

// Loads the robot of `robot_fragment` as DIR/scenarios/robot.yaml would, from a scratch folder
// beside DIR at the same depth (removed after), so that a bad robot (an unknown link, an unreadable
// URDF) is refused before anything is written. Throws InputError naming `source` (the ROBOT
// argument as given) rather than the scratch file.
void check_robot_fragment(const std::string& robot_fragment, const std::filesystem::path& dir,
                          const std::string& source);

// Writes DIR/scenarios/robot.yaml (`robot_fragment`, YAML text of the robot's keys), loads the
// robot from it, places the standard paths and writes DIR/place.yaml (`ikbench place`).
Placement place_in(const std::string& robot_label, const std::string& robot_fragment, const std::filesystem::path& dir,
                   const PlaceOptions& options);

// place_in, then a scenario per path and posture, and builds the sweep over them
// with `solvers` (velocity solvers) and `position_solvers` (pose reaching; none: no pose-reaching
// case). `pose_samples`: queries of the pose-reaching set.
BenchPlan plan_bench(const std::string& robot_label, const std::string& robot_fragment, const std::filesystem::path& dir,
                     const PlaceOptions& options, const std::vector<std::string>& solvers,
                     const std::vector<std::string>& position_solvers, int pose_samples);

// One case as bench.json holds it: path, family, posture, solver, status and the metrics.
struct BenchResult {
  std::string path, family, solver, status, reason;
  int posture = 0;
  bool failed = false;
  std::vector<std::pair<std::string, double>> metrics;  // sweep.csv's metrics, then the timing ones
  double metric(const std::string& key) const;           // NaN if absent
};
std::vector<BenchResult> bench_results(const BenchPlan& plan, const std::map<std::string, CaseRecord>& records);

// The scoring rule (docs/benchmark.md "Scoring").
struct FamilyRule {
  std::string family;
  std::string error_metric;  // the error judged, and its tolerance
  double tolerance = 0;
  std::string why;           // the tolerance's reason, one line
  double resolution = 0;     // medians that agree to this are a tie (the solve time decides)
};
const std::vector<FamilyRule>& family_rules();
bool case_succeeds(const BenchResult& r, std::string* why = nullptr);

struct SolverScore {
  std::string family, solver;
  int cases = 0, succeeded = 0;
  double success_rate = 0;
  double median_error = NAN, worst_error = NAN, error_lo = NAN, error_hi = NAN;  // m; lo/hi: 10th/90th pct
  double peak_speed_ratio = NAN;   // max over cases of peak |θ̇ᵢ|/θ̇maxᵢ
  double median_ke = NAN;          // J (H-weighted mean kinetic energy)
  double solve_ns_sgm = NAN;       // shifted geometric mean of the mean solve time (shift 100 ns)
  int rank = 0;
};
struct FamilyRanking {
  std::string family;
  std::vector<SolverScore> scores;  // ranked
  std::string pick;                 // which solver to pick and why, from the data
};
std::vector<FamilyRanking> score_bench(const std::vector<BenchResult>& results);

std::string bench_json(const BenchPlan& plan, const std::vector<BenchResult>& results,
                       const std::vector<FamilyRanking>& ranking, double wall_s);
std::string bench_markdown(const BenchPlan& plan, const std::vector<FamilyRanking>& ranking, double wall_s);

}  // namespace ikb
