// The pool of forked case workers (isolation.hpp).
#include "ikb/runner/isolation.hpp"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/mman.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <cfenv>
#include <cmath>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <new>
#include <thread>
#include <vector>

#include "ikb/core/error.hpp"
#include "ikb/core/case_probe.hpp"
#include "ikb/runner/byte_codec.hpp"

namespace ikb {
namespace {

// The running workers' pids, for kill_case_workers (0: free).
constexpr int kMaxWorkers = 1024;
std::atomic<pid_t> g_workers[kMaxWorkers];

void track(pid_t pid) {
  for (auto& w : g_workers) {
    pid_t free = 0;
    if (w.compare_exchange_strong(free, pid)) return;
  }
}
void untrack(pid_t pid) {
  for (auto& w : g_workers) {
    pid_t p = pid;
    if (w.compare_exchange_strong(p, 0)) return;
  }
}

std::int64_t now_ns() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::steady_clock::now().time_since_epoch())
      .count();
}

// What a worker says after each case, followed by `length` bytes: code 0 done (the bytes work
// returned), 1 a non-std exception, 2 an exception (its message; the pool stops).
struct Reply {
  std::uint64_t index;
  std::int32_t code;
  std::uint32_t length;
};

bool write_all(int fd, const void* data, std::size_t n) {
  const char* p = static_cast<const char*>(data);
  while (n > 0) {
    const ssize_t w = ::write(fd, p, n);
    if (w < 0 && errno == EINTR) continue;
    if (w <= 0) return false;
    p += w, n -= static_cast<std::size_t>(w);
  }
  return true;
}

bool read_all(int fd, void* data, std::size_t n) {
  char* p = static_cast<char*>(data);
  while (n > 0) {
    const ssize_t r = ::read(fd, p, n);
    if (r < 0 && errno == EINTR) continue;
    if (r <= 0) return false;
    p += r, n -= static_cast<std::size_t>(r);
  }
  return true;
}

struct Worker {
  pid_t pid = -1;
  int task = -1, result = -1;  // the parent's ends
  bool busy = false;
  std::size_t index = 0;
};

[[noreturn]] void worker_main(int task, int result, CaseProbe* probe, const fenv_t& env, pid_t parent,
                              const std::function<std::string(std::size_t)>& work) {
  for (int sig : {SIGINT, SIGTERM, SIGHUP, SIGPIPE}) ::signal(sig, SIG_DFL);
  for (auto& w : g_workers) w.store(0);  // the parent's list, not ours
  ::prctl(PR_SET_PDEATHSIG, SIGKILL);
  if (::getppid() != parent) ::_exit(0);  // the parent died before the line above
  set_case_probe(probe);
  for (;;) {
    std::uint64_t k = 0;
    if (!read_all(task, &k, sizeof k)) ::_exit(0);
    std::fesetenv(&env);
    Reply reply{k, 0, 0};
    std::string message;
    try {
      message = work(static_cast<std::size_t>(k));
    } catch (const std::exception& e) {
      reply.code = 2;
      message = e.what();
    } catch (...) {
      reply.code = 1;
      message.clear();
    }
    std::fflush(nullptr);  // the probe stays as the case left it: the parent reads where it was
    reply.length = static_cast<std::uint32_t>(message.size());
    if (!write_all(result, &reply, sizeof reply) || !write_all(result, message.data(), message.size())) ::_exit(0);
  }
}

std::string seconds_text(double s) {
  char b[32];
  std::snprintf(b, sizeof b, "%g", s);
  return b;
}

// Where the worker was, from its probe: " in solve at step 2001 (t = 0.001 s)".
std::string where(const CaseProbe& p) {
  const std::uint64_t step = p.solves.load();
  switch (p.phase.load()) {
    case CaseProbe::solving:
      return " in solve at step " + std::to_string(step) +
             (std::isfinite(p.t.load()) ? " (t = " + seconds_text(p.t.load()) + " s)" : std::string());
    case CaseProbe::looping:
      return " after step " + std::to_string(step) + ", outside the solver";
    default:
      return step ? " after step " + std::to_string(step) : std::string(" before its first solve");
  }
}

std::string death(int status, const CaseProbe& p) {
  if (WIFSIGNALED(status)) return "crashed: " + signal_name(WTERMSIG(status)) + where(p);
  if (WIFEXITED(status)) return "exited with status " + std::to_string(WEXITSTATUS(status)) + where(p) +
                                " (a solver called exit?)";
  return "worker ended" + where(p);
}

}  // namespace

