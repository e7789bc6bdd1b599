#pragma once
// Sweeps (`ikbench sweep FILE`): one scenario run over the Cartesian product of parameter grids.
//
//   scenario: figure8.yaml          # relative to the sweep file
//   duration: 60                    # optional: overrides the scenario's duration in every case
//   trace: none                     # optional: none (default) or csv (DIR/traces/<id>.csv per case)
//   grid:                           # dotted scenario keys -> lists of values
//     trajectory.k: [0.1, 0.2]
//     solver: [qp-pdnn, dls]        # special: the one solver of the case
//     solver_params.qp-pdnn.gamma: [10, 50]
//
// Cases are the product in grid order, the first key varying slowest and the last fastest.
// Without a `solver` key the scenario's `solvers` list is the last (implicit) dimension. Every
// case is the scenario file's YAML with its values laid over it, read by load_scenario_with: the
// same checks as a scenario file, so every case is validated before anything runs. Each case has
// an id (case_id.hpp); grid points that resolve to the same case share it and run once.
#include <cstddef>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "ikb/runner/case_record.hpp"
#include "ikb/runner/isolation.hpp"
#include "ikb/runner/run.hpp"
#include "ikb/runner/scenario.hpp"
#include "ikb/runner/shard.hpp"

namespace ikb {

struct SweepCase {
  std::vector<std::string> values;  // one per Sweep::keys, as written in the sweep file
  Scenario scenario;                // the validated scenario of the case
  std::string solver;
  std::string id;                   // case_id(scenario, solver)
};

struct Sweep {
  std::string file;                 // the sweep file
  std::string name;                 // its stem
  std::string file_hash;            // of its bytes
  std::string scenario_file;        // the base scenario, resolved against the sweep file
  std::vector<std::string> keys;    // the swept keys, in grid order ("solver" included)
  std::vector<SweepCase> cases;
  bool traces = false;              // `trace: csv`
};

// Reads the sweep file and builds and validates every case. Throws InputError naming the sweep
// file, the grid key and what is wrong (for unknown keys: the valid keys).
Sweep load_sweep(const std::string& path);

// sweep.csv of these rows (case i's summary at i): the swept keys, the summary's descriptors, then
// every metric of the table that is not machine-dependent; what run_sweep_in assembles from the
// case files (a test compares the two).
std::string sweep_csv(const Sweep& sweep, const std::vector<Summary>& rows);

// ---- durable sweeps (sweep_dir.hpp): case files, resume, shards ------------------------------

// The grid as the sweep folder keeps it (grid.csv): the swept keys and, per grid point in grid
// order, its case id and its swept values as CSV text.
struct GridPoint {
  std::string id, values;
};
struct SweepGrid {
  std::vector<std::string> keys;
  std::vector<GridPoint> points;
};
SweepGrid sweep_grid(const Sweep& sweep);
std::string grid_csv(const SweepGrid& grid);
// Parses grid.csv; throws InputError naming `file`.
SweepGrid parse_grid_csv(const std::string& text, const std::string& file);

// DIR/sweep.manifest: what `ikbench merge` compares between shards.
struct SweepManifest {
  std::string version, name, file, file_hash, grid_hash;
  std::size_t cases = 0, unique = 0;
  Shard shard;
};
SweepManifest sweep_manifest(const Sweep& sweep, const SweepGrid& grid, const Shard& shard);
std::string manifest_text(const SweepManifest& m);
SweepManifest parse_manifest(const std::string& text, const std::string& file);

struct SweepTables {
  std::string csv, timing, failed;  // sweep.csv, sweep_timing.csv, failed.csv ("" if none failed)
  std::size_t failed_cases = 0;     // grid points whose case failed
};
// Assembles the tables from case records, in grid order. Every grid point's case must be there.
SweepTables sweep_tables(const SweepGrid& grid, const std::map<std::string, CaseRecord>& records);
// The keys as a CSV header fragment; DIR/sweep.csv, sweep_timing.csv and failed.csv (or none).
std::string keys_csv(const std::vector<std::string>& keys);
class SweepDir;
void write_tables(const SweepDir& dir, const SweepTables& tables);

struct SweepRunOptions {
  unsigned jobs = 0;
  Shard shard;                // the shard to run (whole by default)
  bool fresh = false;         // start over: remove the folder's cases first
  bool retry_failed = false;  // run the cases that failed before again (crashes and time-outs too)
  bool progress = true;
  double case_timeout_s = kDefaultCaseTimeout;  // isolation.hpp: a case's worker killed after this
  double step_timeout_s = kDefaultStepTimeout;  // ... or after one solve this long
};
struct SweepReport {
  std::size_t grid_points = 0, unique_cases = 0, in_shard = 0;
  std::size_t skipped_done = 0, skipped_failed = 0, ran = 0, failed_now = 0;
  std::size_t failed_cases = 0;  // grid points with a failed case in sweep.csv (whole sweeps)
  bool wrote_tables = false;     // sweep.csv & co. written (whole sweeps only)
};
// Runs the shard's cases that DIR does not hold yet, each in a worker process (isolation.hpp) and
// written to DIR/cases/<id>.case as it finishes (a failing case: its error, not an exception; a
// crash, exit or time-out of its worker: that, with where it happened); an output file that
// cannot be written stops the sweep (OutputError). Then, for a whole sweep, writes
// sweep.csv, sweep_timing.csv and failed.csv from the case files.
SweepReport run_sweep_in(const Sweep& sweep, const std::filesystem::path& dir, const SweepRunOptions& options);

// `ikbench merge DIR...`: checks that the inputs are shards of one sweep (same version, sweep file
// hash and grid, distinct shards of the same N) and hold every case of the grid exactly once, then
// writes OUT as a whole sweep's folder (cases linked or copied, sweep.csv & co.). Throws
// InputError listing what differs, or the missing and duplicated case ids with their grid values.
SweepReport merge_sweeps(const std::vector<std::filesystem::path>& inputs, const std::filesystem::path& out);

}  // namespace ikb
