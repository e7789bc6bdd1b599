#pragma once
// Publishing an output folder as one unit (`run`, `sweep`, `render`, `report`): everything is
// written into a fresh temporary folder beside the target, PARENT/.NAME.tmp-PID-RANDOM, which is
// renamed into place by commit() — replacing the old folder whole (old moved aside to
// PARENT/.NAME.old-PID-RANDOM, new renamed in, old deleted), so a reader never sees two runs
// mixed. While a PublishedDir lives:
//   - PARENT/.NAME.lock is flock()ed: a second writer of the same target is refused;
//   - SIGINT, SIGTERM and SIGHUP remove the temporary folder, then end the process as the signal
//     would have;
//   - leftovers of writers that were killed (kill -9) are removed when the next one starts, and a
//     target lost between the two renames of a commit is restored from its .old folder.
// A target that exists must be a folder this program wrote (it holds the marker file
// .ikbench-output) or an empty folder; anything else is refused, never deleted.
#include <filesystem>
#include <memory>
#include <string>

namespace ikb {

inline constexpr const char* kOutputMarker = ".ikbench-output";

// The command that wrote an output folder, from its marker ("written by ikbench KIND; ..."): run,
// render, report, sweep (a merge's folder is a sweep's), bench, place; "" without a marker or
// with one that names no command.
std::string output_kind(const std::filesystem::path& dir);
// InputError if `dir` holds the output of another command than `kind` (a typo in --out must not
// replace or mix into a finished study).
void check_output_kind(const std::filesystem::path& dir, const std::string& kind);
// A durable output folder of `kind` (bench, place: files added and rewritten in place, never
// replaced whole): created if missing; an existing one must be empty or marked by the same
// command; the marker is written. Throws InputError.
void claim_output_folder(const std::filesystem::path& dir, const std::string& kind);

// `target` absolute and lexically normal; InputError if it is '.', '..', the root or a folder
// holding the current one (output folders are replaced or cleaned whole).
std::filesystem::path output_target(const std::filesystem::path& target);

// The writer's lock of an output folder: PARENT/.NAME.lock, flock()ed (it dies with its holder),
// holding the holder's pid. Throws InputError naming that pid if another process holds it.
class OutputLock {
 public:
  explicit OutputLock(const std::filesystem::path& target);  // target: from output_target()
  ~OutputLock();  // unlinks the lock file while still holding it, then closes it
  OutputLock(const OutputLock&) = delete;
  OutputLock& operator=(const OutputLock&) = delete;

 private:
  std::filesystem::path path_;
  int fd_ = -1;
};

// A folder of this process's temporary files, removed whole by SIGINT, SIGTERM and SIGHUP (the
// process then ends as the signal would have) and by the destructor. Its name should carry the
// pid, so that a later writer can tell a dead process's leftover.
class ScratchDir {
 public:
  explicit ScratchDir(std::filesystem::path dir);  // creates it; throws InputError
  ~ScratchDir();
  ScratchDir(const ScratchDir&) = delete;
  ScratchDir& operator=(const ScratchDir&) = delete;
  const std::filesystem::path& path() const { return dir_; }

 private:
  std::filesystem::path dir_;
  int slot_ = -1;
};

// "-PID-RANDOM": the suffix of temporary names (PublishedDir's and the sweep folders').
std::string temp_suffix();
// Whether a process of that id runs on this machine.
bool pid_alive(long pid);

class PublishedDir {
 public:
  // `what` names the command in the marker and messages ("run", "sweep", ...). Throws InputError
  // (target unusable, locked by another process, parent not creatable).
  PublishedDir(const std::filesystem::path& target, const std::string& what);
  ~PublishedDir();  // without commit(): removes the temporary folder; releases the lock
  PublishedDir(const PublishedDir&) = delete;
  PublishedDir& operator=(const PublishedDir&) = delete;

  const std::filesystem::path& path() const { return tmp_; }    // write here
  const std::filesystem::path& target() const { return target_; }
  // Renames the temporary folder into place (signals are held off meanwhile). Throws InputError.
  void commit();

 private:
  void clean_leftovers() const;
  void release();

  std::filesystem::path target_, tmp_;
  std::unique_ptr<OutputLock> lock_;
  int slot_ = -1;  // in the signal handler's table
  bool committed_ = false;
};

}  // namespace ikb