std::string encode_summary(const Summary& s) {
  ByteWriter w;
  for (const std::string* t : {&s.solver, &s.scenario, &s.trajectory, &s.status, &s.diverged_reason}) w.text(*t);
  for (const double v : {s.k, s.period_s, s.dt, s.duration}) w.value(v);
  w.value(s.status_counts);
  w.values(std::span<const double>(s.values));
  return w.take();
}

Summary decode_summary(const std::string& bytes) {
  Summary s;
  ByteReader r(bytes, "a case worker's summary");
  for (std::string* t : {&s.solver, &s.scenario, &s.trajectory, &s.status, &s.diverged_reason}) *t = r.text();
  for (double* v : {&s.k, &s.period_s, &s.dt, &s.duration}) *v = r.value<double>();
  s.status_counts = r.value<decltype(s.status_counts)>();
  s.values = r.values<double>();
  return s;
}

void kill_case_workers() {
  for (auto& w : g_workers) {
    const pid_t pid = w.load();
    if (pid <= 0) continue;
    ::kill(pid, SIGKILL);
    ::waitpid(pid, nullptr, 0);
    w.store(0);
  }
}

std::string signal_name(int sig) {
  switch (sig) {
    case SIGSEGV: return "SIGSEGV";
    case SIGABRT: return "SIGABRT";
    case SIGBUS: return "SIGBUS";
    case SIGFPE: return "SIGFPE";
    case SIGILL: return "SIGILL";
    case SIGKILL: return "SIGKILL";
    case SIGTERM: return "SIGTERM";
    case SIGINT: return "SIGINT";
    case SIGHUP: return "SIGHUP";
    case SIGPIPE: return "SIGPIPE";
    case SIGTRAP: return "SIGTRAP";
    case SIGSYS: return "SIGSYS";
    case SIGXCPU: return "SIGXCPU";
    default: return "signal " + std::to_string(sig);
  }
}

