#include "ikb/runner/sweep_dir.hpp"

#include <cstdio>
#include <fstream>
#include <functional>
#include <iterator>
#include <system_error>

#include "ikb/core/error.hpp"
#include "ikb/core/atomic_file.hpp"
#include "ikb/runner/output.hpp"

namespace ikb {
namespace fs = std::filesystem;
namespace {

// The files a sweep writes at DIR's top level (besides cases/).
constexpr const char* kSweepFiles[] = {"sweep.manifest", "grid.csv", "sweep.csv", "sweep_timing.csv", "failed.csv"};

bool is_sweep_file(const std::string& name) {
  if (name == kOutputMarker || name == "cases" || name == "traces" || name == "shards" || name == "slurm")
    return true;
  for (const char* f : kSweepFiles)
    if (name == f) return true;
  return false;
}

bool is_temp(const std::string& name) { return name.rfind(".tmp-", 0) == 0 || (name.size() > 4 && name.ends_with(".tmp")); }

}  // namespace

std::string read_file_text(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

SweepDir::SweepDir(const fs::path& dir, bool fresh) {
  const fs::path t = output_target(dir);
  std::error_code ec;
  fs::create_directories(t.parent_path(), ec);
  if (ec || !fs::is_directory(t.parent_path()))
    throw InputError(dir.string() + ": cannot create output folder" + (ec ? ": " + ec.message() : std::string()));
  lock_ = std::make_unique<OutputLock>(t);
  dir_ = t;
  if (fs::exists(fs::symlink_status(t))) {
    if (!fs::is_directory(fs::symlink_status(t)))
      throw InputError(dir.string() + ": exists and is not a folder: remove it or choose another output folder");
    const bool marked = fs::exists(t / kOutputMarker);
    if (!marked && !fs::is_empty(t, ec))
      throw InputError(dir.string() + ": exists and was not written by ikbench (no " + std::string(kOutputMarker) +
                       " inside); remove it or choose another output folder");
    check_output_kind(t, "sweep");
    for (const auto& e : fs::directory_iterator(t, ec)) {
      const std::string n = e.path().filename().string();
      if (!is_sweep_file(n) && !is_temp(n))
        throw InputError(dir.string() + ": holds '" + n + "', not a sweep's: the output of another ikbench "
                         "command; remove it or choose another output folder");
    }
  }
  fs::create_directories(t / "cases", ec);
  if (ec) throw InputError(dir.string() + ": cannot create output folder: " + ec.message());
  // leftovers of killed writers (the lock is ours: nobody else is writing)
  int removed = 0;
  for (const fs::path& d : {t, t / "cases", t / "traces"})
    for (const auto& e : fs::directory_iterator(d, ec)) {
      if (!is_temp(e.path().filename().string())) continue;
      std::error_code ec2;
      removed += fs::remove_all(e.path(), ec2) > 0;
    }
  if (removed)
    std::fprintf(stderr, "ikbench: note: removed %d temporary file(s) in %s left by a killed process\n", removed,
                 t.c_str());
  if (fresh) {
    for (const char* f : kSweepFiles) fs::remove(t / f, ec);
    fs::remove_all(t / "cases", ec);
    fs::remove_all(t / "traces", ec);
    fs::create_directories(t / "cases", ec);
  }
  {
    std::ofstream marker(t / kOutputMarker);
    marker << "written by ikbench sweep; cases/ is kept across reruns (--fresh starts over)\n";
    if (!marker) throw InputError(dir.string() + ": output folder is not writable");
  }
  scratch_ = std::make_unique<ScratchDir>(t / "cases" / (".tmp" + temp_suffix()));
}

namespace {

// Every DIR/cases/*.case; `bad(file, why)` for one that cannot be used.
std::map<std::string, CaseRecord> scan_cases(const fs::path& dir,
                                             const std::function<void(const fs::path&, const std::string&)>& bad) {
  std::map<std::string, CaseRecord> out;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(dir / "cases", ec)) {
    const fs::path& p = e.path();
    if (p.extension() != ".case") continue;
    CaseRecord r;
    std::string why;
    if (!e.is_regular_file(ec)) why = "not a file";
    else if (!parse_case_file(read_file_text(p), r, why)) {
    } else if (r.id != p.stem().string()) {
      why = "its id (" + r.id + ") differs from its name";
    }
    if (!why.empty()) {
      bad(p, why);
      continue;
    }
    out.emplace(r.id, std::move(r));
  }
  return out;
}

}  // namespace

std::map<std::string, CaseRecord> read_case_files(const fs::path& dir) {
  return scan_cases(dir, [](const fs::path& p, const std::string& why) {
    throw InputError(p.string() + ": " + why + "; rerun the sweep on its folder (the case is run again) or remove it");
  });
}

std::map<std::string, CaseRecord> SweepDir::read_cases() const {
  return scan_cases(dir_, [](const fs::path& p, const std::string& why) {
    std::error_code ec;
    fs::remove_all(p, ec);
    std::fprintf(stderr, "ikbench: note: %s: %s; removed, the case is run again\n", p.c_str(), why.c_str());
  });
}

void SweepDir::write_case(const CaseRecord& r) const {
  const fs::path tmp = scratch_->path() / (r.id + ".case");
  write_file_atomic(tmp, case_file_text(r));
  std::error_code ec;
  fs::rename(tmp, dir_ / "cases" / (r.id + ".case"), ec);
  if (ec) throw OutputError((dir_ / "cases").string() + ": cannot write case " + r.id + ": " + ec.message());
}

void SweepDir::write_trace(const std::string& id, const RunResult& run) const {
  const fs::path tmp = scratch_->path() / (id + ".trace.csv");
  write_trace_csv(tmp, run.trace, run.trace.empty() ? 0 : static_cast<int>(run.trace.front().q.size()));
  std::error_code ec;
  fs::create_directories(dir_ / "traces", ec);
  fs::rename(tmp, dir_ / "traces" / (id + ".csv"), ec);
  if (ec) throw OutputError((dir_ / "traces").string() + ": cannot write the trace of case " + id + ": " + ec.message());
}

void SweepDir::write_file(const std::string& name, const std::string& content) const {
  const fs::path tmp = scratch_->path() / name;
  write_file_atomic(tmp, content);
  std::error_code ec;
  fs::rename(tmp, dir_ / name, ec);
  if (ec) throw OutputError((dir_ / name).string() + ": cannot rename into place: " + ec.message());
}

void SweepDir::remove_file(const std::string& name) const {
  std::error_code ec;
  fs::remove(dir_ / name, ec);
}

}  // namespace ikb
