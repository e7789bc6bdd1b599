// `ikbench merge DIR... --out OUT` (sweep.hpp, merge_sweeps): shards of one sweep into one folder.
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "ikb/core/error.hpp"
#include "ikb/core/version.hpp"
#include "ikb/runner/case_id.hpp"
#include "ikb/runner/sweep.hpp"
#include "ikb/runner/sweep_dir.hpp"

namespace ikb {

namespace fs = std::filesystem;

namespace {

struct Input {
  fs::path dir;
  SweepManifest manifest;
  std::map<std::string, CaseRecord> cases;
};

// Input `x` against the first one: the same sweep file, grid and split, a shard not given yet.
void check_same_sweep(const std::vector<Input>& in, const Input& x, const fs::path& mf) {
  const SweepManifest& a = in.front().manifest;
  const SweepManifest& b = x.manifest;
  const std::string vs = " differs from " + (in.front().dir / "sweep.manifest").string() + "'s";
  if (b.file_hash != a.file_hash || b.name != a.name)
    throw InputError(mf.string() + ": file_hash: the sweep file (" + b.name + ", " + b.file_hash + ")" + vs + " (" +
                     a.name + ", " + a.file_hash + "): shards of different sweeps");
  if (b.grid_hash != a.grid_hash)
    throw InputError(mf.string() + ": grid_hash " + b.grid_hash + vs + " " + a.grid_hash +
                     ": the same sweep file resolved to other cases (a scenario or model changed between shards)");
  if (b.shard.count != a.shard.count)
    throw InputError(mf.string() + ": shard " + b.shard.text() + vs + " " + a.shard.text() +
                     ": every input must be a shard of the same split");
  for (const auto& y : in)
    if (y.manifest.shard.index == b.shard.index)
      throw InputError(mf.string() + ": shard " + b.shard.text() + " given twice (also " + y.dir.string() + ")");
}

// The inputs, each a sweep folder of this version and one split; the grid from the first.
std::vector<Input> read_inputs(const std::vector<fs::path>& inputs, SweepGrid& grid) {
  std::vector<Input> in;
  for (const auto& d : inputs) {
    const fs::path mf = d / "sweep.manifest";
    if (!fs::is_regular_file(mf))
      throw InputError(d.string() + ": not a sweep folder (no sweep.manifest): give the --out folders of "
                       "`ikbench sweep FILE --shard I/N`");
    Input x{d, parse_manifest(read_file_text(mf), mf.string()), {}};
    if (x.manifest.version != kVersion)
      throw InputError(mf.string() + ": version: written by ikbench " + x.manifest.version + ", this is " + kVersion +
                       ": merge with the version that ran the shards");
    if (!in.empty()) {
      check_same_sweep(in, x, mf);
    } else {
      grid = parse_grid_csv(read_file_text(d / "grid.csv"), (d / "grid.csv").string());
      if (hex16(fnv1a64(grid_csv(grid))) != x.manifest.grid_hash)
        throw InputError((d / "grid.csv").string() + ": does not match its sweep.manifest's grid_hash");
    }
    x.cases = read_case_files(d);
    in.push_back(std::move(x));
  }
  return in;
}

// Every distinct case of the grid exactly once over the inputs: its record and the input that
// holds it; else an InputError naming at most 10 missing and 10 repeated cases.
void pick_cases(const SweepGrid& grid, const std::vector<Input>& in, std::map<std::string, CaseRecord>& records,
                std::map<std::string, const Input*>& source) {
  std::map<std::string, const GridPoint*> first;
  for (const auto& p : grid.points) first.emplace(p.id, &p);
  std::string missing, duplicated;
  std::size_t n_missing = 0, n_dup = 0;
  for (const auto& [id, p] : first) {
    std::vector<const Input*> where;
    for (const auto& x : in)
      if (x.cases.count(id)) where.push_back(&x);
    if (where.empty() && n_missing++ < 10) missing += (n_missing > 1 ? ", " : " ") + id + " (" + p->values + ")";
    if (where.size() > 1 && n_dup++ < 10) {
      duplicated += (n_dup > 1 ? ", " : " ") + id + " (" + p->values + ") in";
      for (const auto* x : where) duplicated.append(" ").append(x->dir.string());
    }
    if (where.size() == 1) {
      records.emplace(id, where.front()->cases.at(id));
      source.emplace(id, where.front());
    }
  }
  if (!n_missing && !n_dup) return;
  std::string msg = "merge: ";  // one line: id (grid values: keys) for at most 10 of each
  if (n_missing)
    msg += std::to_string(n_missing) + " of " + std::to_string(first.size()) + " cases missing, id (" +
           keys_csv(grid.keys) + "):" + missing + (n_missing > 10 ? ", ..." : "") + "; ";
  if (n_dup)
    msg += std::to_string(n_dup) + " cases in more than one input:" + duplicated + (n_dup > 10 ? ", ..." : "") + "; ";
  throw InputError(msg + "run (or resume) the missing shards, or leave out the folder that repeats one");
}

}  // namespace

SweepReport merge_sweeps(const std::vector<fs::path>& inputs, const fs::path& out) {
  if (inputs.empty()) throw InputError("merge: give at least one sweep folder");
  SweepGrid grid;
  const std::vector<Input> in = read_inputs(inputs, grid);
  std::map<std::string, CaseRecord> records;
  std::map<std::string, const Input*> source;
  pick_cases(grid, in, records, source);
  SweepReport rep;
  rep.grid_points = grid.points.size();
  rep.unique_cases = records.size();
  SweepDir dir(out, false);
  const auto have = dir.read_cases();
  for (const auto& [id, x] : source) {
    if (have.count(id)) continue;  // already there (OUT is an input, or merged before)
    const fs::path src = fs::absolute(x->dir / "cases" / (id + ".case")), link = dir.path() / "cases" / (".tmp" + temp_suffix() + ".case");
    std::error_code ec;
    fs::create_hard_link(src, link, ec);
    if (!ec) fs::rename(link, dir.path() / "cases" / (id + ".case"), ec);
    if (ec) {
      fs::remove(link, ec);
      dir.write_case(records.at(id));  // another filesystem: written anew
    }
  }
  SweepManifest m = in.front().manifest;
  m.shard = Shard{};
  dir.write_file("grid.csv", grid_csv(grid));
  dir.write_file("sweep.manifest", manifest_text(m));
  const SweepTables t = sweep_tables(grid, records);
  write_tables(dir, t);
  rep.failed_cases = t.failed_cases;
  rep.wrote_tables = true;
  rep.in_shard = records.size();
  return rep;
}

}  // namespace ikb
