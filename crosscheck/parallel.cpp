// SPDX-License-Identifier: MIT
// Worker processes for the cases of a run (parallel.h): fork, a pipe each, ppoll, waitpid, results in suite order.
#include "crosscheck/parallel.h"

#include <fcntl.h>
#include <poll.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <optional>
#include <stdexcept>
#include <utility>

#include "crosscheck/catalog.h"
#include "crosscheck/result_codec.h"

namespace pba::crosscheck {
namespace {
using Clock = std::chrono::steady_clock;

double secondsSince(Clock::time_point start) { return std::chrono::duration<double>(Clock::now() - start).count(); }

std::runtime_error systemError(const std::string& what) { return std::runtime_error(what + ": " + std::strerror(errno)); }

/// Thrown out of a wait when the caller's interruption flag is set.
struct Interrupted {};

/// One running worker: its process and the read end of its pipe.
struct Worker {
  pid_t pid = -1;
  int fd = -1;
  std::size_t index = 0;
  Clock::time_point start;
};

/// The running workers; whatever is left when it goes (interruption, exception) is killed and reaped.
struct Workers {
  std::vector<Worker> list;
  ~Workers() { killAll(); }
  void killAll() {
    for (Worker& w : list) ::kill(w.pid, SIGKILL);
    for (Worker& w : list) {
      ::close(w.fd);
      while (::waitpid(w.pid, nullptr, 0) < 0 && errno == EINTR) {
      }
    }
    list.clear();
  }
};

/// Blocks SIGINT for its lifetime; `old` is the mask before, which ppoll() and the workers use.
struct SigintBlocked {
  sigset_t old;
  SigintBlocked() {
    sigset_t s;
    sigemptyset(&s);
    sigaddset(&s, SIGINT);
    sigprocmask(SIG_BLOCK, &s, &old);
  }
  ~SigintBlocked() { sigprocmask(SIG_SETMASK, &old, nullptr); }
};

bool interrupted(const RunOptions& opt) { return opt.interrupted && *opt.interrupted; }

/// poll() on `fds` that SIGINT wakes: SIGINT is blocked but inside ppoll. False when it returned for a signal.
bool waitReadable(std::vector<pollfd>& fds, const SigintBlocked& blocked, const RunOptions& opt) {
  if (interrupted(opt)) throw Interrupted{};
  if (::ppoll(fds.data(), fds.size(), nullptr, &blocked.old) >= 0) return true;
  if (errno != EINTR) throw systemError("poll");
  if (interrupted(opt)) throw Interrupted{};
  return false;  // another signal
}

void writeAll(int fd, const char* p, std::size_t size) {
  std::size_t done = 0;
  while (done < size) {
    const ssize_t n = ::write(fd, p + done, size - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) throw systemError("writing the result");
    done += static_cast<std::size_t>(n);
  }
}

// The worker: runs the case and streams its encoded result into the pipe. Never returns.
[[noreturn]] void workerMain(const SceneFile& file, const std::vector<std::string>& engines, int fd) {
  int code = 0;
  try {
    encodeResult(runScene(file, engines), [fd](const char* p, std::size_t n) { writeAll(fd, p, n); });
  } catch (const std::exception& e) {
    std::fprintf(stderr, "crosscheck: internal error in the worker of %s: %s\n", file.scene.name.c_str(), e.what());
    code = 1;
  } catch (...) {
    code = 1;
  }
  ::_exit(code);
}

/// Forks the worker of case `index`; the parent keeps the read end of its pipe.
Worker spawn(std::size_t index, const std::vector<SceneFile>& files, const std::vector<std::string>& engines,
             const Workers& workers, const SigintBlocked& blocked) {
  std::fflush(nullptr);  // what the parent has buffered must not be written twice
  int p[2];
  if (::pipe(p) != 0) throw systemError("pipe");
  const pid_t pid = ::fork();
  if (pid < 0) {
    ::close(p[0]);
    ::close(p[1]);
    throw systemError("fork");
  }
  if (pid == 0) {
    std::signal(SIGINT, SIG_IGN);
    sigprocmask(SIG_SETMASK, &blocked.old, nullptr);
    ::close(p[0]);
    for (const Worker& w : workers.list) ::close(w.fd);
    workerMain(files[index], engines, p[1]);
  }
  ::close(p[1]);
#ifdef F_SETPIPE_SZ
  ::fcntl(p[0], F_SETPIPE_SZ, 1 << 20);  // fewer wake-ups for results of many MB; the default if refused
#endif
  Worker w;
  w.pid = pid;
  w.fd = p[0];
  w.index = index;
  w.start = Clock::now();
  return w;
}

/// Takes the case of a worker whose pipe is readable: decodes its result as it streams in, to the end of the pipe,
/// then reaps it. The worker only writes once its case has run, so the other workers wait at most for this copy.
/// A worker killed by a signal, exiting non-zero or sending undecodable bytes becomes an internal error.
SceneResult takeCase(const Worker& w, const std::vector<SceneFile>& files, const std::vector<std::string>& engines,
                   const SigintBlocked& blocked, const RunOptions& opt, bool* failed) {
  std::vector<pollfd> fds{{w.fd, POLLIN, 0}};
  const ByteSource pipe = [&](char* to, std::size_t n) -> std::size_t {
    for (;;) {
      if (!waitReadable(fds, blocked, opt)) continue;
      const ssize_t k = ::read(w.fd, to, n);
      if (k < 0 && (errno == EINTR || errno == EAGAIN)) continue;
      return k > 0 ? static_cast<std::size_t>(k) : 0;  // a read error as the end: the exit status tells
    }
  };
  std::optional<SceneResult> result;
  std::string why;
  try {
    result = decodeResult(pipe, files[w.index]);
  } catch (const std::runtime_error& e) {
    why = "sent a result that does not decode (" + std::string(e.what()) + ")";
    char rest[4096];
    while (pipe(rest, sizeof rest) > 0) {  // to its end, so that the worker is judged by how it exits
    }
  }
  int status = 0;
  while (::waitpid(w.pid, &status, 0) < 0) {
    if (errno != EINTR) throw systemError("waitpid");
  }
  if (WIFSIGNALED(status)) {
    why = "was killed by signal " + std::to_string(WTERMSIG(status)) + " (" + ::strsignal(WTERMSIG(status)) + ")";
  } else if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    why = "exited with status " + std::to_string(WIFEXITED(status) ? WEXITSTATUS(status) : -1);
  } else if (result) {
    return std::move(*result);
  }
  *failed = true;
  return internalErrorResult(files[w.index], engines, "internal error: the worker running this scene " + why);
}

/// Calls opt.onInOrder on the finished cases that follow the ones already reported, without a gap.
void reportInOrder(const RunOptions& opt, const std::vector<std::optional<SceneResult>>& done, std::size_t& next) {
  while (next < done.size() && done[next]) {
    if (opt.onInOrder) opt.onInOrder(next, *done[next]);
    ++next;
  }
}

std::vector<SceneResult> runInProcess(const std::vector<SceneFile>& files, const std::vector<std::string>& engines,
                                      const RunOptions& opt, RunOutcome& outcome) {
  std::vector<SceneResult> results;
  for (std::size_t i = 0; i < files.size(); ++i) {
    if (interrupted(opt)) {
      outcome.interrupted = true;
      return {};
    }
    const Clock::time_point start = Clock::now();
    results.push_back(runScene(files[i], engines));
    if (opt.onFinished) opt.onFinished({i, i + 1, files.size(), 0, secondsSince(start), false});
    if (opt.onInOrder) opt.onInOrder(i, results.back());
  }
  return results;
}

std::vector<SceneResult> runWorkers(const std::vector<SceneFile>& files, const std::vector<std::string>& engines,
                                    const RunOptions& opt, RunOutcome& out) {
  const std::size_t jobs = static_cast<std::size_t>(std::max(opt.jobs, 1));
  const SigintBlocked blocked;  // declared before the workers: they are reaped with SIGINT still blocked
  Workers workers;
  std::vector<std::optional<SceneResult>> done(files.size());
  std::size_t started = 0, finished = 0, inOrder = 0;
  std::vector<pollfd> fds;
  try {
    while (finished < files.size()) {
      if (interrupted(opt)) throw Interrupted{};
      while (workers.list.size() < jobs && started < files.size())
        workers.list.push_back(spawn(started++, files, engines, workers, blocked));
      fds.clear();
      for (const Worker& w : workers.list) fds.push_back({w.fd, POLLIN, 0});
      if (!waitReadable(fds, blocked, opt)) continue;
      for (std::size_t i = fds.size(); i-- > 0;) {
        if (!fds[i].revents) continue;
        const Worker w = workers.list[i];
        bool failed = false;
        done[w.index] = takeCase(w, files, engines, blocked, opt, &failed);
        ::close(w.fd);
        workers.list.erase(workers.list.begin() + static_cast<std::ptrdiff_t>(i));
        if (failed) ++out.internalErrors;
        if (opt.onFinished) opt.onFinished({w.index, ++finished, files.size(), workers.list.size(), secondsSince(w.start), failed});
      }
      reportInOrder(opt, done, inOrder);
    }
  } catch (const Interrupted&) {
    workers.killAll();
    out.interrupted = true;
    return {};
  }
  std::vector<SceneResult> results;
  results.reserve(files.size());
  for (std::optional<SceneResult>& r : done) results.push_back(std::move(*r));
  return results;
}
}  // namespace

