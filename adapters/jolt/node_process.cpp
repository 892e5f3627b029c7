// SPDX-License-Identifier: MIT
// posix_spawn with three pipes, served by poll() so that neither side blocks on a full pipe.
#include "adapters/jolt/node_process.h"

#include <fcntl.h>
#include <poll.h>
#include <pthread.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>

extern char** environ;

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

// Feeds `input` to `in` and drains `out` and `err` until both are closed by the child.
void serve(int& in, int& out, int& err, const std::string& input, ProcessResult& r) {
  std::size_t written = 0;
  if (input.empty()) closeFd(in);
  char buffer[1 << 16];
  while (out >= 0 || err >= 0) {
    pollfd fds[3] = {{in, POLLOUT, 0}, {out, POLLIN, 0}, {err, POLLIN, 0}};
    if (poll(fds, 3, -1) < 0) {
      if (errno == EINTR) continue;
      throw std::runtime_error(std::string("poll: ") + std::strerror(errno));
    }
    if (in >= 0 && (fds[0].revents & (POLLOUT | POLLERR | POLLHUP))) {
      const ssize_t n = write(in, input.data() + written, input.size() - written);
      if (n > 0) written += static_cast<std::size_t>(n);
      if (n < 0 || written == input.size()) closeFd(in);  // EPIPE: it stopped reading (its exit code says why)
    }
    int* fd[2] = {&out, &err};
    std::string* into[2] = {&r.output, &r.errors};
    for (int i = 0; i < 2; ++i) {
      if (*fd[i] < 0 || !(fds[i + 1].revents & (POLLIN | POLLERR | POLLHUP))) continue;
      const ssize_t n = read(*fd[i], buffer, sizeof buffer);
      if (n > 0) into[i]->append(buffer, static_cast<std::size_t>(n));
      else if (n == 0 || errno != EINTR) closeFd(*fd[i]);
    }
  }
  closeFd(in);
}

}  // namespace

ProcessResult runProcess(const std::vector<std::string>& argv, const std::string& input) {
  Pipe in, out, err;
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, in.read, 0);
  posix_spawn_file_actions_adddup2(&actions, out.write, 1);
  posix_spawn_file_actions_adddup2(&actions, err.write, 2);
  std::vector<char*> args;
  for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  pid_t pid = 0;
  const int failed = posix_spawn(&pid, argv.at(0).c_str(), &actions, nullptr, args.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  closeFd(in.read);
  closeFd(out.write);
  closeFd(err.write);
  ProcessResult r;
  if (failed != 0) {
    closeFd(in.write);
    closeFd(out.read);
    closeFd(err.read);
    throw std::runtime_error("cannot start " + argv[0] + ": " + std::strerror(failed));
  }
  // A write to a child that has exited must not kill this process: SIGPIPE is blocked in this thread while it
  // is served (the write then fails with EPIPE) and a pending one is taken back before unblocking.
  sigset_t pipeSignal, previous;
  sigemptyset(&pipeSignal);
  sigaddset(&pipeSignal, SIGPIPE);
  pthread_sigmask(SIG_BLOCK, &pipeSignal, &previous);
  const auto restore = [&] {
    const timespec now{0, 0};
    while (sigtimedwait(&pipeSignal, nullptr, &now) == SIGPIPE) {}
    pthread_sigmask(SIG_SETMASK, &previous, nullptr);
  };
  try {
    serve(in.write, out.read, err.read, input, r);
  } catch (...) {
    restore();
    kill(pid, SIGKILL);
    waitpid(pid, nullptr, 0);
    throw;
  }
  restore();
  int status = 0;
  while (waitpid(pid, &status, 0) < 0 && errno == EINTR) {}
  if (WIFEXITED(status)) r.exitCode = WEXITSTATUS(status);
  if (WIFSIGNALED(status)) r.signal = WTERMSIG(status);
  return r;
}

}  // namespace pba::adapters
