// SPDX-License-Identifier: MIT
// fork and exec with three pipes; the answers read with poll(), which also drains the server's standard error.
#include "adapters/jolt/node_process.h"

#include <fcntl.h>
#include <poll.h>
#include <pthread.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>

namespace pba::adapters {
namespace {

struct Pipe {
  int read = -1, write = -1;
  Pipe() {
    int fds[2];
    if (pipe2(fds, O_CLOEXEC) != 0) throw std::runtime_error(std::string("pipe: ") + std::strerror(errno));
    read = fds[0];
    write = fds[1];
  }
};

void closeFd(int& fd) {
  if (fd >= 0) close(fd);
  fd = -1;
}

/// A write to a child that has exited must not kill this process: SIGPIPE is blocked in this thread for the
/// object's life (the write then fails with EPIPE), and a pending one is taken back before unblocking.
class PipeSignalBlocked {
 public:
  PipeSignalBlocked() {
    sigemptyset(&pipeSignal_);
    sigaddset(&pipeSignal_, SIGPIPE);
    pthread_sigmask(SIG_BLOCK, &pipeSignal_, &previous_);
  }
  ~PipeSignalBlocked() {
    const timespec now{0, 0};
    while (sigtimedwait(&pipeSignal_, nullptr, &now) == SIGPIPE) {}
    pthread_sigmask(SIG_SETMASK, &previous_, nullptr);
  }
  PipeSignalBlocked(const PipeSignalBlocked&) = delete;
  PipeSignalBlocked& operator=(const PipeSignalBlocked&) = delete;

