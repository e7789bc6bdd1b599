#pragma once
// The folder of a sweep (`ikbench sweep FILE --out DIR`, `ikbench merge ... --out DIR`). Unlike
// the other commands' folders (publish.hpp: replaced whole), it is durable, so that a killed sweep
// resumes where it stopped:
//   DIR/.ikbench-output     the marker (a folder ikbench wrote)
//   DIR/sweep.manifest      which sweep, version, shard (sweep_manifest())
//   DIR/grid.csv            id and swept values of every grid point, in grid order
//   DIR/cases/<id>.case     one file per finished case (case_record.hpp), never rewritten
//   DIR/traces/<id>.csv     the case's trace, with `trace: csv` in the sweep file
//   DIR/sweep.csv, sweep_timing.csv, failed.csv   assembled at the end (whole sweeps and merges)
// Every file is written into this process's DIR/cases/.tmp-PID-RANDOM/ and renamed into place
// (atomic: a reader sees a whole file or none). The lock PARENT/.DIR.lock (the same one as
// publish.hpp's) refuses a second writer, so at start-up any temporary file or folder in DIR is a
// leftover of a killed process and is removed; SIGINT/SIGTERM/SIGHUP remove this process's.
#include <filesystem>
#include <map>
#include <memory>
#include <string>

#include "ikb/runner/case_record.hpp"
#include "ikb/runner/publish.hpp"

namespace ikb {

class SweepDir {
 public:
  // Locks and prepares `dir` (created if missing). `fresh`: removes the sweep files and cases/
  // first. Throws InputError: not a folder, not written by ikbench, another command's output,
  // locked by another process, not writable.
  SweepDir(const std::filesystem::path& dir, bool fresh);
  SweepDir(const SweepDir&) = delete;
  SweepDir& operator=(const SweepDir&) = delete;

  const std::filesystem::path& path() const { return dir_; }
  // The parsed case files by id. One that cannot be used (damaged, edited, another version, not
  // a file) is named on stderr, removed and left out: the sweep runs that case again.
  std::map<std::string, CaseRecord> read_cases() const;
  void write_case(const CaseRecord& record) const;
  void write_trace(const std::string& id, const RunResult& run) const;  // DIR/traces/<id>.csv
  // DIR/NAME, atomically.
  void write_file(const std::string& name, const std::string& content) const;
  void remove_file(const std::string& name) const;

 private:
  std::filesystem::path dir_;
  std::unique_ptr<OutputLock> lock_;
  std::unique_ptr<ScratchDir> scratch_;
};

// A file's bytes ("" if it cannot be read).
std::string read_file_text(const std::filesystem::path& file);
// DIR/cases/*.case of a folder, read without locking it (merge's inputs, bench's scores). Throws
// InputError naming the first case file that cannot be used, and why.
std::map<std::string, CaseRecord> read_case_files(const std::filesystem::path& dir);

}  // namespace ikb
