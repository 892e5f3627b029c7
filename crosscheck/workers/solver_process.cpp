// SPDX-License-Identifier: MIT
// A solver run as a process, limited and optionally sandboxed (see solver_process.h).
#include "crosscheck/workers/solver_process.h"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <system_error>

namespace pba::crosscheck {
namespace {
namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

// The folders of the system a program needs to start (Debian's merged /usr: /bin, /lib... are links into it), and
// the few files of /etc the dynamic loader reads. Nothing else of the machine is shown.
const char* const kSystemFolders[] = {"/usr", "/bin", "/sbin", "/lib", "/lib32", "/lib64", "/libx32"};
const char* const kSystemFiles[] = {"/etc/ld.so.cache", "/etc/ld.so.conf", "/etc/ld.so.conf.d", "/etc/alternatives",
                                    "/etc/localtime"};

void addSystem(std::vector<std::string>& a) {
  for (const char* f : kSystemFolders) {
    std::error_code ec;
    if (fs::is_symlink(f, ec)) a.insert(a.end(), {"--symlink", fs::read_symlink(f, ec).string(), f});
    else if (fs::is_directory(f, ec)) a.insert(a.end(), {"--ro-bind", f, f});
  }
  for (const char* f : kSystemFiles) a.insert(a.end(), {"--ro-bind-try", f, f});
}

// The command line that runs `c` on `input` in `dir`: /bin/sh -c, inside bubblewrap when asked.
std::vector<std::string> commandLine(const SolverCommand& c, const std::string& dir, const std::string& input) {
  std::vector<std::string> a;
  if (c.sandbox) {
    // No network, no other process, no host IPC; no capability; only the system read-only, the submission's
    // folders read-only, and its own folder writable; a fresh /tmp; killed with its parent (us).
    a = {bubblewrapProgram(),
         "--unshare-all",
         "--die-with-parent",
         "--new-session",
         "--cap-drop",
         "ALL",
         "--clearenv",
         "--setenv",
         "PATH",
         "/usr/local/bin:/usr/bin:/bin",
         "--setenv",
         "HOME",
         dir,
         "--proc",
         "/proc",
         "--dev",
         "/dev",
         "--tmpfs",
         "/tmp"};
    addSystem(a);
    for (const std::string& r : c.readOnly) a.insert(a.end(), {"--ro-bind", r, r});
    a.insert(a.end(), {"--bind", dir, dir, "--chdir", dir, "--"});
  }
  a.insert(a.end(), {"/bin/sh", "-c", c.command + " \"$1\"", "solver", input});
  return a;
}

// In the child, after fork(): limits, pipes, folder, exec. Never returns. Only system calls here (no allocation:
// the parent may have other threads, and the memory limit is already set): `argv` was built before the fork.
[[noreturn]] void execSolver(char* const* argv, const char* start, const char* input, int out, int err,
                             const SolverLimits& limits) {
  ::setpgid(0, 0);  // its own process group: killed together
  ::prctl(PR_SET_PDEATHSIG, SIGKILL);
  const rlimit memory{limits.memoryBytes, limits.memoryBytes}, noCore{0, 0};
  ::setrlimit(RLIMIT_CORE, &noCore);
  ::dup2(out, STDOUT_FILENO);
  ::dup2(err, STDERR_FILENO);
  const int in = ::open(input, O_RDONLY);  // the input on stdin too
  if (in >= 0) ::dup2(in, STDIN_FILENO);
  if (::chdir(start) != 0) ::_exit(127);
  ::setrlimit(RLIMIT_AS, &memory);
  ::execv(argv[0], argv);
  ::_exit(127);
}

// Reads what is there on `fd` into `into` (up to `cap`, the rest dropped); false at end of file.
bool drain(int fd, std::string& into, std::size_t cap, std::size_t& total) {
  char buffer[65536];
  const ssize_t n = ::read(fd, buffer, sizeof buffer);
  if (n < 0) return errno == EINTR || errno == EAGAIN;
  if (n == 0) return false;
  total += static_cast<std::size_t>(n);
  if (into.size() < cap) into.append(buffer, std::min<std::size_t>(static_cast<std::size_t>(n), cap - into.size()));
  return true;
}

struct Watch {
  pid_t pid;
  int out, err;
};

// Collects both streams until they close and the process ends, or a limit is reached (then kills its group).
SolverStatus collect(const Watch& w, const SolverLimits& limits, SolverOutcome& o) {
  const Clock::time_point deadline =
      Clock::now() + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(limits.wallSeconds));
  bool outOpen = true, errOpen = true;
  std::size_t outTotal = 0, errTotal = 0;
  int status = 0;
  while (true) {
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - Clock::now()).count();
    if (left <= 0) return SolverStatus::TimedOut;
    if (!outOpen && !errOpen) {
      const pid_t done = ::waitpid(w.pid, &status, WNOHANG);
      if (done == w.pid) break;
      ::usleep(2000);
      continue;
    }
    pollfd fds[2] = {{outOpen ? w.out : -1, POLLIN, 0}, {errOpen ? w.err : -1, POLLIN, 0}};
    if (::poll(fds, 2, static_cast<int>(std::min<long long>(left, 200))) < 0 && errno != EINTR)
      return SolverStatus::NotStarted;  // no way to watch it: stopped
    if (outOpen && fds[0].revents) outOpen = drain(w.out, o.out, limits.outputBytes + 1, outTotal);
    if (errOpen && fds[1].revents) errOpen = drain(w.err, o.err, limits.errorBytes, errTotal);
    if (outTotal > limits.outputBytes) return SolverStatus::OutputTooLarge;
  }
  if (WIFSIGNALED(status)) return o.signal = WTERMSIG(status), SolverStatus::Crashed;
  o.exitCode = WEXITSTATUS(status);
  return o.exitCode == 0                    ? SolverStatus::Ok
         : o.exitCode == kSolverUnsupported ? SolverStatus::Unsupported
                                            : SolverStatus::Failed;
}

