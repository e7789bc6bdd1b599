#include "ikb/runner/publish.hpp"

#include "ikb/core/atomic_file.hpp"
#include "ikb/runner/isolation.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <sys/syscall.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <mutex>
#include <random>
#include <system_error>

#include "ikb/core/error.hpp"

namespace ikb {
namespace fs = std::filesystem;
namespace {

// ---- removal of temporary folders from a signal handler (raw system calls only) ----------------

constexpr int kSlots = 16;
constexpr std::size_t kPathMax = 4096;
char g_paths[kSlots][kPathMax];
std::atomic<bool> g_used[kSlots];

void remove_tree_at(int dir_fd, const char* name, int depth) {
  if (::unlinkat(dir_fd, name, 0) == 0 || depth > 32) return;
  const int fd = ::openat(dir_fd, name, O_RDONLY | O_DIRECTORY | O_NOFOLLOW | O_CLOEXEC);
  if (fd < 0) return;
  alignas(8) char buf[2048];
  for (bool removed = true; removed;) {  // entries removed while listing may be skipped: relist
    removed = false;
    ::lseek(fd, 0, SEEK_SET);
    for (;;) {
      const long n = ::syscall(SYS_getdents64, fd, buf, sizeof buf);
      if (n <= 0) break;
      for (long off = 0; off < n;) {
        unsigned short reclen;
        std::memcpy(&reclen, buf + off + 16, sizeof reclen);  // struct linux_dirent64: d_reclen
        const char* entry = buf + off + 19;                     // d_name
        off += reclen;
        if (std::strcmp(entry, ".") == 0 || std::strcmp(entry, "..") == 0) continue;
        remove_tree_at(fd, entry, depth + 1);
        removed = true;
      }
    }
  }
  ::close(fd);
  ::unlinkat(dir_fd, name, AT_REMOVEDIR);
}

extern "C" void on_signal(int sig) {
  kill_case_workers();  // first: a worker still writing into a folder would recreate it
  for (int i = 0; i < kSlots; ++i)
    if (g_used[i].load()) remove_tree_at(AT_FDCWD, g_paths[i], 0);
  std::signal(sig, SIG_DFL);
  std::raise(sig);
}

int register_for_signals(const fs::path& p) {
  static std::mutex m;
  std::lock_guard lock(m);
  static const bool installed = [] {
    struct sigaction sa {};
    sa.sa_handler = on_signal;
    sigemptyset(&sa.sa_mask);
    for (int s : {SIGINT, SIGTERM, SIGHUP}) sigaction(s, &sa, nullptr);
    return true;
  }();
  (void)installed;
  const std::string s = p.string();
  if (s.size() >= kPathMax) return -1;
  for (int i = 0; i < kSlots; ++i)
    if (!g_used[i].load()) {
      std::memcpy(g_paths[i], s.c_str(), s.size() + 1);
      g_used[i].store(true);  // after the path: the handler reads only complete paths
      return i;
    }
  return -1;
}

void unregister(int slot) {
  if (slot >= 0) g_used[slot].store(false);
}

// Holds SIGINT/SIGTERM/SIGHUP off in this thread while alive (delivered when it ends).
struct HoldSignals {
  sigset_t old;
  HoldSignals() {
    sigset_t set;
    sigemptyset(&set);
    for (int s : {SIGINT, SIGTERM, SIGHUP}) sigaddset(&set, s);
    pthread_sigmask(SIG_BLOCK, &set, &old);
  }
  ~HoldSignals() { pthread_sigmask(SIG_SETMASK, &old, nullptr); }
};

// ---- names -----------------------------------------------------------------------------------

std::string random_hex() {
  std::random_device rd;
  char buf[20];
  std::snprintf(buf, sizeof buf, "%08x%08x", rd(), rd());
  return buf;
}

// "." + the target's name + tail, built by appending: GCC 12 at -O3 in C++20 reports a false
// -Wrestrict overlap for `"literal" + std::string` (the overload that inserts into the temporary).
std::string hidden_name(const fs::path& target, const std::string& tail) {
  return std::string(".").append(target.filename().string()).append(tail);
}

std::string sibling(const fs::path& target, const char* kind) {
  return hidden_name(target, std::string(".").append(kind).append(temp_suffix()));
}

[[noreturn]] void refuse(const fs::path& target, const std::string& what) {
  throw InputError(target.string() + ": " + what);
}

}  // namespace

std::string output_kind(const fs::path& dir) {
  std::ifstream in(dir / kOutputMarker);
  std::string word[3];
  if (!(in >> word[0] >> word[1] >> word[2]) || word[0] != "written" || word[1] != "by") return "";
  std::string kind;
  if (!(in >> kind)) return "";
  while (!kind.empty() && (kind.back() == ';' || kind.back() == ',')) kind.pop_back();
  return word[2] == "ikbench" ? kind : "";
}

void check_output_kind(const fs::path& dir, const std::string& kind) {
  const std::string found = output_kind(dir);
  if (found.empty() || found == kind) return;
  throw InputError(dir.string() + ": holds the output of `ikbench " + found + "` (" + kOutputMarker +
                   " says so), not of `ikbench " + kind + "`: choose another output folder, or remove that one first");
}

void claim_output_folder(const fs::path& dir, const std::string& kind) {
  const fs::path t = output_target(dir);
  std::error_code ec;
  if (fs::exists(fs::symlink_status(t))) {
    if (!fs::is_directory(fs::symlink_status(t)))
      refuse(dir, "exists and is not a folder: remove it or choose another output folder");
    if (!fs::exists(t / kOutputMarker) && !fs::is_empty(t, ec))
      refuse(dir, "exists and was not written by ikbench (no " + std::string(kOutputMarker) +
                      " inside): remove it or choose another output folder");
    check_output_kind(t, kind);
  }
  fs::create_directories(t, ec);
  if (ec) refuse(dir, "cannot create output folder: " + ec.message());
  write_file_atomic(t / kOutputMarker, "written by ikbench " + kind + "; kept and updated by the next one\n");
}

std::string temp_suffix() {
  return std::string("-").append(std::to_string(::getpid())).append("-").append(random_hex());
}

bool pid_alive(long pid) { return pid > 0 && (::kill(static_cast<pid_t>(pid), 0) == 0 || errno == EPERM); }

fs::path output_target(const fs::path& target) {
  std::error_code ec;
  const fs::path given = target.has_filename() ? target : target.parent_path();  // "out/" -> "out"
  fs::path t = fs::absolute(given, ec).lexically_normal();
  if (!t.has_filename()) t = t.parent_path();
  const fs::path cwd = fs::current_path(ec);
  const auto [end, ignored] = std::mismatch(t.begin(), t.end(), cwd.begin(), cwd.end());
  if (given.filename() == "." || given.filename() == ".." || t.filename().empty() || t == t.root_path() ||
      end == t.end())
    refuse(target, "output folder: must name a folder that is not '.', '..', the root or a folder holding the "
                   "current one (it is replaced whole)");
  return t;
}

OutputLock::OutputLock(const fs::path& t) {
  path_ = t.parent_path() / hidden_name(t, ".lock");
  for (int attempt = 0; attempt < 10 && fd_ < 0; ++attempt) {
    const int fd = ::open(path_.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
    if (fd < 0) refuse(t, "cannot create output folder: cannot create " + path_.string() + ": " + std::strerror(errno));
    if (::flock(fd, LOCK_EX | LOCK_NB) != 0) {
      char pid[32] = {};
      const ssize_t n = ::pread(fd, pid, sizeof pid - 1, 0);
      ::close(fd);
      refuse(t, "another ikbench (pid " + std::string(pid, n > 0 ? static_cast<std::size_t>(n) : 0) +
                    ") is writing this folder; wait for it to finish or choose another output folder");
    }
    struct stat by_fd {}, by_path {};
    if (::fstat(fd, &by_fd) == 0 && ::stat(path_.c_str(), &by_path) == 0 && by_fd.st_ino == by_path.st_ino &&
        by_fd.st_dev == by_path.st_dev) {
      fd_ = fd;  // still the file at that path (not one its last holder just unlinked)
    } else {
      ::close(fd);
    }
  }
  if (fd_ < 0) refuse(t, "cannot lock " + path_.string());
  const std::string pid = std::to_string(::getpid());
  if (::ftruncate(fd_, 0) != 0 || ::pwrite(fd_, pid.data(), pid.size(), 0) < 0) { /* the pid is a courtesy */ }
}

OutputLock::~OutputLock() {
  std::error_code ec;
  fs::remove(path_, ec);  // while still holding it: the next writer's inode check sees this
  ::close(fd_);
}

ScratchDir::ScratchDir(fs::path dir) : dir_(std::move(dir)) {
  std::error_code ec;
  if (!fs::create_directory(dir_, ec) || ec)
    refuse(dir_, "cannot create a temporary folder" + (ec ? ": " + ec.message() : std::string()));
  slot_ = register_for_signals(dir_);
}

ScratchDir::~ScratchDir() {
  unregister(slot_);
  std::error_code ec;
  fs::remove_all(dir_, ec);
}

PublishedDir::PublishedDir(const fs::path& target, const std::string& what) {
  std::error_code ec;
  const fs::path t = output_target(target);
  target_ = t;
  const fs::path parent = t.parent_path();
  fs::create_directories(parent, ec);
  if (ec || !fs::is_directory(parent))
    refuse(target, "cannot create output folder" + (ec ? ": " + ec.message() : std::string()));
  lock_ = std::make_unique<OutputLock>(t);  // PARENT/.NAME.lock

  try {
    clean_leftovers();
    if (fs::exists(fs::symlink_status(t)) ) {
      if (!fs::is_directory(fs::symlink_status(t)))
        refuse(target, "exists and is not a folder: remove it or choose another output folder");
      if (!fs::exists(t / kOutputMarker) && !fs::is_empty(t, ec))
        refuse(target, "exists and was not written by ikbench (no " + std::string(kOutputMarker) +
                           " inside): it would be replaced whole; remove it or choose another output folder");
      check_output_kind(t, what);  // a finished sweep is not replaced by a run with a typo in --out
    }
    tmp_ = parent / sibling(t, "tmp");
    if (!fs::create_directory(tmp_, ec) || ec)
      refuse(target, "cannot create output folder " + tmp_.string() + (ec ? ": " + ec.message() : std::string()));
    slot_ = register_for_signals(tmp_);
    write_file_atomic(tmp_ / kOutputMarker, "written by ikbench " + what + "; replaced whole by the next one\n");
  } catch (...) {
    release();
    throw;
  }
}

void PublishedDir::clean_leftovers() const {
  const fs::path parent = target_.parent_path();
  const std::string prefix = hidden_name(target_, ".");
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(parent, ec)) {
    const std::string n = e.path().filename().string();
    if (n.rfind(prefix, 0) != 0) continue;
    const std::string rest = n.substr(prefix.size());
    const bool is_tmp = rest.rfind("tmp-", 0) == 0, is_old = rest.rfind("old-", 0) == 0;
    if (!is_tmp && !is_old) continue;
    const long pid = std::strtol(rest.c_str() + 4, nullptr, 10);
    if (pid_alive(pid) && pid != ::getpid()) {
      std::fprintf(stderr, "ikbench: note: %s is a leftover of process %ld, which is still running; not removed\n",
                   e.path().c_str(), pid);
      continue;
    }
    std::error_code ec2;
    if (is_old && !fs::exists(fs::symlink_status(target_))) {
      fs::rename(e.path(), target_, ec2);  // killed between the two renames of a commit: restore
      if (!ec2) {
        std::fprintf(stderr, "ikbench: note: restored %s from %s (a commit was interrupted)\n", target_.c_str(),
                     n.c_str());
        continue;
      }
    }
    fs::remove_all(e.path(), ec2);
    std::fprintf(stderr, "ikbench: note: removed %s, left by process %ld that was killed\n", e.path().c_str(), pid);
  }
}

void PublishedDir::commit() {
  HoldSignals hold;
  std::error_code ec;
  const fs::path old = target_.parent_path() / sibling(target_, "old");
  const bool replace = fs::exists(fs::symlink_status(target_));
  if (replace) {
    fs::rename(target_, old, ec);
    if (ec) refuse(target_, "cannot move the old output folder aside: " + ec.message());
  }
  fs::rename(tmp_, target_, ec);
  if (ec) {
    std::error_code ec2;
    if (replace) fs::rename(old, target_, ec2);
    refuse(target_, "cannot rename the new output folder into place: " + ec.message());
  }
  unregister(slot_);
  slot_ = -1;
  committed_ = true;
  if (replace) fs::remove_all(old, ec);
}

PublishedDir::~PublishedDir() { release(); }

void PublishedDir::release() {
  unregister(slot_);
  slot_ = -1;
  std::error_code ec;
  if (!committed_ && !tmp_.empty()) fs::remove_all(tmp_, ec);
  tmp_.clear();
  lock_.reset();
}

}  // namespace ikb
