// SPDX-License-Identifier: MIT
// A child process without a shell (fork, exec) kept running and asked one request after another through pipes.
#pragma once
#include <sys/types.h>

#include <string>
#include <vector>

namespace pba::adapters {

/// A server's answer: the first word of its header line ("ok", "unsupported", "error"), the bytes that followed
/// it, and whether it said it exits after this answer ("retiring").
struct ServerAnswer {
  std::string status;
  std::string bytes;
  bool retiring = false;
};

/// A child kept running between requests: a request is a header line and its bytes on the child's standard input;
/// the answer is the line "<status> <n>[ retiring]" and n bytes on its standard output. Its standard error is kept
/// (the last 4 kB) for the message when it fails. The pipes are close-on-exec: a process forked from the owner
/// (a worker, no exec) may use the server, one at a time, and no program it runs inherits them.
class ServerProcess {
 public:
  ServerProcess() = default;
  ServerProcess(const ServerProcess&) = delete;
  ServerProcess& operator=(const ServerProcess&) = delete;
  /// The process that started it closes its input (the server exits at the end of its input) and reaps it; a
  /// process forked from that one leaves it alone.
  ~ServerProcess();

  /// Starts `argv` (argv[0] the program's path); throws std::runtime_error when it cannot be started.
  void start(const std::vector<std::string>& argv);
  /// Started, not stopped, and (as far as this process can tell) not exited or broken.
  bool usable();
  /// Kills it (SIGKILL) and, in the process that started it, reaps it; then it is not usable.
  void stop();
  /// Whether this process started it (not a forked copy of its starter's object).
  bool startedHere() const;
  /// Lets go of it without stopping it (a forked process's copy of a server that another process uses).
  void forget();
  /// Writes `header` (a line, without its newline) and `body`, and reads the answer. A server that is not running
  /// (it exited), dies before it answers, answers what is not an answer or says it is retiring is stopped (not
  /// usable afterwards); all but the last throw std::runtime_error with the tail of its standard error.
  ServerAnswer ask(const std::string& header, const std::string& body);

 private:
  void writeRequest(const std::string& request);
  std::size_t readAnswerHeader(ServerAnswer& answer);
  void readSome(std::string& into);
  void drainErrors();
  std::string withErrors(const std::string& what) const;
  [[noreturn]] void fail(const std::string& what);

  pid_t pid_ = -1;
  pid_t owner_ = -1;  ///< the process that started it
  int input_ = -1, output_ = -1, errors_ = -1;
  std::string pending_;  ///< what was read of its output past the last answer (nothing, in a well-behaved server)
  std::string errorText_;
};

}  // namespace pba::adapters