SceneResult internalErrorResult(const SceneFile& file, const std::vector<std::string>& engines, const std::string& message) {
  SceneResult r;
  r.file = file;
  for (const std::string& p : profileNames()) {
    if (engines.empty() || std::find(engines.begin(), engines.end(), p) != engines.end()) r.profiles.push_back(p);
  }
  for (const std::string& p : r.profiles) {
    Trajectory tr;
    tr.profile = p;
    tr.status = RunStatus::Error;
    tr.message = message;
    tr.dt = file.scene.timeStep;
    tr.bodyCount = file.scene.bodies.size();
    r.runs.push_back(std::move(tr));
    Row row;
    row.scene = file.scene.name;
    row.engine = p;
    row.check = "internal";
    row.measured = row.reference = row.deviation = row.tolerance = std::numeric_limits<double>::quiet_NaN();
    row.verdict = "error";
    row.note = message;
    r.rows.push_back(std::move(row));
  }
  return r;
}

std::vector<SceneResult> runCases(const std::vector<SceneFile>& files, const std::vector<std::string>& engines,
                                  const RunOptions& opt, RunOutcome* outcome) {
  RunOutcome local;
  RunOutcome& out = outcome ? *outcome : local;
  out = RunOutcome{};
  return opt.inProcess ? runInProcess(files, engines, opt, out) : runWorkers(files, engines, opt, out);
}

void Progress::update(const CaseDone& d, const std::string& scene) {
  if (terminal_) {
    std::fprintf(out_, "\r\033[K[%zu/%zu] %s (%zu running)", d.finished, d.total, scene.c_str(), d.running);
  } else {
    std::fprintf(out_, "[%zu/%zu] %s (%.2f s)\n", d.finished, d.total, scene.c_str(), d.seconds);
  }
  std::fflush(out_);
  started_ = true;
}

void Progress::finish() {
  if (terminal_ && started_) std::fprintf(out_, "\n");
  started_ = false;
}

}  // namespace pba::crosscheck