 private:
  sigset_t pipeSignal_, previous_;
};

/// In the child between fork() and exec(): it dies with the thread that started it (SIGKILL, as crosscheck's workers
/// do: a server busy with a run would otherwise outlive a killed parent until the run ends), the signals a worker
/// blocks or ignores are given back, and its standard streams are the pipes. Only async-signal-safe calls.
[[noreturn]] void execServer(char* const* args, pid_t parent, const Pipe& in, const Pipe& out, const Pipe& err,
                             int execError) {
  prctl(PR_SET_PDEATHSIG, SIGKILL);
  if (getppid() != parent) _exit(127);  // the parent died before prctl()
  for (int sig : {SIGINT, SIGTERM, SIGHUP, SIGPIPE}) signal(sig, SIG_DFL);
  sigset_t none;
  sigemptyset(&none);
  sigprocmask(SIG_SETMASK, &none, nullptr);
  if (dup2(in.read, 0) < 0 || dup2(out.write, 1) < 0 || dup2(err.write, 2) < 0) _exit(127);
  execv(args[0], args);
  const int e = errno;
  (void)!write(execError, &e, sizeof e);
  _exit(127);
}

/// Starts `argv` with `in`, `out`, `err` as its standard streams and closes the child's ends here; throws when it
/// cannot start (the parent's ends closed too).
pid_t spawnWithPipes(const std::vector<std::string>& argv, Pipe& in, Pipe& out, Pipe& err) {
  std::vector<char*> args;
  for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  Pipe execError;  // close-on-exec: nothing comes through it when the exec worked
  const pid_t parent = getpid();
  const pid_t pid = fork();
  if (pid == 0) execServer(args.data(), parent, in, out, err, execError.write);
  int failed = pid < 0 ? errno : 0;
  closeFd(execError.write);
  if (pid > 0) {
    int e = 0;
    ssize_t n;
    while ((n = read(execError.read, &e, sizeof e)) < 0 && errno == EINTR) {}
    if (n == sizeof e) {
      failed = e;
      while (waitpid(pid, nullptr, 0) < 0 && errno == EINTR) {}
    }
  }
  closeFd(execError.read);
  closeFd(in.read);
  closeFd(out.write);
  closeFd(err.write);
  if (failed != 0) {
    closeFd(in.write);
    closeFd(out.read);
    closeFd(err.read);
    throw std::runtime_error("cannot start " + argv[0] + ": " + std::strerror(failed));
  }
  return pid;
}

}  // namespace

ServerProcess::~ServerProcess() {
  if (owner_ == getpid()) stop();
}

void ServerProcess::start(const std::vector<std::string>& argv) {
  stop();
  Pipe in, out, err;
  pid_ = spawnWithPipes(argv, in, out, err);
  owner_ = getpid();
  input_ = in.write;
  output_ = out.read;
  errors_ = err.read;
  pending_.clear();
  errorText_.clear();
}

bool ServerProcess::usable() {
  if (pid_ < 0) return false;
  // The owner reaps a server that exited; a forked process cannot, and learns it when a write or a read fails.
  const bool exited = owner_ == getpid() ? waitpid(pid_, nullptr, WNOHANG) == pid_ : kill(pid_, 0) != 0;
  if (exited) {
    pid_ = -1;  // reaped (or not this process's to reap)
    drainErrors();
    stop();
  }
  return pid_ >= 0;
}

void ServerProcess::stop() {
  if (pid_ >= 0) {
    kill(pid_, SIGKILL);
    if (owner_ == getpid())
      while (waitpid(pid_, nullptr, 0) < 0 && errno == EINTR) {}
  }
  forget();
}

// Keeps what is in its standard error now (what it wrote before it went), without waiting.
void ServerProcess::drainErrors() {
  char buffer[4096];
  for (pollfd err{errors_, POLLIN, 0}; errors_ >= 0 && poll(&err, 1, 0) > 0;) {
    const ssize_t n = read(errors_, buffer, sizeof buffer);
    if (n <= 0) break;
    errorText_.append(buffer, static_cast<std::size_t>(n));
  }
}

std::string ServerProcess::withErrors(const std::string& what) const {
  const std::string tail = errorText_.size() > 800 ? "..." + errorText_.substr(errorText_.size() - 800) : errorText_;
  return what + (tail.empty() ? "" : ": " + tail);
}

bool ServerProcess::startedHere() const { return pid_ >= 0 && owner_ == getpid(); }

void ServerProcess::forget() {
  pid_ = -1;
  closeFd(input_);
  closeFd(output_);
  closeFd(errors_);
}

void ServerProcess::fail(const std::string& what) {
  drainErrors();
  stop();
  throw std::runtime_error(withErrors(what));
}

// Reads what is there of its output (into `into`) and of its standard error (kept); fails at the end of its output.
void ServerProcess::readSome(std::string& into) {
  char buffer[1 << 16];
  for (;;) {
    pollfd fds[2] = {{output_, POLLIN, 0}, {errors_, POLLIN, 0}};
    if (poll(fds, errors_ >= 0 ? 2 : 1, -1) < 0) {
      if (errno == EINTR) continue;
      fail(std::string("poll: ") + std::strerror(errno));
    }
    if (errors_ >= 0 && (fds[1].revents & (POLLIN | POLLERR | POLLHUP))) {
      const ssize_t n = read(errors_, buffer, sizeof buffer);
      if (n > 0) errorText_.append(buffer, static_cast<std::size_t>(n));
      else if (n == 0 || errno != EINTR) closeFd(errors_);
      if (errorText_.size() > 4096) errorText_.erase(0, errorText_.size() - 4096);
    }
    if (!(fds[0].revents & (POLLIN | POLLERR | POLLHUP))) continue;
    const ssize_t n = read(output_, buffer, sizeof buffer);
    if (n > 0) return into.append(buffer, static_cast<std::size_t>(n)), void();
    if (n < 0 && errno == EINTR) continue;
    fail("the server exited before it answered");
  }
}

void ServerProcess::writeRequest(const std::string& request) {
  for (std::size_t written = 0; written < request.size();) {
    const ssize_t n = write(input_, request.data() + written, request.size() - written);
    if (n > 0) written += static_cast<std::size_t>(n);
    else if (n < 0 && errno == EINTR) continue;
    else return;  // EPIPE: it stopped reading; its answer, if any, says why
  }
}

// Reads the header line of an answer into `answer`; returns the count of bytes that follow it.
std::size_t ServerProcess::readAnswerHeader(ServerAnswer& answer) {
  std::size_t eol = 0;
  while ((eol = pending_.find('\n')) == std::string::npos) {
    if (pending_.size() > 256) fail("the server answered what is not an answer");
    readSome(pending_);
  }
  const std::string line = pending_.substr(0, eol);
  pending_.erase(0, eol + 1);
  const std::size_t space = line.find(' ');
  if (space == std::string::npos || space == 0) fail("the server answered '" + line + "', not '<status> <n>'");
  answer.status = line.substr(0, space);
  std::size_t end = space + 1, size = 0;
  for (; end < line.size() && line[end] >= '0' && line[end] <= '9' && size < (std::size_t{1} << 40); ++end)
    size = size * 10 + static_cast<std::size_t>(line[end] - '0');
  const std::string rest = line.substr(end);
  if (end == space + 1 || !(rest.empty() || rest == " retiring"))
    fail("the server answered '" + line + "', not '<status> <n>'");
  answer.retiring = !rest.empty();
  return size;
}

ServerAnswer ServerProcess::ask(const std::string& header, const std::string& body) {
  if (!usable()) throw std::runtime_error(withErrors("the server is not running"));
  const PipeSignalBlocked blocked;
  writeRequest(header + "\n" + body);
  ServerAnswer answer;
  const std::size_t size = readAnswerHeader(answer);
  while (pending_.size() < size) readSome(pending_);
  answer.bytes = pending_.substr(0, size);
  pending_.erase(0, size);
  if (answer.retiring) stop();
  return answer;
}

}  // namespace pba::adapters
