// SPDX-License-Identifier: MIT
// A child process without a shell (posix_spawn): the input written to its standard input, its standard output
// and error read back through pipes until it exits.
#pragma once
#include <string>
#include <vector>

namespace pba::adapters {

struct ProcessResult {
  int exitCode = -1;  ///< the exit status, or -1 when killed by a signal (then `signal` says which)
  int signal = 0;
  std::string output;  ///< all of its standard output
  std::string errors;  ///< all of its standard error
};

/// Runs `argv` (argv[0] the program's path), writing `input` to its standard input; throws std::runtime_error
/// when it cannot be started.
ProcessResult runProcess(const std::vector<std::string>& argv, const std::string& input);

}  // namespace pba::adapters
