// SPDX-License-Identifier: MIT
// Worker processes for the cases of a run (parallel.h): fork, a pipe each, ppoll, waitpid, results in suite order.
#include "crosscheck/workers/parallel.h"

#include <fcntl.h>
#include <poll.h>
#include <sys/mman.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <chrono>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <map>
#include <new>
#include <optional>
#include <stdexcept>
#include <utility>

#include "crosscheck/profiles/engine_servers.h"
#include "crosscheck/profiles/profile_registry.h"
#include "crosscheck/scene/loader_fields.h"
#include "crosscheck/workers/case_schedule.h"
#include "crosscheck/workers/result_message.h"

namespace pba::crosscheck {
namespace {
using Clock = std::chrono::steady_clock;

double secondsSince(Clock::time_point start) { return std::chrono::duration<double>(Clock::now() - start).count(); }

std::runtime_error systemError(const std::string& what) {
  return std::runtime_error(what + ": " + std::strerror(errno));
}

/// Thrown out of a wait when the caller's interruption flag is set.
struct Interrupted {};

/// The engine run a worker is in (RunWatch), in a MAP_SHARED page mapped by the parent before the fork, so that
/// it can still be read once the worker is dead: the key is written before `inRun` is set, `step` as it goes.
struct RunInProgress {
  std::atomic<int> inRun{0};  ///< 1 from RunWatch::starting to RunWatch::finished
  std::atomic<int> step{0};
  double dt = 0.0;
  int passes = 0, steps = 0;
  char profile[64] = {};  ///< a longer name is not noted: a crash in its run is the scene's internal error
};

RunInProgress* mapRunInProgress() {
  void* page = ::mmap(nullptr, sizeof(RunInProgress), PROT_READ | PROT_WRITE, MAP_SHARED | MAP_ANONYMOUS, -1, 0);
  if (page == MAP_FAILED) throw systemError("mmap");
  return new (page) RunInProgress;
}

void unmap(RunInProgress* page) {
  page->~RunInProgress();
  ::munmap(page, sizeof(RunInProgress));
}

/// The run that `page` says was in progress, if any.
std::optional<RunKey> runInProgress(const RunInProgress& page) {
  if (page.inRun.load() != 1) return std::nullopt;
  return RunKey{std::string(page.profile), page.dt, page.passes, page.steps};
}

/// One running worker: its process, the read end of its pipe and the page where it notes its engine run.
struct Worker {
  pid_t pid = -1;
  int fd = -1;
  RunInProgress* page = nullptr;
  std::size_t index = 0;
  std::optional<RunKey> ahead;  ///< set: it makes this run of case `index` ahead of the case, not the case
  std::size_t slot = 0;         ///< which of the run's `jobs` places it holds (EngineServerSlots)
};

/// The running workers; whatever is left when it goes (interruption, exception) is killed and reaped.
struct Workers {
  std::vector<Worker> list;
  ~Workers() { killAll(); }
  void killAll() {
    for (Worker& w : list) ::kill(w.pid, SIGKILL);
    for (Worker& w : list) {
      ::close(w.fd);
      while (::waitpid(w.pid, nullptr, 0) < 0 && errno == EINTR) {}
      unmap(w.page);
    }
    list.clear();
  }
};

/// Blocks kStopSignals for its lifetime; `old` is the mask before, which the workers get back, and `waiting` the
/// same without kStopSignals, for ppoll().
struct StopSignalsBlocked {
  sigset_t old, waiting;
  StopSignalsBlocked() {
    sigset_t s;
    sigemptyset(&s);
    for (int sig : kStopSignals) sigaddset(&s, sig);
    sigprocmask(SIG_BLOCK, &s, &old);
    waiting = old;
    for (int sig : kStopSignals) sigdelset(&waiting, sig);
  }
  ~StopSignalsBlocked() { sigprocmask(SIG_SETMASK, &old, nullptr); }
};

bool interrupted(const RunOptions& opt) { return opt.interrupted && *opt.interrupted; }

/// poll() on `fds` that kStopSignals wake: they are blocked but inside ppoll. False when it returned for a signal.
bool waitReadable(std::vector<pollfd>& fds, const StopSignalsBlocked& blocked, const RunOptions& opt) {
  if (interrupted(opt)) throw Interrupted{};
  if (::ppoll(fds.data(), fds.size(), nullptr, &blocked.waiting) >= 0) return true;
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

/// What the worker's RunWatch does: note each run in `page`; the runs that crashed before are `crashed`.
RunWatch watchInto(RunInProgress* page, const std::map<RunKey, std::string>& crashed) {
  RunWatch watch;
  watch.crashed = crashed;
  watch.starting = [page](const RunKey& key) {
    if (key.profile.size() >= sizeof page->profile) return;
    std::memcpy(page->profile, key.profile.c_str(), key.profile.size() + 1);
    page->dt = key.dt;
    page->passes = key.passes;
    page->steps = key.steps;
    page->step.store(0, std::memory_order_relaxed);
    page->inRun.store(1);  // after the key: a store the compiler keeps in this order
  };
  watch.stepping = [page](int k) { page->step.store(k, std::memory_order_relaxed); };
  watch.finished = [page] { page->inRun.store(0); };
  return watch;
}

// The worker: runs the case and writes its result's message into the pipe. Never returns.
[[noreturn]] void workerMain(const SceneFile& file, const std::vector<std::string>& engines, const RunWatch& watch,
                             PreloadedRuns preloaded, int fd) {
  int code = 0;
  try {
    const std::string message = encodeResult(runScene(file, engines, &watch, std::move(preloaded)));
    writeAll(fd, message.data(), message.size());
  } catch (const std::exception& e) {
    std::fprintf(stderr, "crosscheck: internal error in the worker of %s: %s\n", file.scene.name.c_str(), e.what());
    code = 1;
  } catch (...) {
    code = 1;
  }
  ::_exit(code);
}

// The worker of a run ahead: makes run `key` of the scene and writes it, whole, into the pipe. Never returns. A run
// that crashes or throws here is simply not sent: the case makes it again, under its watch (crash isolation).
[[noreturn]] void runAheadMain(const SceneFile& file, const RunKey& key, int fd) {
  int code = 0;
  try {
    const RunCache cache(file.scene);
    writeRun(runProfile(cache.sceneOf(key), key.profile), [fd](const char* p, std::size_t n) { writeAll(fd, p, n); });
  } catch (...) {
    code = 1;
  }
  ::_exit(code);
}

/// The worker's first moves: it dies with the parent (SIGKILL, which nothing can stop), and if the parent already
/// died between fork() and prctl() it is gone at once (it was given to another parent, whose pid is not `parent`).
/// It ignores kStopSignals: a Ctrl-C reaches the whole process group, and the parent stops the workers itself.
void becomeWorker(pid_t parent, const StopSignalsBlocked& blocked) {
  ::prctl(PR_SET_PDEATHSIG, SIGKILL);  // sent when the thread that forked exits: runCases() runs on the main one
  if (::getppid() != parent) ::_exit(1);
  for (int sig : kStopSignals) std::signal(sig, SIG_IGN);
  sigprocmask(SIG_SETMASK, &blocked.old, nullptr);
}

/// The lowest slot no running worker holds.
std::size_t freeSlot(const Workers& workers) {
  std::size_t slot = 0;
  while (std::any_of(workers.list.begin(), workers.list.end(), [&](const Worker& w) { return w.slot == slot; })) ++slot;
  return slot;
}

/// Forks the worker of case `index`, told the runs of that case that crashed before, into the lowest free slot; the
/// parent keeps the read end of its pipe and the page where the worker notes its run.
Worker spawn(std::size_t index, const std::optional<RunKey>& ahead, const std::vector<SceneFile>& files,
             const std::vector<std::string>& engines, const std::map<RunKey, std::string>& crashed,
             PreloadedRuns& preloaded, const Workers& workers, EngineServerSlots& servers,
             const StopSignalsBlocked& blocked) {
  const std::size_t slot = freeSlot(workers);
  servers.beforeFork(slot);
  std::fflush(nullptr);  // what the parent has buffered must not be written twice
  RunInProgress* page = mapRunInProgress();
  int p[2];
  if (::pipe(p) != 0) {
    unmap(page);
    throw systemError("pipe");
  }
  const pid_t parent = ::getpid();
  const pid_t pid = ::fork();
  if (pid < 0) {
    ::close(p[0]);
    ::close(p[1]);
    unmap(page);
    throw systemError("fork");
  }
  if (pid == 0) {
    becomeWorker(parent, blocked);
    servers.inWorker(slot);
    ::close(p[0]);
    for (const Worker& w : workers.list) ::close(w.fd);
    if (ahead) runAheadMain(files[index], *ahead, p[1]);
    workerMain(files[index], engines, watchInto(page, crashed), std::move(preloaded), p[1]);
  }
  if (!ahead) PreloadedRuns().swap(preloaded);  // the worker has them now
  ::close(p[1]);
#ifdef F_SETPIPE_SZ
  ::fcntl(p[0], F_SETPIPE_SZ, 1 << 20);  // fewer wake-ups for results of many MB; the default if refused
#endif
  Worker w;
  w.pid = pid;
  w.fd = p[0];
  w.page = page;
  w.index = index;
  w.ahead = ahead;
  w.slot = slot;
  return w;
}

/// The pipe of worker `w` as a ByteSource: a read waits in ppoll (kStopSignals interrupt it).
ByteSource pipeOf(const Worker& w, std::vector<pollfd>& fds, const StopSignalsBlocked& blocked, const RunOptions& opt) {
  fds = {{w.fd, POLLIN, 0}};
  return [&fds, &blocked, &opt, fd = w.fd](char* to, std::size_t n) -> std::size_t {
    for (;;) {
      if (!waitReadable(fds, blocked, opt)) continue;
      const ssize_t k = ::read(fd, to, n);
      if (k < 0 && (errno == EINTR || errno == EAGAIN)) continue;
      return k > 0 ? static_cast<std::size_t>(k) : 0;  // a read error as the end: the exit status tells
    }
  };
}

/// Reads the pipe of a worker to its end and decodes its message; `why` says why there is no result.
std::optional<SceneResult> readResult(const Worker& w, const SceneFile& file, const StopSignalsBlocked& blocked,
                                      const RunOptions& opt, std::string* why) {
  std::vector<pollfd> fds;
  const ByteSource pipe = pipeOf(w, fds, blocked, opt);
  try {
    return decodeResult(readMessage(pipe, kMaxResultMessageBytes), file);
  } catch (const std::runtime_error& e) {
    *why = "sent a result that does not decode (" + std::string(e.what()) + ")";
  }
  return std::nullopt;
}

/// "the engine crashed: killed by signal 6 (Aborted) in step 12": the message of a run that killed its worker.
std::string crashMessage(int signal, int step) {
  return "the engine crashed: killed by signal " + std::to_string(signal) + " (" + ::strsignal(signal) + ") " +
         (step > 0 ? "in step " + std::to_string(step) : "before its first step");
}

/// How a worker's case ended: its result, or a run of it crashed (noted in `crashed`: the case is to run again).
struct Taken {
  std::optional<SceneResult> result;
  bool internalError = false;
  bool exitedZero = false;  ///< the worker exited 0 (otherwise what it left in its slot's servers is suspect)
};

/// Takes the case of a worker whose pipe is readable: reads its message to the end of the pipe, decodes it,
/// then reaps it. The worker only writes once its case has run, so the other workers wait at most for this copy.
/// A worker killed by a signal inside an engine run adds that run to `crashed` (once: a run in it is not run
/// again) and has no result; killed anywhere else, exiting non-zero or sending undecodable bytes, it is an
/// internal error of the whole scene.
Taken takeCase(const Worker& w, const std::vector<SceneFile>& files, const std::vector<std::string>& engines,
               const StopSignalsBlocked& blocked, const RunOptions& opt, std::map<RunKey, std::string>& crashed) {
  std::string why;
  std::optional<SceneResult> result = readResult(w, files[w.index], blocked, opt, &why);
  int status = 0;
  while (::waitpid(w.pid, &status, 0) < 0) {
    if (errno != EINTR) throw systemError("waitpid");
  }
  if (WIFSIGNALED(status)) {
    const std::optional<RunKey> run = runInProgress(*w.page);
    if (run && crashed.emplace(*run, crashMessage(WTERMSIG(status), w.page->step.load())).second) return {};
    why = "was killed by signal " + std::to_string(WTERMSIG(status)) + " (" + ::strsignal(WTERMSIG(status)) + ")";
  } else if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    why = "exited with status " + std::to_string(WIFEXITED(status) ? WEXITSTATUS(status) : -1);
  } else if (result) {
    return {std::move(result), !crashed.empty(), true};
  }
  return {internalErrorResult(files[w.index], engines, "internal error: the worker running this scene " + why), true,
          WIFEXITED(status) && WEXITSTATUS(status) == 0};
}

/// Takes the run of a worker making a run ahead: read to the end of its pipe, then reaped (`exitedZero` says how it
/// ended). Nothing when it crashed, failed or sent bytes that do not decode: the case will make that run itself.
std::optional<Trajectory> takeRunAhead(const Worker& w, const StopSignalsBlocked& blocked, const RunOptions& opt,
                                       bool& exitedZero) {
  std::vector<pollfd> fds;
  const ByteSource pipe = pipeOf(w, fds, blocked, opt);
  std::optional<Trajectory> run;
  try {
    run = readRun(pipe);
  } catch (const std::runtime_error&) {
    char rest[1 << 16];
    while (pipe(rest, sizeof rest) > 0) {  // to its end, so that the worker can exit and be reaped
    }
  }
  int status = 0;
  while (::waitpid(w.pid, &status, 0) < 0) {
    if (errno != EINTR) throw systemError("waitpid");
  }
  exitedZero = WIFEXITED(status) && WEXITSTATUS(status) == 0;
  if (!exitedZero) return std::nullopt;
  return run;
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
  const StopSignalsBlocked blocked;    // declared before the workers: they are reaped with the signals still blocked
  EngineServerSlots servers(engines);  // before the workers: each is killed before its slot's servers are stopped
  Workers workers;
  CaseSchedule cases(files, engines, jobs);
  std::vector<pollfd> fds;
  try {
    while (cases.finished < files.size()) {
      if (interrupted(opt)) throw Interrupted{};
      while (workers.list.size() < jobs) {
        const std::optional<Job> job = cases.take();
        if (!job) break;
        const std::size_t i = job->index;
        workers.list.push_back(
            spawn(i, job->ahead, files, engines, cases.crashed[i], cases.preloaded[i], workers, servers, blocked));
      }
      if (workers.list.empty()) throw std::logic_error("runCases: cases left, none runnable and no worker running");
      fds.clear();
      for (const Worker& w : workers.list) fds.push_back({w.fd, POLLIN, 0});
      if (!waitReadable(fds, blocked, opt)) continue;
      for (std::size_t i = fds.size(); i-- > 0;) {
        if (!fds[i].revents) continue;
        const Worker w = workers.list[i];
        std::optional<Trajectory> run;
        Taken taken;
        if (w.ahead) run = takeRunAhead(w, blocked, opt, taken.exitedZero);
        else taken = takeCase(w, files, engines, blocked, opt, cases.crashed[w.index]);
        if (!taken.exitedZero) servers.afterFailure(w.slot);
        ::close(w.fd);
        unmap(w.page);
        workers.list.erase(workers.list.begin() + static_cast<std::ptrdiff_t>(i));
        if (w.ahead) {
          cases.runAheadBack(w.index, *w.ahead, std::move(run));
          continue;
        }
        if (!taken.result) {
          cases.again.push_back(w.index);
          continue;
        }
        cases.done[w.index] = std::move(taken.result);
        if (taken.internalError) ++out.internalErrors;
        const double seconds = secondsSince(cases.start[w.index]);
        ++cases.finished;
        if (opt.onFinished)
          opt.onFinished({w.index, cases.finished, files.size(), workers.list.size(), seconds, taken.internalError});
      }
      reportInOrder(opt, cases.done, cases.inOrder);
    }
  } catch (const Interrupted&) {
    workers.killAll();
    out.interrupted = true;
    return {};
  }
  std::vector<SceneResult> results;
  results.reserve(files.size());
  for (std::optional<SceneResult>& r : cases.done) results.push_back(std::move(*r));
  return results;
}
}  // namespace

SceneResult internalErrorResult(const SceneFile& file, const std::vector<std::string>& engines,
                                const std::string& message) {
  SceneResult r;
  r.file = file;
  r.profiles = profilesShownFor(engines);
  for (const std::string& p : r.profiles) {
    ReportedRun run;
    run.profile = p;
    run.status = RunStatus::Error;
    run.message = message;
    run.dt = file.scene.timeStep;
    run.bodyCount = file.scene.bodies.size();
    r.runs.push_back(std::move(run));
    Row row;
    row.scene = file.scene.name;
    row.engine = p;
    row.check = "internal";
    row.measured = row.reference = row.deviation = row.tolerance = std::numeric_limits<double>::quiet_NaN();
    row.verdict = Verdict::Error;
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