void run_isolated(std::size_t n, const IsolationOptions& o, const std::function<std::string(std::size_t)>& work,
                  const std::function<void(std::size_t, const std::string&)>& failed,
                  const std::function<void(std::size_t, const std::string&)>& done) {
  if (n == 0) return;
  unsigned jobs = o.jobs ? o.jobs : std::max(1u, std::thread::hardware_concurrency());
  jobs = static_cast<unsigned>(std::min<std::size_t>(jobs, n));
  void* memory = ::mmap(nullptr, sizeof(CaseProbe) * jobs, PROT_READ | PROT_WRITE, MAP_SHARED | MAP_ANONYMOUS, -1, 0);
  if (memory == MAP_FAILED) throw InputError(std::string("cannot map the case workers' probes: ") + std::strerror(errno));
  CaseProbe* probes = new (memory) CaseProbe[jobs];
  fenv_t env;
  std::fegetenv(&env);
  struct sigaction ignore {}, old_pipe {};
  ignore.sa_handler = SIG_IGN;
  ::sigaction(SIGPIPE, &ignore, &old_pipe);  // a worker that died must not take the parent with it

  std::vector<Worker> workers(jobs);
  std::size_t next = 0;
  std::string fatal;
  auto spawn = [&](unsigned j) {
    int tp[2], rp[2];
    if (::pipe2(tp, O_CLOEXEC) != 0) throw InputError(std::string("cannot create a pipe: ") + std::strerror(errno));
    if (::pipe2(rp, O_CLOEXEC) != 0) {
      ::close(tp[0]), ::close(tp[1]);
      throw InputError(std::string("cannot create a pipe: ") + std::strerror(errno));
    }
    std::fflush(nullptr);
    const pid_t parent = ::getpid();
    const pid_t pid = ::fork();
    if (pid < 0) throw InputError(std::string("cannot start a case worker (fork): ") + std::strerror(errno));
    if (pid == 0) {
      for (const Worker& w : workers) {  // the other workers' pipes: their EOFs must not wait on us
        if (w.task >= 0) ::close(w.task);
        if (w.result >= 0) ::close(w.result);
      }
      ::close(tp[1]), ::close(rp[0]);
      worker_main(tp[0], rp[1], &probes[j], env, parent, work);
    }
    track(pid);
    ::close(tp[0]), ::close(rp[1]);
    workers[j] = Worker{pid, tp[1], rp[0], false, 0};
  };
  auto assign = [&](unsigned j) {
    Worker& w = workers[j];
    if (next >= n || !fatal.empty()) return;
    const std::uint64_t k = next++;
    CaseProbe& p = probes[j];
    p.case_index.store(k);
    p.solves.store(0);
    p.phase.store(CaseProbe::setup);
    p.case_started_ns.store(now_ns());
    w.busy = true;
    w.index = static_cast<std::size_t>(k);
    write_all(w.task, &k, sizeof k);  // a worker that died first shows as EOF on its result pipe
  };
  auto retire = [&](unsigned j) {
    Worker& w = workers[j];
    untrack(w.pid);
    ::close(w.task), ::close(w.result);
    w = Worker{};
  };
  auto lost = [&](unsigned j, const std::string& reason) {  // the worker is gone: its case failed
    const std::size_t i = workers[j].index;
    retire(j);
    failed(i, reason);
    done(i, std::string());
    if (next < n && fatal.empty()) {
      spawn(j);
      assign(j);
    }
  };

  try {
    for (unsigned j = 0; j < jobs; ++j) {
      spawn(j);
      assign(j);
    }
    for (;;) {
      std::vector<pollfd> fds;
      std::vector<unsigned> owner;
      for (unsigned j = 0; j < jobs; ++j)
        if (workers[j].busy) fds.push_back({workers[j].result, POLLIN, 0}), owner.push_back(j);
      if (fds.empty()) break;
      const int ready = ::poll(fds.data(), fds.size(), 50);
      if (ready < 0 && errno != EINTR) throw InputError(std::string("poll: ") + std::strerror(errno));
      for (std::size_t f = 0; ready > 0 && f < fds.size(); ++f) {
        if (!fds[f].revents) continue;
        const unsigned j = owner[f];
        Worker& w = workers[j];
        Reply reply{};
        if (read_all(w.result, &reply, sizeof reply)) {
          std::string message(reply.length, '\0');
          if (reply.length && !read_all(w.result, message.data(), message.size())) message = "(message lost)";
          w.busy = false;
          if (reply.code == 2) {
            if (fatal.empty()) fatal = message;
            continue;
          }
          if (reply.code == 1) failed(w.index, "threw an exception that is not a std::exception" + where(probes[j]));
          done(w.index, reply.code == 0 ? message : std::string());
          assign(j);
          continue;
        }
        int status = 0;  // EOF: the worker is gone
        ::waitpid(w.pid, &status, 0);
        lost(j, death(status, probes[j]));
      }
      const std::int64_t now = now_ns();
      for (unsigned j = 0; j < jobs; ++j) {
        if (!workers[j].busy) continue;
        const CaseProbe& p = probes[j];
        std::string reason;
        if (o.case_timeout_s > 0 && static_cast<double>(now - p.case_started_ns.load()) * 1e-9 > o.case_timeout_s)
          reason = "timeout: the case ran longer than " + seconds_text(o.case_timeout_s) + " s (--case-timeout)" +
                   where(p);
        else if (o.step_timeout_s > 0 && p.phase.load(std::memory_order_acquire) == CaseProbe::solving &&
                 static_cast<double>(now - p.solve_started_ns.load()) * 1e-9 > o.step_timeout_s)
          reason = "timeout: one solve ran longer than " + seconds_text(o.step_timeout_s) + " s (--step-timeout)" +
                   where(p);
        if (reason.empty()) continue;
        ::kill(workers[j].pid, SIGKILL);
        int status = 0;
        ::waitpid(workers[j].pid, &status, 0);
        lost(j, reason);
      }
    }
  } catch (...) {
    for (Worker& w : workers)
      if (w.pid > 0) ::kill(w.pid, SIGKILL);
    for (unsigned j = 0; j < jobs; ++j)
      if (workers[j].pid > 0) {
        ::waitpid(workers[j].pid, nullptr, 0);
        retire(j);
      }
    ::sigaction(SIGPIPE, &old_pipe, nullptr);
    ::munmap(memory, sizeof(CaseProbe) * jobs);
    throw;
  }
  for (unsigned j = 0; j < jobs; ++j)  // idle workers read EOF and leave
    if (workers[j].pid > 0) {
      ::close(workers[j].task);
      workers[j].task = -1;
    }
  for (unsigned j = 0; j < jobs; ++j)
    if (workers[j].pid > 0) {
      ::waitpid(workers[j].pid, nullptr, 0);
      untrack(workers[j].pid);
      ::close(workers[j].result);
      workers[j] = Worker{};
    }
  ::sigaction(SIGPIPE, &old_pipe, nullptr);
  ::munmap(memory, sizeof(CaseProbe) * jobs);
  if (!fatal.empty()) throw InputError(fatal);
}

}  // namespace ikb