// Kills the process group (and, through --die-with-parent, a sandbox) and reaps the child.
void stop(pid_t pid) {
  ::kill(-pid, SIGKILL);
  ::kill(pid, SIGKILL);
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {}
}

// A fresh folder of its own (mode 0700) under the system's temporary folder; "" if none can be made.
std::string freshFolder() {
  std::error_code ec;
  std::string pattern = (fs::temp_directory_path(ec) / "crosscheck-solver-XXXXXX").string();
  return ::mkdtemp(pattern.data()) ? pattern : std::string();
}
}  // namespace

std::string SolverOutcome::reason() const {
  std::string tail = err;
  while (!tail.empty() && (tail.back() == '\n' || tail.back() == ' ')) tail.pop_back();
  if (tail.size() > 300) tail = "..." + tail.substr(tail.size() - 300);
  const std::string said = tail.empty() ? "" : "; its stderr ends: " + tail;
  switch (status) {
    case SolverStatus::Ok: return "ran";
    case SolverStatus::Unsupported: return "the solver does not support this scene (exit 3)" + said;
    case SolverStatus::Failed: return "the solver exited with code " + std::to_string(exitCode) + said;
    case SolverStatus::Crashed:
      return "the solver was killed by signal " + std::to_string(signal) + " (" + ::strsignal(signal) +
             "; its memory limit may be the cause)" + said;
    case SolverStatus::TimedOut: return "the solver was still running at its time limit, and was killed" + said;
    case SolverStatus::OutputTooLarge: return "the solver wrote more than its output limit, and was killed" + said;
    case SolverStatus::NoSandbox:
      return "no sandbox: " + bubblewrapProgram() + " is missing (Debian's package bubblewrap), nothing was run";
    case SolverStatus::NotStarted: return "the solver could not be started" + said;
  }
  return "";
}

std::string bubblewrapProgram() {
  const char* other = std::getenv(kBubblewrapVariable);
  return other && *other ? other : kBubblewrap;
}

bool sandboxAvailable() {
  static std::map<std::string, bool> availableByProgram;  // asked from the main thread only (grade, run, tests)
  const std::string program = bubblewrapProgram();
  if (const auto known = availableByProgram.find(program); known != availableByProgram.end()) return known->second;
  bool available = ::access(program.c_str(), X_OK) == 0;
  if (available) {
    SolverLimits limits;
    limits.wallSeconds = 20.0;
    available = runSolver({"true", true, {}}, "input", "", limits).status == SolverStatus::Ok;
  }
  return availableByProgram[program] = available;
}

SolverOutcome runSolver(const SolverCommand& command, const std::string& inputName, const std::string& input,
                        const SolverLimits& limits) {
  SolverOutcome o;
  if (command.sandbox && ::access(bubblewrapProgram().c_str(), X_OK) != 0) return o.status = SolverStatus::NoSandbox, o;
  const std::string dir = freshFolder();
  if (dir.empty()) return o.err = "no temporary folder", o;
  std::ofstream(fs::path(dir) / inputName, std::ios::binary) << input;
  int out[2], err[2];
  if (::pipe2(out, O_CLOEXEC) != 0) return fs::remove_all(dir), o;
  if (::pipe2(err, O_CLOEXEC) != 0) return ::close(out[0]), ::close(out[1]), fs::remove_all(dir), o;
  const std::string inputPath = (fs::path(dir) / inputName).string();
  const std::string start = command.sandbox || command.workingDir.empty() ? dir : command.workingDir;
  const std::vector<std::string> argv = commandLine(command, dir, inputPath);
  std::vector<char*> args;  // built before the fork: the child allocates nothing
  for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  const Clock::time_point started = Clock::now();
  const pid_t pid = ::fork();
  if (pid == 0) execSolver(args.data(), start.c_str(), inputPath.c_str(), out[1], err[1], limits);
  ::close(out[1]);
  ::close(err[1]);
  if (pid > 0) {
    o.status = collect({pid, out[0], err[0]}, limits, o);
    const SolverStatus s = o.status;  // the ones that return before the child is reaped
    if (s == SolverStatus::TimedOut || s == SolverStatus::OutputTooLarge || s == SolverStatus::NotStarted) stop(pid);
  }
  o.seconds = std::chrono::duration<double>(Clock::now() - started).count();
  ::close(out[0]);
  ::close(err[0]);
  std::error_code ec;
  fs::remove_all(dir, ec);
  return o;
}

std::vector<std::string> foldersNamedBy(const std::string& command) {
  std::vector<std::string> folders;
  std::istringstream words(command);
  for (std::string word; words >> word;) {
    if (word.size() >= 2 && (word.front() == '\'' || word.front() == '"') && word.back() == word.front())
      word = word.substr(1, word.size() - 2);  // a quoted path without spaces
    std::error_code ec;
    if (word.empty() || word.front() != '/' || !std::filesystem::is_regular_file(word, ec)) continue;
    const std::string folder = std::filesystem::path(word).lexically_normal().parent_path().string();
    if (std::find(folders.begin(), folders.end(), folder) == folders.end()) folders.push_back(folder);
  }
  return folders;
}

}  // namespace pba::crosscheck
